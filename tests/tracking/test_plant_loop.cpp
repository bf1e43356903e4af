// The closed loop on the dynamic plant (model/drive_plant.hpp, issue 18): the ideal dynamic plant reproduces the
// kinematic one, the estimator is the loop's, the latency at which each controller loses stability (Method B's
// against a linearised-loop prediction), and a seeded campaign on the realistic example plant.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/controller_registry.hpp"
#include "huygens/tracking/simulator.hpp"
#include "support/planned_references.hpp"
#include "support/random_cases.hpp"
#include "support/random_paths.hpp"

namespace huygens {
namespace {

// The worked example's robot (examples/frc7028_robot.yaml): FRC 7028's SysId voltage model, 12 V.
const DiffDriveGeometry kRobot{0.0788, 0.6608};

VoltageDynamics frc7028() {
  VoltageDynamics d;
  d.left = d.right = {0.70888, 2.4834, 0.29679};
  d.voltage_limit_V = 12.0;
  return d;
}

PlannedMotion plan(const PathSpec& spec, const Limits& reference_limits) {
  return testing::planned_reference(spec, reference_limits);
}

SimulationOptions dynamics_run(double rate_hz = 1000.0) {
  SimulationOptions o;
  o.plant.model = PlantModel::kDynamics;
  o.plant.dynamics = frc7028();
  o.plant.servo.rate_hz = rate_hz;
  return o;
}

SimulationResult run(const MotionReference& ref, const Limits& limits, const std::string& controller,
                     const SimulationOptions& o) {
  auto ctl = make_controller(controller, {});
  return simulate_tracking(ref, kRobot, limits, *ctl, o);
}

double max_pose_difference(const SimulationResult& a, const SimulationResult& b) {
  double worst = a.samples.size() == b.samples.size() ? 0.0 : INFINITY;
  for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k)
    worst = std::max(worst, std::hypot(a.samples[k].truth.x_m - b.samples[k].truth.x_m,
                                       a.samples[k].truth.y_m - b.samples[k].truth.y_m));
  return worst;
}

const Limits kLimits{1.0, 2.0, 2.0, 4.0};

PlannedMotion paper_like_reference() {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 2.0}, {SegmentType::kArc, 0.0, 1.0, M_PI / 2}, {SegmentType::kLine, 2.0}};
  return plan(spec, kLimits.scaled(0.5));
}

// Without imperfections a stiff servo makes the dynamic plant the kinematic one: the set-points are the kinematic
// plant's ramps and the feedforward inverts the model. Tolerances over the whole run: 1e-5 m at a 10 kHz servo,
// 2e-4 m at the default 1 kHz (measured at most 5.3e-6 m and 6.2e-5 m, pure pursuit; the residual is the servo's
// error at the ramps' corners and the tick-wise pose integration).
TEST(DynamicPlant, WithoutImperfectionsAStiffServoReproducesTheKinematicPlant) {
  const PlannedMotion ref = paper_like_reference();
  SimulationOptions kin;
  kin.start_offset = {0.02, -0.03, 0.05};
  kin.encoder.counts_per_rev = 0.0;
  for (const std::string& controller : controller_names(ControllerLevel::kKinematic)) {
    // Method A as designed (bang_bang.hpp: the banded pose of 4096-count encoders). Its laws switch at the limits:
    // on the exact odometry they amplify a difference of 1e-10 m at t = 0.2 s to 1.4 cm at 5 s.
    const bool method_a = controller == "bang_bang";
    kin.estimator = method_a ? Estimator::kBanded : Estimator::kOdometry;
    kin.encoder.counts_per_rev = method_a ? 4096.0 : 0.0;
    const SimulationResult k = run(ref, kLimits, controller, kin);
    for (const auto& [rate_hz, tolerance_m] : {std::pair{10000.0, 1e-5}, std::pair{1000.0, 2e-4}}) {
      SimulationOptions dyn = dynamics_run(rate_hz);
      dyn.start_offset = kin.start_offset;
      dyn.encoder = kin.encoder;
      dyn.estimator = kin.estimator;
      const SimulationResult d = run(ref, kLimits, controller, dyn);
      ASSERT_TRUE(k.status.ok() && d.status.ok()) << k.status.message << d.status.message;
      const double diff = max_pose_difference(k, d);
      std::printf("%s at %.0f Hz: max pose difference %.3g m\n", controller.c_str(), rate_hz, diff);
      EXPECT_LT(diff, tolerance_m) << controller << " at " << rate_hz << " Hz";
      EXPECT_EQ(d.servo.saturated_ticks, 0);
    }
  }
}

// The estimator is the loop's: the banded pose changes what the linear law sees too (quantised encoders).
TEST(DynamicPlant, TheBandedEstimatorIsAvailableToEveryController) {
  const PlannedMotion ref = paper_like_reference();
  SimulationOptions o;
  o.start_offset = {0.0, 0.02, 0.0};
  o.encoder.counts_per_rev = 512;
  const SimulationResult odometry = run(ref, kLimits, "linear", o);
  o.estimator = Estimator::kBanded;
  const SimulationResult banded = run(ref, kLimits, "linear", o);
  ASSERT_TRUE(odometry.status.ok() && banded.status.ok());
  EXPECT_GT(max_pose_difference(odometry, banded), 1e-6);
}

