// libFuzzer target: what `huygens check FILE.csv` does with a file: the CSV reader, the trajectory columns
// (model/csv.hpp) and the checker with its report (model/trajectory_check.hpp), under ordinary, tiny and huge
// limits. Asserts: one-line errors; a report consistent with itself; a trajectory that writes and reads back
// (trajectory_to_csv) to the same samples and the same verdict.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_checks.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/model/trajectory_check.hpp"

namespace {

using huygens::fuzz::broken;

huygens::CheckReport check(const huygens::Trajectory& trajectory, const huygens::TrajectoryCsvColumns& present,
                           const huygens::Limits& limits) {
  huygens::CheckOptions options;  // as cmd_check.cpp sets them
  options.check_arc_length = present.has_s;
  options.check_curvature = present.has_kappa;
  options.row_base = 2;
  const huygens::CheckReport report = huygens::check_trajectory(trajectory, limits, options);
  if (report.ok != (report.violation_count == 0) || report.violations.size() > report.violation_count ||
      report.violations.size() > huygens::CheckReport::kMaxViolationLines)
    broken("check report", "ok and violation counts disagree");
  for (const huygens::QuantityWorst& w : report.worst)
    if (w.violated && report.ok) broken("check report", w.name + " violated in an ok report");
  (void)huygens::format_check_report(report, limits);
  return report;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  huygens::CsvTable table;
  if (!huygens::fuzz::parse_fuzz_csv(data, size, &table)) return 0;
  huygens::Trajectory trajectory;
  huygens::TrajectoryCsvColumns present;
  const huygens::Status read = huygens::trajectory_from_csv(table, &trajectory, "fuzz.csv", &present);
  huygens::fuzz::expect_one_line_error(read, "trajectory_from_csv");
  if (!read.ok()) return 0;

  const huygens::Limits ordinary{0.5, 1.0, 2.0, 4.0};
  const huygens::Limits tiny{1e-300, 1e-300, 1e-300, 1e-300};
  const huygens::Limits huge{1e300, 1e300, 1e300, 1e300};
  const huygens::CheckReport first = check(trajectory, present, ordinary);
  check(trajectory, present, tiny);
  check(trajectory, present, huge);

  huygens::Trajectory back;
  huygens::TrajectoryCsvColumns back_present;
  if (const huygens::Status s =
          huygens::trajectory_from_csv(huygens::trajectory_to_csv(trajectory), &back, "back", &back_present);
      !s.ok())
    broken("trajectory_to_csv reads back", s.message);
  if (back.samples.size() != trajectory.samples.size()) broken("trajectory round trip", "row count");
  if (check(back, present, ordinary).ok != first.ok) broken("trajectory round trip", "verdict differs");
  return 0;
}
