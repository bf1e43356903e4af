// Method A: the sampled bang-bang law (no overshoot, no chattering), the landing curve and its bounds, and
// the tracker on a straight line (its campaign on random planned paths is in test_tracking.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/planner/path_builder.hpp"
#include "huygens/tracking/bang_bang.hpp"
#include "huygens/tracking/simulator.hpp"

namespace huygens {
namespace {

const DiffDriveGeometry kRobot{0.05, 0.4};
const Limits kPaper{0.2, 0.2, M_PI / 4, M_PI / 4};

PlannedReference plan(const PathSpec& spec, const Limits& reference_limits) {
  BuildPathResult b = build_path(spec, reference_limits);
  ProfileResult p = compute_speed_profile(b.path, reference_limits);
  return PlannedReference(std::move(b.path), std::move(p));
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
      if (settled < 0 && std::abs(run.e[k]) < 1e-9 * std::abs(e0) && std::abs(run.r[k]) < 1e-9) settled = static_cast<int>(k);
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
    if (std::abs(s.errors.e_y_m) >= 1e-3) landed = NAN;
    else if (std::isnan(landed)) landed = s.t_s;
  }
  return landed;
}

SimulationResult straight_line_run(int counts_per_rev) {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 4.0}};
  const PlannedReference ref = plan(spec, kPaper.scaled(0.5));
  BangBangTracker ctl;
  SimulationOptions opt;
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
  // a sample allows (alpha_max T) are the sensor's resolution, not the law.
  const double significant = 0.01 * kPaper.alpha_max_radps2 * 0.02;
  int chatter = 0;
  for (std::size_t k = 3; k < r.samples.size(); ++k) {
    if (r.samples[k].t_s < landed) continue;
    double a[3];
    for (int j = 0; j < 3; ++j) a[j] = r.samples[k - j].command.omega_radps - r.samples[k - j - 1].command.omega_radps;
    const bool all_significant = std::abs(a[0]) > significant && std::abs(a[1]) > significant && std::abs(a[2]) > significant;
    if (all_significant && (a[0] > 0) != (a[1] > 0) && (a[1] > 0) != (a[2] > 0)) ++chatter;
  }
  EXPECT_EQ(chatter, 0);
}

TEST(BangBangTracker, QuantisedEncodersOnlyDitherTheLandedRobot) {
  // With 4096 counts/rev the heading estimate moves in steps of about 0.4 mrad; the landed robot stays
  // within 1 mm of the line and its commands within a small band.
  const SimulationResult r = straight_line_run(4096);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double landed = land(r);
  ASSERT_FALSE(std::isnan(landed));
  EXPECT_LT(landed, 5.0);
  for (const TrackingSample& s : r.samples)
    if (s.t_s > landed) {
      EXPECT_LT(std::abs(s.command.omega_radps), 0.05) << s.t_s;
    }
}

}  // namespace
}  // namespace huygens
