// The limits hold on the continuous profile and on its samples at the scales where round-off used to leak
// through (issue 24): each case below failed before the mechanism named beside it, by 1e-9 to 1e-6 relative
// (speed_profile.hpp, "Within limits by construction"). Degenerate geometry that the absolute arc length
// cannot carry is refused by validate_path_spec instead.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/lane_change.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "support/profile_checks.hpp"
#include "support/random_paths.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

const Limits kPaper{0.2, 0.2, M_PI / 4, M_PI / 4};

SegmentSpec line(double l) { return {SegmentType::kLine, l}; }
SegmentSpec arc(double r, double a) { return {SegmentType::kArc, 0.0, r, a}; }
SegmentSpec lane(double length, double offset) { return {SegmentType::kLaneChange, length, 0.0, 0.0, offset}; }

PathSpec spec_of(std::vector<SegmentSpec> segments, TransitionMode mode = TransitionMode::kClothoid) {
  PathSpec spec;
  spec.segments = std::move(segments);
  spec.transitions = mode;
  return spec;
}

/// Builds, profiles and samples (rows every duration / rows); every limit within the contract on the
/// continuous profile, and the samples pass the checker (limits and kinematic consistency).
::testing::AssertionResult plans_within_limits(const PathSpec& spec, const Limits& lim, int rows = 200) {
  const BuildPathResult b = build_path(spec, lim);
  if (!b.status.ok()) return ::testing::AssertionFailure() << "build: " << b.status.message;
  const ProfileResult p = compute_speed_profile(b.path, lim);
  if (!p.status.ok()) return ::testing::AssertionFailure() << "profile: " << p.status.message;
  if (!(std::isfinite(p.duration_s) && p.duration_s > 0.0))
    return ::testing::AssertionFailure() << "duration " << p.duration_s << " s";
  // Contiguous in s: only touch points (at most 1e-12 of a span) are left out between arcs.
  for (std::size_t i = 1; i < p.arcs.size(); ++i) {
    const double gap = p.arcs[i].s0_m - p.arcs[i - 1].s1_m;
    if (std::abs(gap) > 1e-12 * p.length_m)
      return ::testing::AssertionFailure() << "a gap of " << gap << " m before arc " << i << " at s " << p.arcs[i].s0_m;
  }
  const testing::ProfileExcess w = testing::worst_profile_excess(p, lim, 16);
  if (w.excess > tol::kLimitRel) {
    return ::testing::AssertionFailure() << w.quantity << " exceeds its limit by " << w.excess << " (relative) at t "
                                         << w.t_s << " s, arc " << w.arc << " ("
                                         << profile_constraint_name(p.arcs[w.arc].constraint) << ")";
  }
  const Trajectory t = sample_trajectory(b.path, p, {p.duration_s / rows});
  if (auto r = testing::TrajectoryWithinLimits(t, lim); !r) return r;
  return testing::KinematicallyConsistent(t, lim);
}

TEST(ProfileLimits, MicrosecondRampsLateInThePathKeepTheSampledIncrementsWithinAmax) {
  // examples/reference_stop.yaml with a_max 1e5: the last ramp lasts 2 us at t = 58 s, where t0 + dt rounded
  // down left |dv| / (a_max (t1 - t0)) = 1 + 2e-9 between its rows (stored end times are rounded up now).
  const Limits lim{0.2, 1e5, M_PI / 4, M_PI / 4};
  const PathSpec spec = spec_of({line(5.0), arc(1.0, M_PI / 2), line(5.0)}, TransitionMode::kStop);
  EXPECT_TRUE(plans_within_limits(spec, lim, 6000));
  // A turn in place with 0.8 us omega ramps at t = 26 s: its phases store the alpha of their rounded durations.
  const SegmentSpec turn{SegmentType::kTurn, 0.0, 0.0, 1.0};
  EXPECT_TRUE(plans_within_limits(spec_of({line(5.0), turn, line(5.0)}), {0.2, 1e5, M_PI / 4, 1e6}, 6000));
  const ProfileResult p = compute_speed_profile(build_path(spec, lim).path, lim);
  for (const ProfileArc& a : p.arcs)
    if (a.kind == ProfileArc::Kind::kLinear) {
      EXPECT_LE(std::abs(a.v1_mps - a.v0_mps), lim.a_max_mps2 * (a.t1_s - a.t0_s) * (1.0 + 4e-16));
    }
}

