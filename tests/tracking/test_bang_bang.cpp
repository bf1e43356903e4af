// Method A: the sampled bang-bang law (no overshoot, no chattering), the landing curve and its bounds, and
// the tracker on a straight line (its campaign on random planned paths is in test_tracking.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "chatter.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/bang_bang.hpp"
#include "huygens/tracking/simulator.hpp"
#include "support/planned_references.hpp"
#include "support/random_paths.hpp"

namespace huygens {
namespace {

const DiffDriveGeometry kRobot{0.05, 0.4};
const Limits kPaper{0.2, 0.2, M_PI / 4, M_PI / 4};

PlannedMotion plan(const PathSpec& spec, const Limits& reference_limits) {
  return testing::planned_reference(spec, reference_limits);
}

// The 1-D double integrator the law is designed for: de/dt = -r, r ramps linearly to the command.
struct Run1D {
  std::vector<double> e, r;
};
Run1D run_1d(double e0, double r0, double A, double T, int steps) {
  Run1D out{{e0}, {r0}};
  for (int k = 0; k < steps; ++k) {
    const double e = out.e.back(), r = out.r.back();
    const double rc = sampled_bang_bang(e, r, A, T);
    out.e.push_back(e - 0.5 * T * (r + rc));
    out.r.push_back(rc);
  }
  return out;
}

TEST(SampledBangBang, ReachesZeroNearTheContinuousOptimumWithoutOvershootOrChattering) {
  const double A = M_PI / 4, T = 0.02;
  for (double e0 : {1e-4, 0.01, 0.3, 1.0, -2.0, 5.0}) {
    const Run1D run = run_1d(e0, 0.0, A, T, 2000);
    const double t_opt = 2.0 * std::sqrt(std::abs(e0) / A);  // continuous time-optimal rest-to-rest
    int settled = -1, sign_changes = 0;
    double last_acc = 0.0;
    for (std::size_t k = 0; k + 1 < run.e.size(); ++k) {
      ASSERT_GE(run.e[k] * (e0 > 0 ? 1 : -1), -1e-12 * std::abs(e0)) << "overshoot at step " << k << " e0 " << e0;
      ASSERT_LE(std::abs(run.r[k + 1] - run.r[k]), A * T * (1 + 1e-12));
      const double acc = run.r[k + 1] - run.r[k];
      if (std::abs(acc) > 1e-9 * A * T) {
        if (last_acc != 0.0 && (acc > 0) != (last_acc > 0)) ++sign_changes;
        last_acc = acc;
      }
      if (settled < 0 && std::abs(run.e[k]) < 1e-9 * std::abs(e0) && std::abs(run.r[k]) < 1e-9)
        settled = static_cast<int>(k);
    }
    EXPECT_LE(sign_changes, 1) << "e0 " << e0;  // accelerate, then brake: one switch, as in continuous time
    ASSERT_GE(settled, 0) << "e0 " << e0;
    // Sampling costs at most a few samples: about one in each phase plus a two-sample deadbeat tail.
    EXPECT_LE(settled * T, t_opt + 6 * T) << "e0 " << e0;
  }
}

TEST(SampledBangBang, BrakesAtOnceWhenInsideTheBrakingDistance) {
  // Rate 1 toward zero with only 0.1 left: the braking distance 1/(2A) is larger; brake as hard as allowed.
  EXPECT_NEAR(sampled_bang_bang(0.1, 1.0, 0.5, 0.02), 1.0 - 0.5 * 0.02, 1e-15);
}

TEST(LandingCurve, BoundsTenWithThePapersNumbers) {
  // v_t = 0.1 m/s, omega_max = alpha_max = pi/4: beta (omega/v)^2 = 19.87, alpha / (6 v^2) = 13.09.
  const double beta = 18.0 * std::pow(5.0, -2.5);
  EXPECT_NEAR(landing_curve_bound(0.1, kPaper), std::min(beta * std::pow(M_PI / 4 / 0.1, 2), M_PI / 4 / 0.06), 1e-12);
  EXPECT_NEAR(landing_curve_bound(0.1, kPaper), 13.0899693899575, 1e-9);
  // On the curve y = C x^3 through the robot: slope 3 C x^2 at x = (e_y/C)^(1/3); curvature 0 at landing.
  const double c = 10.0, ey = 0.05, x = std::cbrt(ey / c);
  EXPECT_NEAR(landing_curve(ey, c).heading_offset_rad, std::atan(3 * c * x * x), 1e-15);
  EXPECT_NEAR(landing_curve(-ey, c).heading_offset_rad, landing_curve(ey, c).heading_offset_rad, 0.0);
  EXPECT_NEAR(landing_curve(0.0, c).curvature_per_m, 0.0, 0.0);
  // Along the curve the speed v_t times the largest curvature stays within omega_max (the first bound).
  const double cx = landing_curve_bound(0.1, kPaper);
  double kmax = 0.0;
  for (double y = 1e-6; y < 1.0; y *= 1.01) kmax = std::max(kmax, landing_curve(y, cx).curvature_per_m);
  EXPECT_LE(0.1 * kmax, kPaper.omega_max_radps * (1 + 1e-6));
}

// Lands on a straight line from a 5 cm lateral offset; returns the landing time (|e_y| < 1 mm from then on).
double land(const SimulationResult& r) {
  double landed = NAN;
  for (const TrackingSample& s : r.samples) {
    if (std::abs(s.errors.e_y_m) >= 1e-3)
      landed = NAN;
    else if (std::isnan(landed))
      landed = s.t_s;
  }
  return landed;
}

SimulationResult straight_line_run(int counts_per_rev) {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 4.0}};
  const PlannedMotion ref = plan(spec, kPaper.scaled(0.5));
  BangBangTracker ctl;
  SimulationOptions opt;
  opt.estimator = Estimator::kBanded;  // Method A as designed (bang_bang.hpp)
  opt.start_offset = {0.0, -0.05, 0.0};
  opt.encoder.counts_per_rev = counts_per_rev;
  return simulate_tracking(ref, kRobot, kPaper, ctl, opt);
}

