// plan_trajectory (planner/plan_trajectory.hpp): on an explicit path it is exactly its stages chained by hand; on a
// map it searches the route and ends at the goal, clear of the obstacles; the refinement replaces the planned
// trajectory only when faster; an expired or cancelled deadline stops the route search and the refinement and the
// outcome says so; bad input names the item and the value, and leaves no trajectory.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "support/random_maps.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

const Limits kLimits{0.5, 0.5, 1.0, 1.0};
constexpr double kGoalTolM = 1e-9;      ///< the last row is at the goal position within this [m]
constexpr double kDistanceTolM = 1e-9;  ///< rounding allowed on the required distance [m]

SegmentSpec line(double length) { return {SegmentType::kLine, length}; }
SegmentSpec arc(double radius, double angle) { return {SegmentType::kArc, 0.0, radius, angle}; }

/// 2 m along x, a quarter turn left on a 0.5 m arc, 1 m up: two curvature jumps.
PathSpec l_path() {
  PathSpec spec;
  spec.segments = {line(2.0), arc(0.5, M_PI / 2), line(1.0)};
  return spec;
}

/// A 6 m x 4 m map with a post in the middle of the way from (1, 2) to (5, 2).
RouteSearch post_search() {
  RouteSearch search;
  search.request.map.x_max_m = 6.0;
  search.request.map.y_max_m = 4.0;
  search.request.map.circles.push_back({3.0, 2.0, 0.5});
  search.request.start = {1.0, 2.0, 0.0};
  search.request.goal = {5.0, 2.0, 0.0};
  search.request.footprint_radius_m = 0.2;
  search.options.iterations = 1500;
  return search;
}

/// The same map with a wall across it at x = 3: no route reaches the goal.
RouteSearch walled_search() {
  RouteSearch search = post_search();
  search.request.map.circles.clear();
  search.request.map.polygons.push_back({{{2.9, -1.0}, {3.1, -1.0}, {3.1, 5.0}, {2.9, 5.0}}});
  search.options.iterations = 400;
  return search;
}

void expect_same_rows(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const TrajectorySample &p = a.samples[i], &q = b.samples[i];
    ASSERT_EQ(p.t_s, q.t_s) << "row " << i;
    ASSERT_EQ(p.x_m, q.x_m) << "row " << i;
    ASSERT_EQ(p.y_m, q.y_m) << "row " << i;
    ASSERT_EQ(p.theta_rad, q.theta_rad) << "row " << i;
    ASSERT_EQ(p.v_mps, q.v_mps) << "row " << i;
    ASSERT_EQ(p.omega_radps, q.omega_radps) << "row " << i;
    ASSERT_EQ(p.a_mps2, q.a_mps2) << "row " << i;
    ASSERT_EQ(p.alpha_radps2, q.alpha_radps2) << "row " << i;
  }
}

TEST(PlanTrajectory, AnExplicitPathIsItsStagesChainedByHand) {
  const PlanRequest request{l_path(), kLimits, {0.1, 0.05}};
  PlanOptions options;
  options.dt_s = 0.02;
  const PlanResult r = plan_trajectory(request, options);
  ASSERT_EQ(r.outcome, PlanOutcome::kPlanned) << r.status.message;
  EXPECT_TRUE(r.status.ok());
  EXPECT_EQ(r.stage, PlanStage::kCheck);
  EXPECT_FALSE(r.route);
  EXPECT_FALSE(r.refinement);
  EXPECT_FALSE(r.hit_deadline);
  EXPECT_TRUE(r.report.ok);

  const BuildPathResult built = build_path(l_path(), kLimits);
  const ProfileResult profile = compute_speed_profile(built.path, kLimits, {0.1, 0.05});
  const Trajectory rows = sample_trajectory(built.path, profile, {0.02});
  EXPECT_EQ(r.built.transitions.size(), 2u);
  EXPECT_EQ(r.built.transitions.size(), built.transitions.size());
  EXPECT_EQ(r.profile.duration_s, profile.duration_s);
  EXPECT_EQ(r.trajectory.samples.front().v_mps, 0.1);  // the end speeds were used
  EXPECT_NEAR(r.trajectory.samples.back().v_mps, 0.05, 1e-12);
  expect_same_rows(r.trajectory, rows);
  EXPECT_TRUE(testing::TrajectoryWithinLimits(r.trajectory, kLimits));
  EXPECT_TRUE(testing::KinematicallyConsistent(r.trajectory, kLimits));
}

