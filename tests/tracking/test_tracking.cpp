// Closed-loop tracking: every controller on >= 200 seeded random planned paths with random start offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/controllers.hpp"
#include "huygens/tracking/simulator.hpp"
#include "support/planned_references.hpp"
#include "support/random_paths.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

const DiffDriveGeometry kRobot{0.05, 0.4};

// The reference is planned under half the actuator limits (the tracking.reference_limits default).
PlannedMotion plan(const PathSpec& spec, const Limits& reference_limits) {
  return testing::planned_reference(spec, reference_limits);
}

struct Stats {
  double worst_final_lateral = 0.0, worst_final_position = 0.0;
};

// What is wrong with one run ("" when nothing): every check of the campaign, so that one failing case does not
// hide the others (HUYGENS_RANDOM_CASES=1000 lists every failure of a long campaign).
std::string campaign_failure(const SimulationResult& r, const Limits& limits, double final_lateral_bound,
                             double final_position_bound) {
  std::ostringstream os;
  if (!r.status.ok()) return r.status.message;
  if (r.metrics.clipped_commands != 0) os << r.metrics.clipped_commands << " clipped commands; ";
  for (const TrackingSample& s : r.samples) {
    if (!std::isfinite(s.command.v_mps) || !std::isfinite(s.command.omega_radps)) {
      os << "non-finite command at t = " << s.t_s << " s; ";
      break;
    }
  }
  const Trajectory truth = r.truth();
  if (!testing::TrajectoryWithinLimits(truth, limits)) os << "the true motion exceeds a limit; ";
  CheckOptions consistency;
  consistency.check_arc_length = consistency.check_curvature = false;
  if (!testing::KinematicallyConsistent(truth, limits, consistency))
    os << "the true motion is not kinematically consistent; ";
  if (!(std::abs(r.metrics.final_errors.e_y_m) < final_lateral_bound))
    os << "final lateral error " << r.metrics.final_errors.e_y_m << " m; ";
  if (!(r.metrics.final_position_error_m < final_position_bound))
    os << "final distance to the end pose " << r.metrics.final_position_error_m << " m (heading error "
       << r.metrics.final_errors.e_theta_rad << " rad); ";
  return os.str();
}

// Start offsets are drawn in |x|, |y| <= 5 cm, |theta| <= 0.15 rad. Every case runs; the failures are listed.
void run_random_campaign(const std::string& controller, double final_lateral_bound, double final_position_bound) {
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Stats st;
  std::vector<std::string> failures;
  const int cases = testing::random_case_count(200);
  for (int c = 0; c < cases; ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 4);
    const Limits limits = testing::random_limits(rng);
    const PlannedMotion ref = plan(spec, limits.scaled(0.5));
    SimulationOptions opt;
    opt.start_offset = {0.05 * u(rng), 0.05 * u(rng), 0.15 * u(rng)};
    opt.encoder.seed = c;
    if (controller == "bang_bang") opt.estimator = Estimator::kBanded;  // Method A as designed (bang_bang.hpp)
    auto ctl = make_controller(controller, {});
    const SimulationResult r = simulate_tracking(ref, kRobot, limits, *ctl, opt);
    const std::string failure = campaign_failure(r, limits, final_lateral_bound, final_position_bound);
    if (!failure.empty()) failures.push_back("case " + std::to_string(c) + ": " + failure);
    if (!r.status.ok()) continue;
    st.worst_final_lateral = std::max(st.worst_final_lateral, std::abs(r.metrics.final_errors.e_y_m));
    st.worst_final_position = std::max(st.worst_final_position, r.metrics.final_position_error_m);
  }
  std::printf(
      "%s: worst final lateral error %.4g m, worst final position error %.4g m over %d runs (diverged runs excluded); "
      "%zu failing runs\n",
      controller.c_str(), st.worst_final_lateral, st.worst_final_position, cases, failures.size());
  for (const std::string& f : failures) std::printf("  %s %s\n", controller.c_str(), f.c_str());
  EXPECT_TRUE(failures.empty()) << controller << ": " << failures.size() << " of " << cases
                                << " runs fail (listed above)";
}

TEST(TrackingCampaign, LinearTrackerOnRandomPlannedPaths) { run_random_campaign("linear", 0.02, 0.02); }
TEST(TrackingCampaign, PurePursuitOnRandomPlannedPaths) { run_random_campaign("pure_pursuit", 0.06, 0.06); }
// Method A parks on the end point once the target is at rest: within 1 cm.
TEST(TrackingCampaign, BangBangOnRandomPlannedPaths) { run_random_campaign("bang_bang", 0.01, 0.01); }