TEST(BangBangTracker, LandsOnAStraightLineWithoutOvershootOrChattering) {
  // Ideal encoders (2^24 counts/rev), so that what is seen is the law, not the sensor.
  const SimulationResult r = straight_line_run(1 << 24);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.metrics.clipped_commands, 0);
  const double landed = land(r);
  ASSERT_FALSE(std::isnan(landed));
  EXPECT_LT(landed, 5.0);
  // The robot starts 5 cm to the right of the line (e_y = +0.05): it never crosses to the other side.
  for (const TrackingSample& s : r.samples) EXPECT_GT(s.errors.e_y_m, -1e-4) << s.t_s;
  // After landing the commanded angular acceleration does not flip sign at the sample rate: no +,-,+ or
  // -,+,- over three consecutive samples (one switch is the bang-bang law itself). Changes below 1 % of what
  // a sample allows (alpha_max T) are round-off, not the law.
  EXPECT_EQ(testing::count_chatter(r.samples, landed, 0.01 * kPaper.alpha_max_radps2 * 0.02).alternations, 0);
}

TEST(BangBangTracker, LandsOnAStraightLineWithoutChatteringWithQuantisedEncoders) {
  // 4096 counts/rev: the odometry heading moves in steps of 0.19 mrad (one count of wheel difference) and
  // jitters within two; the law sees the banded pose (BandedPose), so the landing is that of ideal encoders:
  // no crossing, no alternation of the commanded angular acceleration.
  const SimulationResult r = straight_line_run(4096);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.metrics.clipped_commands, 0);
  const double landed = land(r);
  ASSERT_FALSE(std::isnan(landed));
  EXPECT_LT(landed, 5.0);
  for (const TrackingSample& s : r.samples) EXPECT_GT(s.errors.e_y_m, -1e-4) << s.t_s;
  EXPECT_EQ(testing::count_chatter(r.samples, landed, 0.01 * kPaper.alpha_max_radps2 * 0.02).alternations, 0);
  for (const TrackingSample& s : r.samples) {
    if (s.t_s > landed) {
      EXPECT_LT(std::abs(s.command.omega_radps), 0.05) << s.t_s;
    }
  }
}