TEST(PlanTrajectory, TheTransitionsOptionOverridesThePathSpec) {
  PlanOptions options;
  options.transitions = TransitionMode::kStop;
  const PlanResult stop = plan_trajectory({l_path(), kLimits}, options);
  ASSERT_EQ(stop.outcome, PlanOutcome::kPlanned) << stop.status.message;
  EXPECT_EQ(stop.transitions, TransitionMode::kStop);
  EXPECT_TRUE(stop.built.transitions.empty());
  bool stopped_at_the_jump = false;  // the exact geometry: the robot stops where the arc begins, s = 2 m
  for (const TrajectorySample& row : stop.trajectory.samples) {
    stopped_at_the_jump = stopped_at_the_jump || (std::abs(row.s_m - 2.0) < 1e-12 && row.v_mps == 0.0);
  }
  EXPECT_TRUE(stopped_at_the_jump);
  PathSpec spec = l_path();
  spec.transitions = TransitionMode::kStop;
  EXPECT_TRUE(plan_trajectory({spec, kLimits}).built.transitions.empty());  // unset: the request's own
  options.transitions = TransitionMode::kClothoid;
  EXPECT_EQ(plan_trajectory({spec, kLimits}, options).built.transitions.size(), 2u);
}

TEST(PlanTrajectory, OnAMapTheRouteIsSearchedAndTheTrajectoryEndsAtTheGoal) {
  const RouteSearch search = post_search();
  const PlanResult r = plan_trajectory({search, kLimits});
  ASSERT_EQ(r.outcome, PlanOutcome::kPlanned) << r.status.message;
  ASSERT_TRUE(r.route);
  EXPECT_EQ(r.route->result.termination, RouteTermination::kExact);
  EXPECT_TRUE(r.route->options.fillets);
  EXPECT_EQ(r.built.requested_end.x_m, search.request.goal.x_m);
  EXPECT_EQ(r.built.requested_end.y_m, search.request.goal.y_m);
  ASSERT_FALSE(r.trajectory.samples.empty());
  const TrajectorySample& last = r.trajectory.samples.back();
  EXPECT_NEAR(last.x_m, search.request.goal.x_m, kGoalTolM);
  EXPECT_NEAR(last.y_m, search.request.goal.y_m, kGoalTolM);
  const double required = search.request.footprint_radius_m + search.request.map.clearance_m;
  for (const TrajectorySample& row : r.trajectory.samples) {
    ASSERT_GE(testing::independent_clearance(search.request.map, {row.x_m, row.y_m}), required - kDistanceTolM)
        << "t " << row.t_s;
  }
  EXPECT_TRUE(testing::TrajectoryWithinLimits(r.trajectory, kLimits));

  PlanOptions stop;  // the transitions option decides the corners of a route too
  stop.transitions = TransitionMode::kStop;
  const PlanResult turns = plan_trajectory({search, kLimits}, stop);
  ASSERT_EQ(turns.outcome, PlanOutcome::kPlanned) << turns.status.message;
  EXPECT_FALSE(turns.route->options.fillets);
  EXPECT_EQ(turns.transitions, TransitionMode::kStop);
  ASSERT_FALSE(turns.route->result.corners.empty());
  for (const RouteCorner& corner : turns.route->result.corners) EXPECT_FALSE(corner.fillet);
}