// A long straight line at 0.5 m/s, 1 cm lateral offset: stable when the lateral error over the last 10 s is below
// its size over the first 10 s.
bool stable_at_latency(const std::string& controller, double latency_s) {
  static const PlannedMotion ref = [] {
    PathSpec spec;
    spec.segments = {{SegmentType::kLine, 25.0}};
    return plan(spec, Limits{0.5, 2.0, 4.0, 8.0});
  }();
  SimulationOptions o = dynamics_run();
  o.plant.imperfections.latency_s = latency_s;
  o.start_offset = {0.0, 0.01, 0.0};
  o.settle_time_s = 0.0;
  o.encoder.counts_per_rev = 0.0;
  o.divergence_distance_m = 0.5;
  const SimulationResult r = run(ref, Limits{1.0, 4.0, 4.0, 8.0}, controller, o);
  if (!r.status.ok()) return false;
  double early = 0.0, late = 0.0;
  for (const TrackingSample& s : r.samples) {
    if (s.t_s < 10.0) early = std::max(early, std::abs(s.errors.e_y_m));
    if (s.t_s > ref.duration() - 12.0 && s.t_s < ref.duration() - 2.0) late = std::max(late, std::abs(s.errors.e_y_m));
  }
  return late < early;
}

/// The smallest latency in [0, hi] at which the controller is unstable, by bisection to 5 ms (hi when stable there).
double critical_latency(const std::string& controller, double hi) {
  if (stable_at_latency(controller, hi)) return hi;
  double lo = 0.0;
  while (hi - lo > 0.005) {
    const double mid = 0.5 * (lo + hi);
    (stable_at_latency(controller, mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Method B on a straight line at speed v: e_y' = v e_theta, e_theta' = -omega, omega = K_y e_y + K_phi e_theta,
// delayed by d: the latency plus one sample (the zero-order hold's T/2 and the drives' ramp over T/2). Loop gain
// L(s) = (K_phi s + K_y v) e^{-s d} / s^2; at the crossover |L(j w_c)| = 1, w_c^4 = K_phi^2 w_c^2 + (K_y v)^2, the
// phase margin atan(K_phi w_c / (K_y v)) is used up by the delay at d* = atan(K_phi w_c / (K_y v)) / w_c.
TEST(LatencySweep, MethodBLosesStabilityAtTheLinearisedLoopsPredictionWithin15Percent) {
  const LinearGains g;
  const double v = 0.5, T = 0.02, kyv = g.k_y_per_ms * v, kphi = g.k_phi_per_s;
  const double wc = std::sqrt(0.5 * (kphi * kphi + std::sqrt(std::pow(kphi, 4) + 4.0 * kyv * kyv)));
  const double predicted = std::atan(kphi * wc / kyv) / wc - T;
  const double found = critical_latency("linear", 1.5);
  std::printf("linear: critical latency %.3f s, linearised prediction %.3f s\n", found, predicted);
  EXPECT_NEAR(found, predicted, 0.15 * predicted);
  for (const char* other : {"pure_pursuit", "bang_bang"})
    std::printf("%s: critical latency %.3f s (searched up to 1.5 s)\n", other, critical_latency(other, 1.5));
}

// The worked example's plant (examples/frc7028_plant.yaml: 0.5 % larger wheels, 1 % wider track, 40 ms latency,
// 23040-count encoders) on seeded random paths under random limits (the reference at half of them), every controller
// from a start offset of up to 5 cm / 0.15 rad (Method A on the banded pose, its design). Stated bounds: no divergence
// and no saturation (status ok), and the final distance to the end pose within 10 cm + 3 % of the path's length (the
// odometry's drift: the calibration errors are not observable to any controller; pure pursuit ends up to 6.3 cm off
// on a turn in place). Every failure is listed with its cause.
TEST(DynamicPlantCampaign, EveryControllerCompletesOnTheExamplePlant) {
  std::mt19937_64 rng(1818);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int cases = testing::random_case_count(200);
  std::vector<std::string> failures;
  double worst_ratio = 0.0;
  for (int c = 0; c < cases; ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 3);
    const Limits limits = testing::random_limits(rng);
    const PlannedMotion ref = plan(spec, limits.scaled(0.5));
    SimulationOptions o = dynamics_run();
    o.plant.imperfections.radius_error_left = o.plant.imperfections.radius_error_right = 0.005;
    o.plant.imperfections.track_width_error = 0.01;
    o.plant.imperfections.latency_s = 0.04;
    o.encoder.counts_per_rev = 23040;
    o.encoder.seed = static_cast<std::uint64_t>(c);
    o.settle_time_s = 3.0;
    o.start_offset = {0.05 * u(rng), 0.05 * u(rng), 0.15 * u(rng)};
    for (const std::string& controller : controller_names(ControllerLevel::kKinematic)) {
      o.estimator = controller == "bang_bang" ? Estimator::kBanded : Estimator::kOdometry;
      const SimulationResult r = run(ref, limits, controller, o);
      const double bound = 0.1 + 0.03 * ref.path().length_m();
      std::string why;
      if (!r.status.ok())
        why = r.status.message;
      else if (!(r.metrics.final_position_error_m < bound))
        why = "final distance " + std::to_string(r.metrics.final_position_error_m) + " m > " + std::to_string(bound);
      if (r.status.ok()) worst_ratio = std::max(worst_ratio, r.metrics.final_position_error_m / bound);
      if (!why.empty()) failures.push_back("case " + std::to_string(c) + " " + controller + ": " + why);
    }
  }
  std::printf("%d paths x 3 controllers: worst final distance %.3g of its bound; %zu failures\n", cases, worst_ratio,
              failures.size());
  for (const std::string& f : failures) std::printf("  %s\n", f.c_str());
  EXPECT_TRUE(failures.empty()) << failures.size() << " failing runs (listed above)";
}

}  // namespace
}  // namespace huygens