// Case 207 of the 1000-case campaign: the path is one turn in place of -0.18 rad, the robot starts 2.9 cm to
// the side of the target's point, and omega_max = 0.31 rad/s. Turning toward the point (and then back to the
// target's heading) costs two turns of about pi/2, 5 s each: the run ended 5 s after the target stopped with
// the robot still turning, 2.9 cm off. The shallow approach (drive onto the target's heading line at a small
// angle, then along it) parks it within a millimetre in those 5 s, stays within park_reach of the point, and
// with time to finish also takes the target's heading.
TEST(BangBangTracker, ParksSidewaysWithAShallowApproachWhenTurningIsSlow) {
  PathSpec spec;
  spec.segments = {{SegmentType::kTurn, 0.0, 0.0, -0.1807}};
  spec.transitions = TransitionMode::kStop;
  const Limits limits{1.358, 1.689, 0.3076, 0.3317};
  const PlannedMotion ref = plan(spec, limits.scaled(0.5));
  for (double settle_s : {5.0, 15.0}) {
    BangBangTracker ctl;
    SimulationOptions opt;
    opt.estimator = Estimator::kBanded;
    opt.start_offset = {-0.01266, 0.02962, -0.0248};
    opt.settle_time_s = settle_s;
    const SimulationResult r = simulate_tracking(ref, kRobot, limits, ctl, opt);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.metrics.clipped_commands, 0);
    EXPECT_LT(r.metrics.final_position_error_m, 1e-3) << settle_s;
    const Pose2 end = ref.at(ref.duration()).pose;
    for (const TrackingSample& s : r.samples)
      ASSERT_LT(std::hypot(s.truth.x_m - end.x_m, s.truth.y_m - end.y_m), BangBangGains{}.park_reach_m + 0.05) << s.t_s;
    if (settle_s > 10.0) {
      EXPECT_LT(std::abs(r.metrics.final_errors.e_theta_rad), 1e-2);
    }
  }
}

TEST(BandedPose, FollowsTheMotionWithinTheBandAndTheMeasurementOutsideIt) {
  // A robot turning at 0.5 rad/s and driving at 0.1 m/s, measured with a heading error that jumps within
  // +-0.3 mrad (inside the 0.4 mrad band) and a position error within 50 um (inside 100 um): the estimate
  // is the true motion, to round-off.
  const double T = 0.02, band = 4e-4, pband = 1e-4;
  BandedPose est;
  Pose2 truth;
  const Twist tw{0.1, 0.5};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-3e-4, 3e-4);
  for (int k = 0; k < 200; ++k) {
    if (k > 0)
      truth = {truth.x_m + 0.1 / 0.5 * (std::sin(truth.theta_rad + 0.5 * T) - std::sin(truth.theta_rad)),
               truth.y_m - 0.1 / 0.5 * (std::cos(truth.theta_rad + 0.5 * T) - std::cos(truth.theta_rad)),
               truth.theta_rad + 0.5 * T};
    // (The first reading is exact: odometry starts from the true pose.)
    const double dx = k > 0 ? jitter(rng) / 6 : 0.0, dth = k > 0 ? jitter(rng) : 0.0;
    const Pose2& e = est.update({truth.x_m + dx, truth.y_m, truth.theta_rad + dth}, tw, T, band, pband);
    ASSERT_NEAR(e.theta_rad, truth.theta_rad, 1e-12) << k;
    ASSERT_NEAR(e.x_m, truth.x_m, 1e-12) << k;
    ASSERT_NEAR(e.y_m, truth.y_m, 1e-12) << k;
  }
  // The robot slips: the measurement turns away from the motion; the estimate stays within the bands.
  Pose2 slipped = truth;
  for (int k = 0; k < 50; ++k) {
    slipped.theta_rad += 0.5 * T + 1e-3;
    slipped.x_m += 1e-3;
    const Pose2& e = est.update(slipped, tw, T, band, pband);
    ASSERT_LE(std::abs(e.theta_rad - slipped.theta_rad), band * (1 + 1e-12)) << k;
    ASSERT_LE(std::hypot(e.x_m - slipped.x_m, e.y_m - slipped.y_m), pband * (1 + 1e-9)) << k;
    if (k == 49) {
      EXPECT_GT(std::abs(e.theta_rad - slipped.theta_rad), 0.5 * band);  // it did lag the slip
    }
  }
  // No bands: the measurement itself.
  est.reset();
  EXPECT_EQ(est.update(slipped, tw, T, band, pband).theta_rad, slipped.theta_rad);
  const Pose2 other{1.0, 2.0, 3.0};
  const Pose2& e = est.update(other, tw, T, 0.0, 0.0);
  EXPECT_EQ(e.x_m, 1.0);
  EXPECT_EQ(e.y_m, 2.0);
  EXPECT_EQ(e.theta_rad, 3.0);
}