TEST(PlanTrajectory, AnApproximateRouteIsPlannedAlongButNotRefined) {
  PlanOptions options;
  options.refine = RefineOptions{};
  const PlanResult r = plan_trajectory({walled_search(), kLimits}, options);
  ASSERT_EQ(r.outcome, PlanOutcome::kPlannedApproximateRoute) << r.status.message;
  EXPECT_EQ(r.status.code, StatusCode::kNoSolution);
  EXPECT_EQ(r.route->result.termination, RouteTermination::kApproximate);
  EXPECT_TRUE(r.has_trajectory());
  EXPECT_TRUE(testing::TrajectoryWithinLimits(r.trajectory, kLimits));
  EXPECT_LT(r.trajectory.samples.back().x_m, 3.0);  // it ends on the start's side of the wall
  EXPECT_FALSE(r.refinement);
}

TEST(PlanTrajectory, AStartInCollisionHasNoSolutionAndNoTrajectory) {
  RouteSearch search = post_search();
  search.request.start = {3.0, 2.6, 0.0};  // 0.1 m from the post, 0.2 m needed
  const PlanResult r = plan_trajectory({search, kLimits});
  EXPECT_EQ(r.outcome, PlanOutcome::kNoSolution);
  EXPECT_EQ(r.stage, PlanStage::kRoute);
  EXPECT_EQ(r.route->result.termination, RouteTermination::kInvalidStart);
  EXPECT_NE(r.status.message.find("start (3, 2.6) is in collision"), std::string::npos) << r.status.message;
  EXPECT_FALSE(r.has_trajectory());
  EXPECT_TRUE(r.trajectory.samples.empty());
}

TEST(PlanTrajectory, TheRefinementReplacesThePlannedTrajectoryWhenFaster) {
  PlanOptions options;
  options.dt_s = 0.02;
  options.refine = RefineOptions{};
  options.refine->intervals = 30;
  const PlanResult r = plan_trajectory({l_path(), kLimits}, options);
  ASSERT_EQ(r.outcome, PlanOutcome::kPlanned) << r.status.message;
  EXPECT_EQ(r.stage, PlanStage::kRefine);
  ASSERT_TRUE(r.refinement);
  EXPECT_EQ(r.refinement->termination, RefineTermination::kImproved);
  EXPECT_TRUE(r.refined());
  EXPECT_FALSE(r.hit_deadline);
  EXPECT_EQ(r.refinement->options.sample_dt_s, 0.02);
  options.refine.reset();
  const PlanResult planned = plan_trajectory({l_path(), kLimits}, options);
  expect_same_rows(r.refinement->warm_start, planned.trajectory);
  EXPECT_LT(r.trajectory.duration(), planned.trajectory.duration());
  EXPECT_EQ(r.trajectory.duration(), r.refinement->result.duration_s);
  EXPECT_TRUE(r.report.ok);
  EXPECT_TRUE(testing::TrajectoryWithinLimits(r.trajectory, kLimits));
}

TEST(PlanTrajectory, AnExpiredOrCancelledDeadlineStopsTheRefinementAndTheOutcomeSaysSo) {
  std::atomic<bool> cancel{true};
  const PlanResult planned = plan_trajectory({l_path(), kLimits});
  for (const Deadline& deadline : {Deadline::after(0.0), Deadline::after(600.0, &cancel)}) {
    SCOPED_TRACE(deadline.has_budget() && !deadline.cancelled() ? "expired" : "cancelled");
    PlanOptions options;
    options.refine = RefineOptions{};
    options.deadline = deadline;
    const PlanResult r = plan_trajectory({l_path(), kLimits}, options);
    EXPECT_EQ(r.outcome, PlanOutcome::kPlannedRefineFellBack) << r.status.message;
    EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
    EXPECT_TRUE(r.hit_deadline);
    ASSERT_TRUE(r.refinement);
    EXPECT_EQ(r.refinement->termination, RefineTermination::kDeadline);
    EXPECT_TRUE(r.refinement->result.hit_deadline);
    EXPECT_EQ(r.refinement->result.iterations, 0);
    EXPECT_NE(r.refinement->reason.find("deadline"), std::string::npos) << r.refinement->reason;
    EXPECT_TRUE(r.has_trajectory());  // the planned trajectory is kept
    expect_same_rows(r.trajectory, planned.trajectory);
  }
}

