// Plans a path with the library (planner/plan_trajectory.hpp) and runs the constraint checker on the result
// (model/trajectory_check.hpp). Built against the installed package by tests/consumer/ (scripts/consumer-test).
// Exit 0: a trajectory within the limits; 1: the checker found a violation; 3: no trajectory.
#include <cmath>
#include <cstdio>

#include "huygens/model/trajectory_check.hpp"
#include "huygens/planner/plan_trajectory.hpp"

int main() {
  using namespace huygens;
  // The limits of examples/default.yaml: v [m/s], a [m/s^2], omega [rad/s], alpha [rad/s^2].
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};
  PathSpec spec;
  spec.start = {0.0, 0.0, 0.0};
  spec.segments = {{SegmentType::kLine, 1.0},
                   {SegmentType::kArc, 0.0, 0.5, M_PI / 2},  // a quarter circle of radius 0.5 m, to the left
                   {SegmentType::kLine, 1.0}};

  const PlanResult plan = plan_trajectory(PlanRequest(spec, limits));
  if (!plan.has_trajectory()) {
    std::printf("plan_and_check: %s (%s)\n", plan.status.message.c_str(), plan_outcome_name(plan.outcome));
    return 3;
  }
  // plan_trajectory checks its own result; check it again here as a user checks any trajectory.
  const CheckReport report = check_trajectory(plan.trajectory, limits);
  std::printf("plan_and_check: %s, %.3f m in %.3f s, %zu rows, checker: %s\n", plan_outcome_name(plan.outcome),
              plan.profile.length_m, plan.profile.duration_s, plan.trajectory.samples.size(),
              report.ok ? "within the limits" : "VIOLATED");
  if (!report.ok) {
    std::printf("%s", format_check_report(report, limits).c_str());
    return 1;
  }
  return 0;
}