TEST(ProfileLimits, ACentimetreAtATenthOfAMillimetrePerSecondStaysBelowVmax) {
  // The ramps are 5e-11 m long at the ends of a 1 cm line: their intersections with v_max, found in
  // absolute arc length, put u 1e-8 above v_max^2 (arc end speeds are clamped to the MVC now).
  EXPECT_TRUE(plans_within_limits(spec_of({line(0.01)}), {1e-4, 100.0, M_PI / 4, M_PI / 4}));
}

TEST(ProfileLimits, SharpLaneChangesStayWithinLimits) {
  // Lane changes of 1 cm to 10 m up to the feasibility edge, alone or after a line, under random limits:
  // tangencies of a bound with the MVC (the envelope's tie rule, the passes' contact test), alpha arcs
  // ending where kappa -> 0 (evaluation from the end of smaller curvature, a backward arc's own anchor).
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int cases = testing::random_case_count(3000);
  for (int c = 0; c < cases; ++c) {
    const double length = std::pow(10.0, -2.0 + 3.0 * u01(rng));
    const double ratio = 1e-3 + (lane_change_max_ratio() - 2e-3) * u01(rng);
    PathSpec spec = spec_of({lane(length, (u01(rng) < 0.5 ? -1.0 : 1.0) * ratio * length)});
    if (c % 2 == 1) spec.segments.insert(spec.segments.begin(), line(1.0));
    const Limits lim = testing::random_limits(rng);
    ASSERT_TRUE(plans_within_limits(spec, lim, 50)) << "case " << c;
  }
}

TEST(ProfileLimits, ABoundLeavingTheOmegaLimitTangentiallyKeepsAmax) {
  // A 3 cm lane change: the forward pass leaves the omega limit where it gets steeper than a_max, along a
  // line tangent to it; the roots of their difference near the touch point are only sqrt(eps)-accurate, and
  // their spurious sign changes read as the line rising above it. The pass stepped past them in steps of
  // 1e-13 of the span, which the envelope merged into the omega arc, riding it 3e-12 m too far (a 5e-9 over
  // a_max); with the envelope's tie rule alone the ~100 steps, too short to be arcs, leave a 5e-14 m gap.
  const PathSpec spec = spec_of({lane(0.030187562974619123, 0.0089196266586765004)});
  EXPECT_TRUE(
      plans_within_limits(spec, {1.6975657480908961, 0.21572467648130389, 0.30312588339227775, 4.8049467866214703}));
}

TEST(ProfileLimits, ABackwardAlphaArcEndingNearZeroCurvatureKeepsAmax) {
  // Case 72684 of the 314159 campaign (test_profile_grid.cpp): the backward pass leaves the alpha limit at
  // kappa = 3.8e-5 / m at the end of the arc's transition; recomputed there in forward terms, kappa was off by
  // 8e-13 and the arc's a by 3e-8 (alpha / (a_max kappa) = 3e4 times as much).
  const PathSpec spec =
      spec_of({arc(2.4362724603486337, -2.1795255489794418), lane(3.8041941006350033, -0.45517073832812815),
               line(3.916761802287327), line(2.1056822591989204)});
  EXPECT_TRUE(
      plans_within_limits(spec, {1.7860551350696801, 0.738099333582659, 1.43643214710984, 0.82179027407738925}));
}