TEST(PlanTrajectory, AnExpiredDeadlineStopsTheRouteSearch) {
  PlanOptions options;
  options.deadline = Deadline::after(0.0);
  const PlanResult r = plan_trajectory({post_search(), kLimits}, options);
  EXPECT_EQ(r.outcome, PlanOutcome::kNoSolution);
  EXPECT_TRUE(r.hit_deadline);
  EXPECT_EQ(r.route->result.termination, RouteTermination::kTimeout);
  EXPECT_TRUE(r.route->result.stats.time_budget_hit);
  EXPECT_NE(r.status.message.find("(deadline hit)"), std::string::npos) << r.status.message;
  EXPECT_FALSE(r.has_trajectory());
}

TEST(PlanTrajectory, BadInputNamesTheItemAndTheValue) {
  const auto expect_bad = [](const PlanResult& r, PlanStage stage, const std::string& text) {
    EXPECT_EQ(r.outcome, PlanOutcome::kBadInput);
    EXPECT_EQ(r.status.code, StatusCode::kBadInput);
    EXPECT_EQ(r.stage, stage);
    EXPECT_NE(r.status.message.find(text), std::string::npos) << r.status.message;
    EXPECT_FALSE(r.has_trajectory());
    EXPECT_TRUE(r.trajectory.samples.empty());
  };
  PathSpec spec = l_path();
  spec.segments[1].radius_m = -0.5;
  expect_bad(plan_trajectory({spec, kLimits}), PlanStage::kPath, "segment 2 (arc): radius -0.5 m must be positive");
  expect_bad(plan_trajectory({l_path(), {0.0, 0.5, 1.0, 1.0}}), PlanStage::kPath, "v_max 0 m/s");
  PlanOptions options;
  options.dt_s = 0.0;
  expect_bad(plan_trajectory({l_path(), kLimits}, options), PlanStage::kOptions, "dt 0 s must be positive");
  options.dt_s = 1e-7;  // more than max_rows rows
  expect_bad(plan_trajectory({l_path(), kLimits}, options), PlanStage::kSample,
             "dt 1e-07 s gives more than 5e+06 rows");
  // The message names the limit that makes the trajectory long (not the spacing asked for).
  const PlanResult slow =
      plan_trajectory({l_path(), {kLimits.v_max_mps, 1e-9, kLimits.omega_max_radps, kLimits.alpha_max_radps2}});
  ASSERT_EQ(slow.stage, PlanStage::kSample);
  EXPECT_NE(slow.status.message.find("(a_max 1e-09 m/s^2 binds 100 % of its "), std::string::npos)
      << slow.status.message;
  options = {};
  options.refine = RefineOptions{};
  expect_bad(plan_trajectory({l_path(), kLimits, {0.0, 0.1}}, options), PlanStage::kOptions, "v_end 0.1");
  options.refine->intervals = 1;
  expect_bad(plan_trajectory({l_path(), kLimits}, options), PlanStage::kOptions, "refine: intervals 1");
  RouteSearch search = post_search();
  search.options.iterations = 0;
  expect_bad(plan_trajectory({search, kLimits}), PlanStage::kRoute, "iterations 0 must be positive");
  // Not bad input: end speeds out of reach have no solution.
  const PlanResult far = plan_trajectory({l_path(), kLimits, {0.0, 100.0}});
  EXPECT_EQ(far.outcome, PlanOutcome::kNoSolution);
  EXPECT_EQ(far.stage, PlanStage::kProfile);
  EXPECT_NE(far.status.message.find("v_end 100 m/s is not reachable"), std::string::npos) << far.status.message;
}

TEST(PlanTrajectory, OutcomesHaveTheNamesSummaryJsonUses) {
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kPlanned), "planned");
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kPlannedApproximateRoute), "planned_approximate_route");
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kPlannedRefineFellBack), "planned_refine_fell_back");
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kNoSolution), "no_solution");
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kBadInput), "bad_input");
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kRouteNotCertified), "route_not_certified");
  EXPECT_STREQ(plan_outcome_name(PlanOutcome::kInternalCheckFailed), "internal_check_failed");
}

}  // namespace
}  // namespace huygens
