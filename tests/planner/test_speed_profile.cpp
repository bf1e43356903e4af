// The exact speed profile against closed-form optima, and its behaviour at the boundaries.
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

constexpr double kRel = 1e-9;  // closed-form cases match to this (relative)
const Limits kPaper{0.2, 0.2, M_PI / 4, M_PI / 4};

ProfileResult profile_of(const std::vector<SegmentSpec>& segs, const Limits& lim,
                         TransitionMode mode = TransitionMode::kStop, ProfileOptions opt = {}) {
  PathSpec spec;
  spec.segments = segs;
  spec.transitions = mode;
  const BuildPathResult b = build_path(spec, lim);
  EXPECT_TRUE(b.status.ok()) << b.status.message;
  return compute_speed_profile(b.path, lim, opt);
}

SegmentSpec line(double l) { return {SegmentType::kLine, l}; }
SegmentSpec arc(double r, double a) { return {SegmentType::kArc, 0.0, r, a}; }
SegmentSpec turn(double a) { return {SegmentType::kTurn, 0.0, 0.0, a}; }

TEST(SpeedProfile, LineTrapezoid) {
  const ProfileResult p = profile_of({line(5.0)}, kPaper);
  ASSERT_TRUE(p.status.ok()) << p.status.message;
  EXPECT_NEAR(p.duration_s, 5.0 / 0.2 + 0.2 / 0.2, kRel * 26.0);
  ASSERT_EQ(p.arcs.size(), 3u);
  EXPECT_EQ(p.arcs[1].constraint, ProfileConstraint::kVelocity);
}

TEST(SpeedProfile, LineTriangle) {
  const ProfileResult p = profile_of({line(0.02)}, kPaper);
  EXPECT_NEAR(p.duration_s, 2.0 * std::sqrt(0.02 / 0.2), kRel);
  ASSERT_EQ(p.arcs.size(), 2u);
  EXPECT_NEAR(p.arcs[0].v1_mps, std::sqrt(0.2 * 0.02), 1e-15);
}

TEST(SpeedProfile, ArcWithOmegaBinding) {
  // v_c = omega_max r = 0.3927 < v_max; a = a_max (alpha/kappa = 5 is looser).
  const Limits lim{1.0, 0.2, M_PI / 4, 10.0};
  const double r = 0.5, len = r * M_PI, vc = M_PI / 4 * r;
  const ProfileResult p = profile_of({arc(r, M_PI)}, lim);
  EXPECT_NEAR(p.duration_s, len / vc + vc / 0.2, kRel * p.duration_s);
  EXPECT_EQ(p.arcs[1].constraint, ProfileConstraint::kOmega);
}

TEST(SpeedProfile, ArcWithAlphaBindingOnAcceleration) {
  // kappa = 10: a <= alpha_max / kappa = 0.0785 < a_max; v_c = omega_max / kappa = 0.0785.
  const double r = 0.1, len = r * M_PI, k = 10.0, vc = M_PI / 4 / k, acc = M_PI / 4 / k;
  const ProfileResult p = profile_of({arc(r, M_PI)}, kPaper);
  EXPECT_NEAR(p.duration_s, len / vc + vc / acc, kRel * p.duration_s);
  EXPECT_EQ(p.arcs.front().constraint, ProfileConstraint::kAlphaAccel);
  EXPECT_EQ(p.arcs.back().constraint, ProfileConstraint::kAlphaDecel);
}

TEST(SpeedProfile, TurnInPlaceTrapezoidAndTriangle) {
  EXPECT_NEAR(profile_of({turn(M_PI / 2)}, kPaper).duration_s, (M_PI / 2) / (M_PI / 4) + 1.0, kRel);
  EXPECT_NEAR(profile_of({turn(-0.5)}, kPaper).duration_s, 2.0 * std::sqrt(0.5 / (M_PI / 4)), kRel);
  const ProfileResult p = profile_of({turn(-0.5)}, kPaper);
  EXPECT_NEAR(p.at(p.duration_s).turned_rad, -0.5, 1e-15);
}

TEST(SpeedProfile, ConsecutiveTurnsOfOneSignAreOneRotation) {
  // Two quarter turns in a row are the half turn: one trapezoid (pi / omega_max + omega_max / alpha_max = 5 s),
  // not two rest-to-rest quarter turns (2 x 3 s), in both transition modes; the rows end at the summed heading.
  // Turns of opposite signs stay two rotations (the path turns back).
  const double half = M_PI / (M_PI / 4) + 1.0;
  for (TransitionMode mode : {TransitionMode::kStop, TransitionMode::kClothoid}) {
    PathSpec spec;
    spec.segments = {turn(M_PI / 2), turn(M_PI / 2)};
    spec.transitions = mode;
    const BuildPathResult b = build_path(spec, kPaper);
    ASSERT_TRUE(b.status.ok()) << b.status.message;
    const ProfileResult p = compute_speed_profile(b.path, kPaper);
    ASSERT_TRUE(p.status.ok()) << p.status.message;
    EXPECT_NEAR(p.duration_s, half, kRel * half);
    const Trajectory traj = sample_trajectory(b.path, p, {0.01});
    ASSERT_FALSE(traj.samples.empty());
    EXPECT_NEAR(traj.samples.back().theta_rad, M_PI, 1e-12);
    EXPECT_NEAR(traj.samples.back().omega_radps, 0.0, 1e-12);
  }
  EXPECT_NEAR(profile_of({turn(0.5), turn(0.25), line(1.0), turn(1.0)}, kPaper).duration_s,
              profile_of({turn(0.75), line(1.0), turn(1.0)}, kPaper).duration_s, 1e-12);
  const double quarter = (M_PI / 2) / (M_PI / 4) + 1.0;
  EXPECT_NEAR(profile_of({turn(M_PI / 2), turn(-M_PI / 2)}, kPaper).duration_s, 2.0 * quarter, kRel);
}

