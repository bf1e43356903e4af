// Plans the path of plan_and_check.cpp under half the limits (the reference, as `huygens track` does), tracks it in
// closed loop with each kinematic controller of the registry (tracking/controller_registry.hpp) from a start 5 cm to
// the left, and prints the RMS lateral error. Exit 0: every run completed; 4: a run diverged; 3: no reference.
#include <cmath>
#include <cstdio>
#include <memory>

#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/controller_registry.hpp"
#include "huygens/tracking/simulator.hpp"

int main() {
  using namespace huygens;
  const Limits actuator_limits{0.2, 0.2, M_PI / 4, M_PI / 4};  // [m/s, m/s^2, rad/s, rad/s^2]
  const DiffDriveGeometry robot{0.05, 0.4};                    // wheel radius, track width [m]
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 1.0}, {SegmentType::kArc, 0.0, 0.5, M_PI / 2}, {SegmentType::kLine, 1.0}};

  const PlanResult plan = plan_trajectory(PlanRequest(spec, actuator_limits.scaled(0.5)));
  if (!plan.has_trajectory()) {
    std::printf("track_in_a_loop: %s\n", plan.status.message.c_str());
    return 3;
  }
  const PlannedMotion reference(plan.built.path, plan.profile);

  SimulationOptions options;
  options.start_offset = {0.0, 0.05, 0.0};  // 5 cm left of the reference's start [m]
  int exit_code = 0;
  for (const ControllerRow& row : controller_registry()) {
    if (row.level != ControllerLevel::kKinematic) continue;  // torque-level rows run their own loop
    const std::unique_ptr<KinematicController> controller = row.make(ControllerGains{});
    const SimulationResult run = simulate_tracking(reference, robot, actuator_limits, *controller, options);
    if (!run.status.ok()) {
      std::printf("track_in_a_loop: %s: %s\n", row.name, run.status.message.c_str());
      exit_code = 4;
      continue;
    }
    std::printf("track_in_a_loop: %-12s RMS lateral error %.4f m, final position error %.4f m, %zu samples\n", row.name,
                run.metrics.rms_lateral_m, run.metrics.final_position_error_m, run.samples.size());
  }
  return exit_code;
}
