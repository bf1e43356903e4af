#pragma once
// Running statistics of one error series over a metrics window (fleet.cpp, wheel_simulator.cpp).
//
// The rule for every metric over a window (docs/design.md, "Metrics over a window"): a window that holds no sample
// has no value. The library reports it as NaN (kAbsentMetric), never 0; the writers turn NaN into null in
// summary.json (summary::number) and `nan` in CSV files. So a run that diverged before its window began reports no
// RMS instead of a perfect 0.
#include <algorithm>
#include <cmath>
#include <limits>

namespace huygens {

/// The value of a metric whose window holds no sample.
inline constexpr double kAbsentMetric = std::numeric_limits<double>::quiet_NaN();

struct WindowStats {
  double sum2 = 0.0, max_abs_value = 0.0;
  long long n = 0;

  void add(double e) {
    sum2 += e * e;
    max_abs_value = std::max(max_abs_value, std::abs(e));
    ++n;
  }
  /// sqrt(mean e^2); kAbsentMetric when empty.
  double rms() const { return n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : kAbsentMetric; }
  /// max |e|; kAbsentMetric when empty.
  double max_abs() const { return n > 0 ? max_abs_value : kAbsentMetric; }
};

}  // namespace huygens
