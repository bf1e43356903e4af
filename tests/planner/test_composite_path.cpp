// Composite paths: exact geometry, clothoid transitions, lane changes, and >= 10,000 random paths checked
// against an independent numerical integration of the heading.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "huygens/planner/lane_change.hpp"
#include "huygens/planner/path_builder.hpp"
#include "support/random_paths.hpp"

namespace huygens {
namespace {

const Limits kPaperLimits{0.2, 0.2, M_PI / 4, M_PI / 4};

// End pose by integrating cos/sin of the (quadratic) heading with 8-point Gauss-Legendre on short pieces:
// independent of the Fresnel evaluation.
Pose2 integrate(const CompositePath& path) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  Pose2 p = path.start_pose();
  for (const PathPiece& pc : path.pieces()) {
    if (pc.kind == PieceKind::kTurn) {
      p.theta_rad += pc.turn_angle_rad;
      continue;
    }
    const double kmax = std::max(std::abs(pc.kappa0_per_m), std::abs(pc.kappa1()));
    const int n = 1 + static_cast<int>(pc.length_m * kmax / 0.05 + pc.length_m / 0.5);
    const double h = pc.length_m / n;
    double cx = 0, cy = 0;
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < 4; ++i)
        for (int sg : {-1, 1}) {
          const double u = (k + 0.5) * h + sg * x[i] * h / 2;
          const double th = p.theta_rad + pc.kappa0_per_m * u + 0.5 * pc.sigma_per_m2 * u * u;
          cx += w[i] * h / 2 * std::cos(th);
          cy += w[i] * h / 2 * std::sin(th);
        }
    p.x_m += cx;
    p.y_m += cy;
    p.theta_rad += pc.kappa0_per_m * pc.length_m + 0.5 * pc.sigma_per_m2 * pc.length_m * pc.length_m;
  }
  return p;
}

TEST(CompositePath, ReferencePathInStopModeIsTheExactGeometry) {
  PathSpec spec;
  spec.transitions = TransitionMode::kStop;
  spec.segments = {{SegmentType::kLine, 5.0}, {SegmentType::kArc, 0.0, 1.0, M_PI / 2}, {SegmentType::kLine, 5.0}};
  const BuildPathResult b = build_path(spec, kPaperLimits);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  EXPECT_NEAR(b.path.length(), 10.0 + M_PI / 2, 1e-14);
  EXPECT_NEAR(b.path.end_pose().x_m, 6.0, 1e-14);
  EXPECT_NEAR(b.path.end_pose().y_m, 6.0, 1e-14);
  EXPECT_NEAR(b.path.end_pose().theta_rad, M_PI / 2, 1e-15);
  EXPECT_TRUE(b.transitions.empty());
  EXPECT_EQ(b.end_position_shift_m, 0.0);
}

TEST(CompositePath, ClothoidTransitionsFollowTheSizingRuleAndKeepLengthAndHeading) {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 5.0}, {SegmentType::kArc, 0.0, 1.0, M_PI / 2}, {SegmentType::kLine, 5.0}};
  const BuildPathResult b = build_path(spec, kPaperLimits);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  ASSERT_EQ(b.transitions.size(), 2u);
  // v* = min(0.2, (pi/4)/1) = 0.2; length = |dkappa| v*^2 / alpha_max = 0.04 / (pi/4).
  for (const TransitionInfo& t : b.transitions) {
    EXPECT_NEAR(t.length_m, 0.04 / (M_PI / 4), 1e-15);
    EXPECT_FALSE(t.shortened);
  }
  EXPECT_NEAR(b.path.length(), 10.0 + M_PI / 2, 1e-13);
  EXPECT_NEAR(b.path.end_pose().theta_rad, M_PI / 2, 1e-14);
  EXPECT_GT(b.end_position_shift_m, 0.0);
  EXPECT_LT(b.end_position_shift_m, 1e-3);
}

TEST(CompositePath, TooShortSegmentShortensItsTransitions) {
  PathSpec spec;
  spec.segments = {{SegmentType::kArc, 0.0, 0.5, 1.0}, {SegmentType::kLine, 0.01}, {SegmentType::kArc, 0.0, 0.5, -1.0}};
  const BuildPathResult b = build_path(spec, {2.0, 1.0, 3.0, 1.0});
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  ASSERT_EQ(b.transitions.size(), 2u);
  for (const TransitionInfo& t : b.transitions) {
    EXPECT_TRUE(t.shortened);
    EXPECT_LT(t.length_m, t.desired_length_m);
  }
  EXPECT_NEAR(b.transitions[0].length_m + b.transitions[1].length_m, 0.02, 1e-15);  // the line is used up
}

