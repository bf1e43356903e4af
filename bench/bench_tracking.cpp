// Closed-loop tracking: time per controller step and a whole 60 s run at 50 Hz (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "huygens/model/sampling.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/bang_bang.hpp"
#include "huygens/tracking/linear_tracker.hpp"
#include "huygens/tracking/pure_pursuit.hpp"
#include "huygens/tracking/simulator.hpp"

namespace {

using namespace huygens;

const Limits kLimits{0.2, 0.2, M_PI / 4, M_PI / 4};
const DiffDriveGeometry kRobot{0.05, 0.4};

// 2.5 m line, quarter arc r = 0.5 m, 2.5 m line under half the paper's limits (v <= 0.1 m/s): a 60 s run.
const PlannedMotion& reference() {
  static const PlannedMotion ref = [] {
    PathSpec spec;
    spec.segments = {{SegmentType::kLine, 2.5}, {SegmentType::kArc, 0.0, 0.5, M_PI / 2}, {SegmentType::kLine, 2.5}};
    PlanResult plan = plan_trajectory({spec, kLimits.scaled(0.5)});
    return PlannedMotion(std::move(plan.built.path), std::move(plan.profile));
  }();
  return ref;
}

std::unique_ptr<KinematicController> make(int which) {
  if (which == 0) return std::make_unique<LinearTracker>();
  if (which == 2) return std::make_unique<BangBangTracker>();
  return std::make_unique<PurePursuit>();
}

// One controller step (the law, its reference evaluation and the command shaping), along the run.
void BM_ControllerStep(benchmark::State& state) {
  const PlannedMotion& ref = reference();
  auto ctl = make(static_cast<int>(state.range(0)));
  state.SetLabel(ctl->name());
  TrackingContext ctx{0.0, 0.02, ref.path().start_pose(), {}, &ref, kLimits};
  double t = 0.0;
  for (auto _ : state) {
    ctx.t_s = t;
    const MotionState target = ref.at(t);
    ctx.estimate = {target.pose.x_m + 0.01, target.pose.y_m - 0.01, target.pose.theta_rad};
    ctx.previous_command = ctl->step(ctx);
    benchmark::DoNotOptimize(ctx.previous_command);
    t += 0.02;
    if (t > ref.duration()) {
      t = 0.0;
      ctl->reset();
    }
  }
}
BENCHMARK(BM_ControllerStep)->Arg(0)->Arg(1)->Arg(2);

// The reference state alone (exact profile + path evaluation), which every step needs.
void BM_ReferenceAt(benchmark::State& state) {
  const PlannedMotion& ref = reference();
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ref.at(t));
    t = std::fmod(t + 0.0173, ref.duration());
  }
}
BENCHMARK(BM_ReferenceAt);

// The options of a whole 60 s run of controller `controller` (2: Method A, on its banded pose as designed, as before
// issue 18; the others on odometry), 5 cm / 0.1 rad off the start.
SimulationOptions whole_run_options(const PlannedMotion& ref, long controller) {
  SimulationOptions opt;
  opt.start_offset = {0.0, 0.05, 0.1};
  opt.settle_time_s = 60.0 - ref.duration();
  opt.estimator = controller == 2 ? Estimator::kBanded : Estimator::kOdometry;
  return opt;
}

// The timed loop: the benchmark's controller (state.range(0)) over `ref` with `opt`.
void time_whole_run(benchmark::State& state, const PlannedMotion& ref, const SimulationOptions& opt) {
  auto ctl = make(static_cast<int>(state.range(0)));
  state.SetLabel(ctl->name());
  for (auto _ : state) {
    SimulationResult r = simulate_tracking(ref, kRobot, kLimits, *ctl, opt);
    benchmark::DoNotOptimize(r.metrics.rms_lateral_m);
  }
}

// A whole closed-loop run of 60 s at 50 Hz (3,000 steps), encoders and odometry included.
void BM_WholeRun(benchmark::State& state) {
  const PlannedMotion& ref = reference();
  const SimulationOptions opt = whole_run_options(ref, state.range(0));
  time_whole_run(state, ref, opt);
  state.counters["steps"] = static_cast<double>(sample_count(ref.duration() + opt.settle_time_s, opt.sample_time_s));
}
BENCHMARK(BM_WholeRun)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The same 60 s run on the dynamic plant (model/drive_plant.hpp): FRC 7028's voltage model under a 1 kHz wheel-speed
// servo (60,000 servo ticks), 40 ms latency and the worked example's calibration errors (issue 18: target < 20 ms).
void BM_WholeRunDynamicPlant(benchmark::State& state) {
  const PlannedMotion& ref = reference();
  SimulationOptions opt = whole_run_options(ref, state.range(0));
  opt.plant.model = PlantModel::kDynamics;
  VoltageDynamics frc7028;
  frc7028.left = frc7028.right = {0.70888, 2.4834, 0.29679};
  frc7028.voltage_limit_V = 12.0;
  opt.plant.dynamics = frc7028;
  opt.plant.imperfections.radius_error_left = opt.plant.imperfections.radius_error_right = 0.005;
  opt.plant.imperfections.track_width_error = 0.01;
  opt.plant.imperfections.latency_s = 0.04;
  time_whole_run(state, ref, opt);
  state.counters["servo_ticks"] = 60.0 * opt.plant.servo.rate_hz;
}
BENCHMARK(BM_WholeRunDynamicPlant)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