TEST(SpeedProfile, ReferenceCaseWithStops) {
  // 5 m line + quarter arc r = 1 m + 5 m line, stop at each curvature jump: three rest-to-rest segments.
  const ProfileResult p = profile_of({line(5.0), arc(1.0, M_PI / 2), line(5.0)}, kPaper);
  ASSERT_TRUE(p.status.ok());
  EXPECT_NEAR(p.duration_s, 60.853981634, 1e-9);
  EXPECT_NEAR(p.duration_s, (10.0 + M_PI / 2) / 0.2 + 3.0, kRel * p.duration_s);
}

TEST(SpeedProfile, ReferenceCaseWithClothoidsIsFasterAndWithinLimits) {
  const ProfileResult stop = profile_of({line(5.0), arc(1.0, M_PI / 2), line(5.0)}, kPaper);
  PathSpec spec;
  spec.segments = {line(5.0), arc(1.0, M_PI / 2), line(5.0)};
  const BuildPathResult b = build_path(spec, kPaper);
  const ProfileResult p = compute_speed_profile(b.path, kPaper);
  ASSERT_TRUE(p.status.ok());
  // The transitions are sized so that the robot keeps v_max through them: only the two end ramps remain.
  EXPECT_NEAR(p.duration_s, b.path.length() / 0.2 + 1.0, kRel * p.duration_s);
  EXPECT_LT(p.duration_s, stop.duration_s - 1.9);
  const Trajectory t = sample_trajectory(b.path, p, {0.01});
  EXPECT_TRUE(testing::TrajectoryWithinLimits(t, kPaper));
  EXPECT_TRUE(testing::KinematicallyConsistent(t, kPaper));
}

TEST(SpeedProfile, StartAndEndSpeeds) {
  ProfileOptions opt;
  opt.v_start_mps = 0.2;
  const ProfileResult p = profile_of({line(5.0)}, kPaper, TransitionMode::kStop, opt);
  ASSERT_TRUE(p.status.ok());
  EXPECT_NEAR(p.duration_s, (5.0 - 0.1) / 0.2 + 1.0, kRel * p.duration_s);
  opt.v_end_mps = 0.1;
  const ProfileResult q = profile_of({line(5.0)}, kPaper, TransitionMode::kStop, opt);
  EXPECT_NEAR(q.duration_s, (5.0 - 0.075) / 0.2 + 0.5, kRel * q.duration_s);
  // Too fast to stop within 1 cm: no solution, and the message says which speed.
  ProfileOptions fast;
  fast.v_start_mps = 0.2;
  const ProfileResult r = profile_of({line(0.01)}, kPaper, TransitionMode::kStop, fast);
  EXPECT_EQ(r.status.code, StatusCode::kNoSolution);
  EXPECT_NE(r.status.message.find("v_start"), std::string::npos) << r.status.message;
  // Faster than the arc allows at its start.
  const ProfileResult s = profile_of({arc(0.1, 1.0)}, kPaper, TransitionMode::kStop, fast);
  EXPECT_EQ(s.status.code, StatusCode::kNoSolution);
  // A turn in place needs rest.
  const ProfileResult t = profile_of({turn(1.0), line(1.0)}, kPaper, TransitionMode::kStop, fast);
  EXPECT_EQ(t.status.code, StatusCode::kBadInput);
}

TEST(SpeedProfile, ZeroCurvatureWithCurvatureRateBoundsTheSpeed) {
  // Inside a lane change kappa = 0 with kappa' != 0: there v^2 <= alpha_max / |kappa'|.
  const Limits lim{5.0, 5.0, 5.0, 0.5};
  PathSpec spec;
  spec.segments = {{SegmentType::kLaneChange, 2.0, 0.0, 0.0, 0.5}};
  const BuildPathResult b = build_path(spec, lim);
  const ProfileResult p = compute_speed_profile(b.path, lim);
  ASSERT_TRUE(p.status.ok());
  const PathPiece& mid = b.path.pieces()[2];  // starts at kappa = 0
  const double vcap = std::sqrt(lim.alpha_max_radps2 / std::abs(mid.sigma_per_m2));
  for (double t = 0; t <= p.duration_s; t += 1e-3) {
    const ProfileState st = p.at(t);
    if (std::abs(st.s_m - mid.s0_m) < 1e-12) {
      EXPECT_LE(st.v_mps, vcap * (1 + kRel));
    }
  }
  // And the speed at that point is exactly the cap (the profile touches it).
  double v_at_zero = -1.0;
  for (std::size_t i = 0; i < p.arcs.size(); ++i)
    if (std::abs(p.arcs[i].s0_m - mid.s0_m) < 1e-12) v_at_zero = p.arcs[i].v0_mps;
  EXPECT_NEAR(v_at_zero, vcap, 1e-9 * vcap);
}

}  // namespace
}  // namespace huygens