TEST(Tracking, PurePursuitTurnsInPlaceTheWayThePathTurnsEvenBeyondAHalfTurn) {
  // A turn in place of 180 deg or more (or a path ending with one of 270 deg) must turn the robot the way the path
  // turns: taking the bearing's principal value, the robot turned the short way, -175 deg (-90 deg).
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};
  const double deg = M_PI / 180.0;
  for (const std::vector<SegmentSpec>& segments :
       {std::vector<SegmentSpec>{
            {SegmentType::kLine, 1.0}, {SegmentType::kTurn, 0.0, 0.0, 185 * deg}, {SegmentType::kLine, 1.0}},
        std::vector<SegmentSpec>{
            {SegmentType::kLine, 1.0}, {SegmentType::kTurn, 0.0, 0.0, 180 * deg}, {SegmentType::kLine, 1.0}},
        std::vector<SegmentSpec>{
            {SegmentType::kLine, 1.0}, {SegmentType::kTurn, 0.0, 0.0, -200 * deg}, {SegmentType::kLine, 1.0}},
        std::vector<SegmentSpec>{{SegmentType::kLine, 1.0}, {SegmentType::kTurn, 0.0, 0.0, -270 * deg}}}) {
    PathSpec spec;
    spec.segments = segments;
    const PlannedMotion ref = plan(spec, limits.scaled(0.5));
    PurePursuit ctl;
    const SimulationResult r = simulate_tracking(ref, kRobot, limits, ctl);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const double turn = segments[1].angle_rad, sign = turn > 0 ? 1.0 : -1.0;
    // The true heading (unwrapped) never turns against the path's turn, and never beyond it by more than the
    // angle it takes to brake a rotation at omega_max, omega_max^2 / (2 alpha_max) = 0.39 rad (a full extra spin
    // before the stop went 6.27 - 3.23 = 3 rad beyond on the 185 deg turn).
    const double braking = limits.omega_max_radps * limits.omega_max_radps / (2.0 * limits.alpha_max_radps2);
    double against = 0.0, beyond = 0.0;
    for (const TrackingSample& s : r.samples) {
      against = std::max(against, -sign * s.truth.theta_rad);
      beyond = std::max(beyond, sign * (s.truth.theta_rad - turn));
    }
    EXPECT_LT(against, 0.1) << "turn " << turn / deg << " deg";
    EXPECT_LT(beyond, braking) << "turn " << turn / deg << " deg";
    EXPECT_NEAR(r.samples.back().truth.theta_rad, turn, 0.05) << "turn " << turn / deg << " deg";
  }
}

TEST(Tracking, ExactReferenceFromTheStartIsTrackedWithoutError) {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 1.0}, {SegmentType::kArc, 0.0, 0.5, 1.0}};
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};
  const PlannedMotion ref = plan(spec, limits.scaled(0.5));
  LinearTracker ctl;
  SimulationOptions opt;
  opt.encoder.counts_per_rev = 1 << 24;
  const SimulationResult r = simulate_tracking(ref, kRobot, limits, ctl, opt);
  ASSERT_TRUE(r.status.ok());
  EXPECT_LT(r.metrics.max_lateral_m, 5e-4);  // one sample of command lag
  EXPECT_LT(r.metrics.final_position_error_m, 1e-3);
  EXPECT_EQ(r.metrics.clipped_commands, 0);
}

TEST(Tracking, ADivergingControllerIsReportedAsSuch) {
  // Negative feedback on heading turned positive: the run must end as diverged, not as a success.
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 3.0}};
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};
  const PlannedMotion ref = plan(spec, limits.scaled(0.5));
  struct Unstable final : KinematicController {
    std::string name() const override { return "unstable"; }
    Twist step(const TrackingContext& c) override {
      return shape_command({0.2, 5.0 * c.estimate.y_m + 0.3}, c.previous_command, c.limits, c.dt_s);
    }
  } ctl;
  const SimulationResult r = simulate_tracking(ref, kRobot, limits, ctl);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
  EXPECT_NE(r.status.message.find("diverged"), std::string::npos);
}

TEST(Tracking, ClippedCommandsAreCounted) {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 1.0}};
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};
  const PlannedMotion ref = plan(spec, limits.scaled(0.5));
  struct Greedy final : KinematicController {
    std::string name() const override { return "greedy"; }
    Twist step(const TrackingContext&) override { return {1.0, 0.0}; }  // ignores every limit
  } ctl;
  SimulationOptions opt;
  opt.settle_time_s = 0.0;
  opt.divergence_distance_m = 100.0;
  const SimulationResult r = simulate_tracking(ref, kRobot, limits, ctl, opt);
  EXPECT_GT(r.metrics.clipped_commands, 0);
  EXPECT_TRUE(testing::TrajectoryWithinLimits(r.truth(), limits));  // the drives still respect the limits
}

}  // namespace
}  // namespace huygens
