#include "support/trajectory_properties.hpp"

#include <string>

namespace huygens::testing {
namespace {

/// Runs the checker and fails when any quantity of the selected kinds is violated.
::testing::AssertionResult check_kinds(const Trajectory& trajectory, const Limits& limits, const CheckOptions& options,
                                       bool limit_kinds, const char* what) {
  if (trajectory.empty()) return ::testing::AssertionFailure() << "the trajectory is empty";
  const CheckReport report = check_trajectory(trajectory, limits, options);
  bool failed = report.worst.empty() && !report.ok;  // the check could not run (e.g. invalid limits)
  for (const QuantityWorst& w : report.worst) {
    const bool selected = w.kind == QuantityKind::kSampling ||
                          (limit_kinds ? w.kind != QuantityKind::kConsistency : w.kind == QuantityKind::kConsistency);
    failed = failed || (selected && w.violated);
  }
  if (!failed) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "trajectory of " << trajectory.samples.size() << " samples is not " << what
                                       << ":\n"
                                       << format_check_report(report, limits);
}

}  // namespace

::testing::AssertionResult TrajectoryWithinLimits(const Trajectory& trajectory, const Limits& limits,
                                                  const CheckOptions& options) {
  CheckOptions limits_only = options;
  limits_only.check_consistency = false;
  return check_kinds(trajectory, limits, limits_only, true, "within the limits");
}

::testing::AssertionResult KinematicallyConsistent(const Trajectory& trajectory, const Limits& limits,
                                                   const CheckOptions& options) {
  CheckOptions consistency = options;
  consistency.check_consistency = true;
  return check_kinds(trajectory, limits, consistency, false, "kinematically consistent");
}

}  // namespace huygens::testing