// First time at which the robot is within 4 mm of the target (the law's parking tolerance, park_enter) and
// 10 mrad of its heading (NaN if never): it has landed once; everything after it counts, corners included.
double first_landing(const SimulationResult& r) {
  for (const TrackingSample& s : r.samples)
    if (std::hypot(s.errors.e_x_m, s.errors.e_y_m) < 4e-3 && std::abs(s.errors.e_theta_rad) < 1e-2) return s.t_s;
  return NAN;
}

struct ChatterCampaign {
  int runs = 0, never_landed = 0, alternations = 0, worst_run = 0, runs_with_any = 0;
  double latest_landing_s = 0.0;
};

// The campaign of test_tracking.cpp (same seed, paths, limits and start offsets) with encoders of
// `counts_per_rev`, each run 15 s past the reference's end (so that every park on the end point completes).
ChatterCampaign chatter_campaign(int counts_per_rev) {
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ChatterCampaign out;
  out.runs = testing::random_case_count(200);
  for (int c = 0; c < out.runs; ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 4);
    const Limits limits = testing::random_limits(rng);
    const PlannedMotion ref = plan(spec, limits.scaled(0.5));
    SimulationOptions opt;
    opt.start_offset = {0.05 * u(rng), 0.05 * u(rng), 0.15 * u(rng)};
    opt.encoder.seed = c;
    opt.encoder.counts_per_rev = counts_per_rev;
    opt.settle_time_s = 15.0;
    opt.estimator = Estimator::kBanded;
    BangBangTracker ctl;
    const SimulationResult r = simulate_tracking(ref, kRobot, limits, ctl, opt);
    EXPECT_TRUE(r.status.ok()) << "case " << c << ": " << r.status.message;
    EXPECT_EQ(r.metrics.clipped_commands, 0) << "case " << c;
    const double landed = first_landing(r);
    if (std::isnan(landed)) {
      ++out.never_landed;
      continue;
    }
    out.latest_landing_s = std::max(out.latest_landing_s, landed);
    const int n =
        testing::count_chatter(r.samples, landed, 0.01 * limits.alpha_max_radps2 * opt.sample_time_s).alternations;
    out.alternations += n;
    out.worst_run = std::max(out.worst_run, n);
    out.runs_with_any += n > 0;
  }
  std::printf(
      "%d counts/rev: %d alternations after landing in all (worst run %d, %d runs with any); %d of %d runs never "
      "land, the latest lands at %.2f s\n",
      counts_per_rev, out.alternations, out.worst_run, out.runs_with_any, out.never_landed, out.runs,
      out.latest_landing_s);
  return out;
}

// Issue 5: no chattering after landing, on random composite paths with the scenarios' 4096-count encoders.
// Before the banded pose the law saw the odometry's quantised heading through its near-zero gain 1/(3T):
// 78,168 alternations over these 200 runs (worst run 5,248, every run). What remains is not the sensor: the
// same campaign with ideal encoders (next test) has about as many. Each is a single reaction to an event of
// the reference or a switch of the law — the target stopping (the landing curve hands over to the heading
// law, whose first step is a full alpha_max T kick and then brakes: -,+,- after the target's own ramp),
// a stop-mode corner, or the landing curve's C_x leaving its band — never a sustained alternation. The bound:
// at most one run in twenty has one, and no run more than three (6 in 6 runs, worst 1, measured; 8 in 6, worst 3,
// before the sampled laws planned with the acceleration the target leaves).
void expect_no_chattering(const ChatterCampaign& c) {
  EXPECT_EQ(c.never_landed, 0);
  EXPECT_LE(c.alternations, c.runs / 20);
  EXPECT_LE(c.worst_run, 3);
}

TEST(BangBangCampaign, NoChatteringAfterLandingWithQuantisedEncoders) { expect_no_chattering(chatter_campaign(4096)); }

// The same paths with ideal encoders (2^24 counts/rev): what the law itself does at reference events.
TEST(BangBangCampaign, NoChatteringAfterLandingWithIdealEncoders) { expect_no_chattering(chatter_campaign(1 << 24)); }

}  // namespace
}  // namespace huygens