TEST(ProfileLimits, TheOmegaLimitEndsWhereItGetsSteeperThanAmaxToFullPrecision) {
  // Case 9876 of the campaign below: the backward pass leaves the omega limit at kappa = k0 / 150, where the
  // root of |ks| W - a k^3 expanded about the far end was 4e-10 off in x, 1.2e-9 in a (now in closed form).
  const PathSpec spec = spec_of({lane(0.62336596873715566, 0.32020536472089073)});
  EXPECT_TRUE(
      plans_within_limits(spec, {40.336549712564441, 82.503456788859182, 0.011523522336948372, 30.232258695121441}));
}

TEST(ProfileLimits, CrossingsNearZeroCurvatureJoinTheArcsWithoutAJumpInV) {
  // Case 11044 of the campaign below: the forward a-limited line crosses the backward alpha arc at kappa =
  // k0 / 90; as a root of the u k^2 polynomial about x = 0 the crossing was 2e-12 m off, and the two arcs
  // met with a 1.6e-10 m/s jump in v, which the sampled |dv| <= a_max h test saw over a 1 ms row interval
  // (crossings with an inverse-square curve are polished on the curves' own values now).
  const PathSpec spec =
      spec_of({lane(2.421366340819318, -0.2543896604738341), lane(4.6924831272036052, 2.4735669944542025)},
              TransitionMode::kStop);
  const Limits lim{27.619109271448018, 87.753374649118825, 0.010064319764950978, 0.9016766800519227};
  EXPECT_TRUE(plans_within_limits(spec, lim, 50));
  const ProfileResult p = compute_speed_profile(build_path(spec, lim).path, lim);
  for (std::size_t i = 1; i < p.arcs.size(); ++i)
    EXPECT_NEAR(p.arcs[i].v0_mps, p.arcs[i - 1].v1_mps, 1e-12 * lim.v_max_mps) << "arc " << i;
}

TEST(ProfileLimits, RandomPathsUnderLimitsSpanningFourDecadesStayWithinLimits) {
  std::mt19937_64 rng(1729);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto decades = [&] { return std::pow(10.0, -2.0 + 4.0 * u01(rng)); };
  const int cases = testing::random_case_count(2000);
  for (int c = 0; c < cases; ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 6);
    const Limits lim{decades(), decades(), decades(), decades()};
    ASSERT_TRUE(plans_within_limits(spec, lim, 50)) << "case " << c;
  }
}

TEST(ProfileLimits, TheSameAtEveryScale) {
  // Lengths scaled by 1e-6 .. 1e3 and time by 1e-2 .. 1e2 (limits scaled to match): the profile is
  // the same motion, so the passes' tolerances must be relative to each span (they were absolute).
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int cases = testing::random_case_count(300);
  for (int c = 0; c < cases; ++c) {
    PathSpec spec = testing::random_path_spec(rng, 6);
    const Limits base = testing::random_limits(rng);
    const double length = std::pow(10.0, -6.0 + 9.0 * u01(rng)), time = std::pow(10.0, -2.0 + 4.0 * u01(rng));
    for (SegmentSpec& s : spec.segments) {
      s.length_m *= length;
      s.radius_m *= length;
      s.offset_m *= length;
    }
    const Limits lim{base.v_max_mps * length / time, base.a_max_mps2 * length / (time * time),
                     base.omega_max_radps / time, base.alpha_max_radps2 / (time * time)};
    ASSERT_TRUE(plans_within_limits(spec, lim)) << "case " << c << " length x " << length << " time x " << time;
  }
}

