// SysId's drivetrain regression and our window variants (sysid_pipeline.hpp).
#include "huygens/estimation/sysid_pipeline.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "huygens/model/csv.hpp"

namespace huygens {
namespace {

/// Step 1's noise floor: RMS of x[k - 4] minus the 9-sample moving average ending at x[k] (zeros before x[0]).
double noise_floor(const std::vector<double>& x) {
  constexpr std::size_t kWindow = 9, kHalf = kWindow / 2;
  if (x.size() <= kHalf) return 0.0;
  double sum = 0.0, se = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sum += x[k];
    if (k >= kWindow) sum -= x[k - kWindow];
    if (k >= kHalf) se += (x[k - kHalf] - sum / kWindow) * (x[k - kHalf] - sum / kWindow);
  }
  return std::sqrt(se / static_cast<double>(x.size() - kHalf));
}

/// Step 3: the central difference with h the mean time step (positive steps below 0.5 s); 0 if there is none.
std::vector<double> acceleration(const std::vector<double>& t, const std::vector<double>& v) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (const double d = t[k] - t[k - 1]; d > 0.0 && d < 0.5) sum += d, ++n;
  std::vector<double> a(v.size(), 0.0);
  if (n == 0) return a;
  const double h = sum / n;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) a[k] = (v[k + 1] - v[k == 0 ? 0 : k - 1]) / (2.0 * h);
  return a;
}

struct Series {
  std::vector<double> t, V, v;
};

Series side_of(const SysIdTest& test, bool right) {
  return {test.t_s, right ? test.volts_right_V : test.volts_left_V, right ? test.speed_right_mps : test.speed_left_mps};
}

}  // namespace

bool SysIdPipelineOptions::IsValid(std::string* error) const {
  auto bad = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!(delay_s >= 0.0 && std::isfinite(delay_s)))
    return bad("delay " + format_csv_number(delay_s) + " s must be >= 0");
  if (window_s && !(std::isfinite(window_s->first) && std::isfinite(window_s->second) && window_s->first >= 0.0 &&
                    window_s->first < window_s->second))
    return bad("window " + format_csv_number(window_s->first) + ":" + format_csv_number(window_s->second) +
               " s must have 0 <= start < end");
  if (step_duration_s && !(*step_duration_s > 0.0 && std::isfinite(*step_duration_s)))
    return bad("step duration " + format_csv_number(*step_duration_s) + " s must be positive");
  return true;
}