TEST(LaneChange, ReachesTheOffsetWithTheHeadingUnchanged) {
  for (double offset : {0.5, -0.5, 0.01, 1.5}) {
    PathSpec spec;
    spec.start = {1.0, 2.0, 0.3};
    spec.segments = {{SegmentType::kLaneChange, 2.0, 0.0, 0.0, offset}};
    const BuildPathResult b = build_path(spec, kPaperLimits);
    ASSERT_TRUE(b.status.ok()) << b.status.message;
    const Pose2 rel = relative_pose(spec.start, b.path.end_pose());
    EXPECT_NEAR(rel.x_m, 2.0, 1e-12);
    EXPECT_NEAR(rel.y_m, offset, 1e-12);
    EXPECT_NEAR(rel.theta_rad, 0.0, 1e-14);
    EXPECT_EQ(b.path.pieces().size(), 4u);
  }
  std::string why;
  EXPECT_FALSE(lane_change_feasible(3.0, 2.0, &why));
  EXPECT_NE(why.find("offset 3 m is too large for length 2 m"), std::string::npos) << why;
  EXPECT_FALSE(lane_change_feasible(0.0, 2.0, &why));
}

TEST(PathSpecValidation, NamesTheSegmentAndTheValue) {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 1.0}, {SegmentType::kLine, 1.0}, {SegmentType::kArc, 0.0, -0.5, 1.0}};
  EXPECT_EQ(validate_path_spec(spec).message, "segment 3 (arc): radius -0.5 m must be positive");
  spec.segments = {{SegmentType::kTurn, 0.0, 0.0, NAN}};
  EXPECT_EQ(validate_path_spec(spec).code, StatusCode::kBadInput);
  spec.segments.clear();
  EXPECT_EQ(validate_path_spec(spec).message, "path has no segments");
  // A line CompositePath would drop as round-off leaves a path of no length (an empty trajectory): refused.
  spec.segments = {{SegmentType::kLine, 1e-12}};
  EXPECT_EQ(validate_path_spec(spec).message, "segment 1 (line): length 1e-12 m must exceed 1e-12 m");
  spec.segments = {{SegmentType::kLine, 2e-12}};
  EXPECT_TRUE(validate_path_spec(spec).ok());
}

TEST(CompositePath, RandomPathsAreContinuousAndMatchNumericalIntegration) {
  std::mt19937_64 rng(20261214);
  const int cases = testing::random_case_count(10000);
  for (int c = 0; c < cases; ++c) {
    const PathSpec spec = testing::random_path_spec(rng);
    const Limits lim = testing::random_limits(rng);
    const BuildPathResult b = build_path(spec, lim);
    ASSERT_TRUE(b.status.ok()) << "case " << c << ": " << b.status.message;
    const CompositePath& path = b.path;
    const auto& pieces = path.pieces();
    double length = 0.0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      length += pieces[i].length_m;
      if (i + 1 == pieces.size()) break;
      // Position and heading continuous; curvature continuous between curves in clothoid mode.
      const Pose2 end = path.eval_piece(i, pieces[i].length_m).pose;
      const Pose2& next = pieces[i + 1].start;
      ASSERT_NEAR(end.x_m, next.x_m, 1e-12) << "case " << c << " piece " << i;
      ASSERT_NEAR(end.y_m, next.y_m, 1e-12);
      if (pieces[i].kind == PieceKind::kCurve) {
        ASSERT_NEAR(end.theta_rad, next.theta_rad, 1e-12);
      }
      if (spec.transitions == TransitionMode::kClothoid && pieces[i].kind == PieceKind::kCurve &&
          pieces[i + 1].kind == PieceKind::kCurve) {
        ASSERT_NEAR(pieces[i].kappa1(), pieces[i + 1].kappa0_per_m, 1e-9 * (1.0 + std::abs(pieces[i].kappa1())))
            << "case " << c << " piece " << i;
      }
    }
    ASSERT_NEAR(length, path.length(), 1e-12 * (1.0 + length));
    const Pose2 ref = integrate(path);
    const double tol = 1e-10 * (1.0 + path.length());
    ASSERT_NEAR(path.end_pose().x_m, ref.x_m, tol) << "case " << c;
    ASSERT_NEAR(path.end_pose().y_m, ref.y_m, tol) << "case " << c;
    ASSERT_NEAR(path.end_pose().theta_rad, ref.theta_rad, 1e-12 * (1.0 + std::abs(ref.theta_rad)));
    // The requested heading change is kept exactly in both modes.
    ASSERT_NEAR(b.end_heading_shift_rad, 0.0, 1e-11) << "case " << c;
  }
}

}  // namespace
}  // namespace huygens