TEST(ProfileLimits, AMicrometreLaneChangeAndATenNanometreArcArePlanned) {
  // A 1e-6 m lane change has clothoids of sharpness 1e13 / m^2 and features of 3e-14 m: with the passes'
  // absolute 1e-13 m skip the profile stayed at v = 0 (infinite duration).
  EXPECT_TRUE(plans_within_limits(spec_of({lane(1e-6, 0.5e-6)}), {1.0, 1.0, 1.0, 1.0}));
  EXPECT_TRUE(plans_within_limits(spec_of({lane(1e-6, 0.3e-6)}), kPaper));
  EXPECT_TRUE(plans_within_limits(spec_of({arc(1e-8, 1.0)}), kPaper));
  // Sharp, but within curvature x path length 1e6 (below): planned.
  EXPECT_TRUE(plans_within_limits(spec_of({line(5.0), arc(2e-5, 1.0), line(5.0)}), kPaper, 6000));
  EXPECT_TRUE(plans_within_limits(spec_of({line(5.0), lane(1e-4, 0.5e-4), line(5.0)}), kPaper, 6000));
}

TEST(ProfileLimits, AMicrometreLaneChangeRunsThroughWithoutStopping) {
  // Its pieces meet at kappa = 3e6 / m, where kappa0 + sigma len is rounded by 5e-10 / m, and it ends on a
  // rounded zero of 5e-10 / m: both are continuity to round-off, not curvature jumps that force a stop.
  const BuildPathResult b = build_path(spec_of({lane(1e-6, 0.5e-6), line(1e-6)}), kPaper);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  const ProfileResult p = compute_speed_profile(b.path, kPaper);
  ASSERT_TRUE(p.status.ok()) << p.status.message;
  for (std::size_t i = 0; i + 1 < p.arcs.size(); ++i) EXPECT_GT(p.arcs[i].v1_mps, 0.0) << "arc " << i;
}

TEST(PathSpecValidation, RefusesCurvatureTooTightForThePathLengthNamingTheSegment) {
  // At s = 10 m a curvature of 1e8 / m has its heading rounded by 1e8 ulp(10) = 2e-7 rad, and the sampled
  // heading fails the checker's consistency test (1e-9 rad): refused up front.
  Status s = validate_path_spec(spec_of({line(5.0), arc(1e-8, 1.0), line(5.0)}));
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(s.message.rfind("segment 2 (arc): radius 1e-08 m is too tight for a path of 10 m: curvature x path "
                            "length 1e+09 exceeds 1e+06",
                            0),
            0u)
      << s.message;
  s = validate_path_spec(spec_of({line(5.0), lane(1e-6, 0.5e-6), line(5.0)}));
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(s.message.rfind("segment 2 (lane_change): peak curvature 3.12999e+06 1/m is too tight", 0), 0u)
      << s.message;
  // An arc or a lane change so short that its pieces would be dropped (losing its turn or its offset).
  s = validate_path_spec(spec_of({line(1.0), arc(1e-12, 0.5)}));
  EXPECT_EQ(s.message, "segment 2 (arc): length 5e-13 m (radius x angle) must exceed 1e-12 m");
  s = validate_path_spec(spec_of({lane(2e-12, 1e-12)}));
  EXPECT_EQ(s.message.rfind("segment 1 (lane_change): length 2e-12 m is too short", 0), 0u) << s.message;
  // Without the refusal (the pieces chained by hand) the lane change after 5 m is profiled within limits, but
  // its sampled heading fails the checker's consistency test.
  const std::array<PieceDesc, 4> lc = lane_change_pieces(0.5e-6, 1e-6, 1);
  std::vector<PieceDesc> pieces{{PieceKind::kCurve, PieceRole::kSegment, 0, 5.0}};
  pieces.insert(pieces.end(), lc.begin(), lc.end());
  pieces.push_back({PieceKind::kCurve, PieceRole::kSegment, 2, 5.0});
  const CompositePath path({}, pieces);
  const ProfileResult p = compute_speed_profile(path, kPaper);
  ASSERT_TRUE(p.status.ok());
  EXPECT_LE(testing::worst_profile_excess(p, kPaper, 16).excess, tol::kLimitRel);
  EXPECT_FALSE(testing::KinematicallyConsistent(sample_trajectory(path, p, {0.01}), kPaper));
}

}  // namespace
}  // namespace huygens