SysIdPipelineResult sysid_pipeline(const SysIdLog& log, const SysIdPipelineOptions& o) {
  SysIdPipelineResult res;
  auto fail = [&res](const std::string& why) {
    res.status = Status::BadInput("sysid_pipeline: " + why);
    return res;
  };
  if (std::string why; !o.IsValid(&why)) return fail(why);
  if (log.angular) return fail("an angular log (spin tests): the pipeline fits the linear tests");
  // Step 1: the speed threshold from the ramps.
  double threshold = INFINITY;
  for (int i = 0; i < 2; ++i)
    for (bool right : {false, true}) threshold = std::min(threshold, noise_floor(side_of(log.tests[i], right).v));
  double max_step_s = 0.0;
  for (int i = 2; i < 4; ++i) max_step_s = std::max(max_step_s, log.tests[i].t_s.back() - log.tests[i].t_s.front());

  Eigen::Matrix3d xtx = Eigen::Matrix3d::Zero();
  Eigen::Vector3d xty = Eigen::Vector3d::Zero();
  double sum_y = 0.0, sum_y2 = 0.0;
  std::vector<std::array<double, 4>> rows;  // a, v, V (for R^2)
  auto add = [&](double a, double v, double V) {
    const Eigen::Vector3d x(v, V, v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0);
    xtx += x * x.transpose(), xty += x * a, sum_y += a, sum_y2 += a * a;
    rows.push_back({a, x(0), x(1), x(2)});
  };
  double duration = 0.0;
  for (int i = 0; i < 4; ++i)
    for (bool right : {false, true}) {
      const SysIdTest& test = log.tests[i];
      Series s = side_of(test, right);
      const std::string where = "test '" + test.name + "' " + (right ? "right" : "left");
      if (i < 2) {  // step 2, then 3 on the kept samples
        Series kept;
        for (std::size_t k = 0; k < s.t.size(); ++k)
          if (std::abs(s.V[k]) > 0.0 && std::abs(s.v[k]) >= threshold)
            kept.t.push_back(s.t[k]), kept.V.push_back(s.V[k]), kept.v.push_back(s.v[k]);
        if (kept.t.size() < 3) return fail(where + ": fewer than 3 samples above the speed threshold");
        const std::vector<double> a = acceleration(kept.t, kept.v);
        for (std::size_t k = 0; k < kept.t.size(); ++k) add(a[k], kept.v[k], kept.V[k]), ++res.quasistatic_samples;
        continue;
      }
      const std::vector<double> a = acceleration(s.t, s.v);  // step 3 on the whole step test
      // This side's own step, not step_onset() (either side): SysId treats each side as its own series, and the
      // measured voltages of the 2023 logs may leave 0 at different samples on the two sides.
      const auto onset = std::find_if(s.V.begin(), s.V.end(), [](double V) { return std::abs(V) > 0.0; });
      if (onset == s.V.end()) return fail(where + ": no step (the voltage is 0 throughout)");
      const double t_step = s.t[static_cast<std::size_t>(onset - s.V.begin())];
      std::size_t cut = 0;  // step 4: the first largest |a|
      for (std::size_t k = 1; k < a.size(); ++k)
        if (std::abs(a[k]) > std::abs(a[cut])) cut = k;
      if (o.delay_s > 0.0) {
        const double from = s.t[cut] + o.delay_s;
        while (cut < s.t.size() && s.t[cut] < from) ++cut;
        if (cut == s.t.size()) return fail(where + ": the test ends within the delay after SysId's cut");
      }
      const std::vector<double> a_cut(a.begin() + static_cast<std::ptrdiff_t>(cut), a.end());
      const double start = s.t[cut] - t_step;
      if (o.step_duration_s) {
        duration = *o.step_duration_s;
      } else if (duration <= start) {
        const double floor = noise_floor(a_cut);
        std::size_t last = a_cut.size();
        for (std::size_t k = a_cut.size(); k-- > 0;)
          if (std::abs(a_cut[k]) > floor) {
            last = k;
            break;
          }
        duration = last < a_cut.size() ? std::min(s.t[cut + last] - s.t[cut] + start + 1.0, max_step_s) : max_step_s;
      }
      SysIdPipelineStep step{test.name, right, start, 0};
      for (std::size_t k = cut; k < s.t.size() && s.t[k] - s.t[cut] + start <= duration; ++k) {
        ++step.samples;
        const double since = s.t[k] - t_step;
        if (o.window_s && !(since >= o.window_s->first && since < o.window_s->second)) continue;
        add(a[k], s.v[k], s.V[k]), ++res.dynamic_samples;
      }
      res.steps.push_back(step);
    }
  res.speed_threshold_mps = threshold;
  res.step_duration_s = duration;
  if (res.dynamic_samples == 0) return fail("no step sample in the window");
  Eigen::FullPivLU<Eigen::Matrix3d> lu(xtx);
  if (lu.rank() < 3) return fail("the regression is singular");
  const Eigen::Vector3d c = lu.solve(xty);  // alpha, beta, gamma
  if (!(c(1) != 0.0 && std::isfinite(c(1)))) return fail("the regression's voltage coefficient is 0");
  res.kS_V = -c(2) / c(1), res.kV_Vspm = -c(0) / c(1), res.kA_Vs2pm = 1.0 / c(1);
  double sse = 0.0;
  for (const auto& r : rows) {
    const double e = r[0] - (c(0) * r[1] + c(1) * r[2] + c(2) * r[3]);
    sse += e * e;
  }
  const double n = static_cast<double>(rows.size()), sst = sum_y2 - sum_y * sum_y / n;
  res.r_squared = sst > 0.0 ? 1.0 - sse / sst : 0.0;
  return res;
}

}  // namespace huygens
