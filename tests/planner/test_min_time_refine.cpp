// Minimum-time refinement (planner/min_time_refine.hpp): the pose quadrature against a long-double reference, the
// NLP's derivatives against finite differences, and refined trajectories: within limits, kinematically consistent,
// clear of obstacles (certified), never slower than the warm start, deterministic.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "huygens/planner/min_time_refine.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "support/random_paths.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

const Limits kLimits{0.5, 0.5, 1.0, 1.0};

/// The composite-path trajectory of `segments` from the origin: the warm start `huygens plan` writes.
Trajectory warm_start(const std::vector<SegmentSpec>& segments, const Limits& limits) {
  PathSpec spec;
  spec.segments = segments;
  const PlanResult planned = plan_trajectory({spec, limits});
  EXPECT_EQ(planned.outcome, PlanOutcome::kPlanned) << planned.status.message;
  return planned.trajectory;
}

SegmentSpec line(double l) {
  SegmentSpec s;
  s.type = SegmentType::kLine;
  s.length_m = l;
  return s;
}
SegmentSpec arc(double r, double angle) {
  SegmentSpec s;
  s.type = SegmentType::kArc;
  s.radius_m = r;
  s.angle_rad = angle;
  return s;
}
SegmentSpec turn(double angle) {
  SegmentSpec s;
  s.type = SegmentType::kTurn;
  s.angle_rad = angle;
  return s;
}

/// An L-shaped corridor: the path runs 3 m along x, turns left by 90 deg on a 0.5 m arc and runs 2 m up; a circle
/// sits inside the corner and a square outside it, so cutting the corner is limited by the circle.
RefineClearance corridor_map() {
  RefineClearance c;
  c.map.x_min_m = -0.6;
  c.map.x_max_m = 4.4;
  c.map.y_min_m = -0.8;
  c.map.y_max_m = 3.2;
  c.map.circles.push_back({2.7, 0.9, 0.35});
  c.map.polygons.push_back({{{1.2, -0.8}, {2.0, -0.8}, {2.0, -0.45}, {1.2, -0.45}}});
  c.map.clearance_m = 0.05;
  c.footprint_radius_m = 0.2;
  return c;
}
std::vector<SegmentSpec> corridor_path() { return {line(3.0), arc(0.5, M_PI / 2), line(2.0)}; }

/// x(tau) + i y(tau) by composite 6-node Gauss-Legendre with 400 panels in long double (an independent reference).
void reference_displacement(const UnicycleInterval& in, double tau, long double* dx, long double* dy) {
  static const long double xg[3] = {0.2386191860831969086305017L, 0.6612093864662645136613996L,
                                    0.9324695142031520278123016L};
  static const long double wg[3] = {0.4679139345726910473898703L, 0.3607615730481386075698335L,
                                    0.1713244923791703450402961L};
  const int panels = 400;
  const long double l = static_cast<long double>(tau) / panels;
  long double sx = 0, sy = 0;
  for (int p = 0; p < panels; ++p) {
    for (int j = 0; j < 6; ++j) {
      const long double xj = j < 3 ? -xg[2 - j] : xg[j - 3], wj = j < 3 ? wg[2 - j] : wg[j - 3];
      const long double u = l * (p + 0.5L * (1 + xj));
      const long double v = in.v0_mps + static_cast<long double>(in.a_mps2) * u;
      const long double th = in.theta0_rad + in.omega0_radps * u + 0.5L * in.alpha_radps2 * u * u;
      sx += 0.5L * wj * v * std::cos(th);
      sy += 0.5L * wj * v * std::sin(th);
    }
  }
  *dx = l * sx;
  *dy = l * sy;
}

TEST(UnicycleInterval, QuadratureIsWithinItsBoundOfALongDoubleReference) {
  std::mt19937_64 rng(81);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  const int cases = testing::random_case_count(300);
  for (int i = 0; i < cases; ++i) {
    const double tau = 0.05 + 0.95 * (0.5 + 0.5 * u(rng));  // up to 1 s
    const UnicycleInterval in{kLimits.v_max_mps * (0.5 + 0.5 * u(rng)), kLimits.a_max_mps2 * u(rng), 3.0 * u(rng),
                              kLimits.omega_max_radps * u(rng), kLimits.alpha_max_radps2 * u(rng)};
    const int panels = choose_panels(tau, kLimits, kPoseQuadratureTol);
    double dx, dy;
    unicycle_displacement(in, tau, panels, &dx, &dy);
    long double rx, ry;
    reference_displacement(in, tau, &rx, &ry);
    const double err = static_cast<double>(std::hypot(dx - rx, dy - ry));
    worst = std::max(worst, err);
    // The proven bound plus the round-off of summing 6 * panels terms of size <= v_max tau.
    EXPECT_LE(err, gauss_error_bound(tau, kLimits, panels) + 1e-15 * 6 * panels * kLimits.v_max_mps * tau + 1e-16)
        << "case " << i;
  }
  EXPECT_LT(worst, 1e-13);
  std::ostringstream os;
  os << worst;
  RecordProperty("worst_quadrature_error_m", os.str());
}

TEST(UnicycleInterval, OnePanelIsNotEnoughForLongFastIntervals) {
  // The bound must react to the interval: a 5 s interval at these limits needs several panels.
  EXPECT_GT(gauss_error_bound(5.0, kLimits, 1), kPoseQuadratureTol);
  EXPECT_GT(choose_panels(5.0, kLimits, kPoseQuadratureTol), 1);
  EXPECT_LE(gauss_error_bound(5.0, kLimits, choose_panels(5.0, kLimits, kPoseQuadratureTol)), kPoseQuadratureTol);
}

TEST(MinTimeNlp, DerivativesMatchFiniteDifferences) {
  // The corridor (a circle, a box, the walls: convex margins) and, with an L-shaped obstacle added, the
  // length-based margin of a non-convex one.
  RefineClearance with_l = corridor_map();
  with_l.map.polygons.push_back({{{0.0, 2.0}, {1.0, 2.0}, {1.0, 2.3}, {0.3, 2.3}, {0.3, 3.0}, {0.0, 3.0}}});
  for (const RefineClearance& c : {corridor_map(), with_l}) {
    SCOPED_TRACE(std::to_string(c.map.polygons.size()) + " polygons");
    const Trajectory warm = warm_start(corridor_path(), kLimits);
    RefineOptions o;
    o.intervals = 12;
    o.obstacle_reach_m = 5.0;  // every obstacle and wall on every interval
    Status status;
    const auto problem = min_time_problem(warm, kLimits, o, c, &status);
    ASSERT_TRUE(problem) << status.message;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n01(0.0, 1.0);
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> x = problem->start();
      for (double& xi : x) xi += 0.05 * n01(rng);  // off the warm start, so no term is trivially zero
      std::vector<double> lambda(problem->constraint_count());
      for (double& l : lambda) l = n01(rng);
      const solvers::DerivativeCheck d = solvers::check_derivatives(*problem, x, 1.0, lambda);
      EXPECT_LT(d.gradient_error, 1e-8);
      EXPECT_LT(d.jacobian_error, 1e-6) << "row " << d.worst_jacobian_row << " col " << d.worst_jacobian_col;
      EXPECT_LT(d.hessian_error, 1e-5);
    }
  }
}

void expect_valid_refinement(const RefineResult& r, const Limits& limits) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.termination, RefineTermination::kImproved);
  EXPECT_LT(r.duration_s, r.warm_start_duration_s);
  EXPECT_TRUE(testing::TrajectoryWithinLimits(r.trajectory, limits));
  EXPECT_TRUE(testing::KinematicallyConsistent(r.trajectory, limits));
  EXPECT_TRUE(check_trajectory(r.trajectory, limits).ok);
  EXPECT_LE(r.end_position_error_m, kGoalTolerance);
  EXPECT_GE(r.time_scale, 1.0);
  EXPECT_LT(r.time_scale - 1.0, 1e-6);  // the repair of Ipopt's residuals costs (almost) nothing
}

TEST(RefineMinTime, FreeSpaceIsFasterThanTheCompositePath) {
  const Trajectory warm = warm_start({line(1.0), arc(0.6, M_PI / 2), line(0.5), turn(-M_PI / 2), line(1.0)}, kLimits);
  RefineOptions o;
  o.intervals = 40;
  const RefineResult r = refine_min_time(warm, kLimits, o);
  expect_valid_refinement(r, kLimits);
  EXPECT_FALSE(r.clearance.has_value());
  EXPECT_EQ(r.trajectory.samples.front().x_m, warm.samples.front().x_m);
}

TEST(RefineMinTime, CorridorStaysClearAndIsFaster) {
  const RefineClearance c = corridor_map();
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  RefineOptions o;
  o.intervals = 50;
  const RefineResult r = refine_min_time(warm, kLimits, o, c);
  expect_valid_refinement(r, kLimits);
  ASSERT_TRUE(r.clearance.has_value());
  EXPECT_TRUE(r.clearance->ok);
  EXPECT_GE(r.clearance->certified_lower_m, required_distance(c.map, c.footprint_radius_m));
  EXPECT_GT(r.clearance_constraints, 0);
  // Independently of the certificate: every sampled row keeps the required distance.
  for (const TrajectorySample& s : r.trajectory.samples) {
    ASSERT_GE(nearest_distance(c.map, {s.x_m, s.y_m}).distance_m, required_distance(c.map, c.footprint_radius_m));
  }
  // The obstacles matter: without them the refinement cuts the corner and is faster still.
  const RefineResult free = refine_min_time(warm, kLimits, o);
  ASSERT_TRUE(free.status.ok()) << free.status.message;
  EXPECT_LT(free.duration_s, r.duration_s - 1e-3);
}

// m = 4 sub-intervals per interval against the end nodes alone (m = 1): both certified clear and clear sample by
// sample; the tight rows waste less clearance where the corridor is tightest, and so are at least as fast. The
// margin of a convex obstacle grows with the speed towards it and with tau^2, not with the sub-interval's length
// (min_time_nlp.cpp): m = 4 wastes less than a fifth of what m = 1 wastes here (measured 1.3 against 13.9 mm; the
// length-based margin, which shrinks as 1 / m, would leave about a quarter).
TEST(RefineMinTime, SubIntervalsWasteLessClearance) {
  const RefineClearance c = corridor_map();
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  const double required = required_distance(c.map, c.footprint_radius_m);
  RefineOptions o;
  o.intervals = 30;
  double excess[2] = {0.0, 0.0}, duration[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    o.clearance_subpoints = i == 0 ? 1 : 4;
    const RefineResult r = refine_min_time(warm, kLimits, o, c);
    expect_valid_refinement(r, kLimits);
    ASSERT_TRUE(r.clearance.has_value() && r.clearance->ok);
    EXPECT_EQ(r.clearance_subpoints, o.clearance_subpoints);
    EXPECT_TRUE(r.fallback_reason.empty()) << r.fallback_reason;
    double least = std::numeric_limits<double>::infinity();
    for (const TrajectorySample& s : r.trajectory.samples)
      least = std::min(least, nearest_distance(c.map, {s.x_m, s.y_m}).distance_m);
    ASSERT_GE(least, required);
    excess[i] = least - required;
    duration[i] = r.duration_s;
  }
  EXPECT_LT(excess[1], 0.2 * excess[0]) << excess[0] << " m against " << excess[1] << " m";
  EXPECT_LE(duration[1], duration[0]);
}

TEST(RefineMinTime, LimitedMemoryBfgsReachesTheSameOptimum) {
  const RefineClearance c = corridor_map();
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  RefineOptions o;
  o.intervals = 20;
  // The optimum, not the budget, is under test: both solves take about 2 s at load average 7 here, and L-BFGS hit
  // the default 10 s wall-clock budget on a machine loaded ten times over (then it returns its best point so far).
  o.time_budget_s = 600.0;
  const RefineResult exact = refine_min_time(warm, kLimits, o, c);
  o.exact_hessian = false;
  const RefineResult lbfgs = refine_min_time(warm, kLimits, o, c);
  expect_valid_refinement(exact, kLimits);
  expect_valid_refinement(lbfgs, kLimits);
  ASSERT_FALSE(exact.hit_deadline || lbfgs.hit_deadline);
  EXPECT_NEAR(lbfgs.duration_s, exact.duration_s, 1e-6 * exact.duration_s);
  EXPECT_GT(lbfgs.iterations, exact.iterations);  // measured: several times more (docs/performance.md)
}

TEST(RefineMinTime, SameInputsGiveTheSameTrajectory) {
  const RefineClearance c = corridor_map();
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  RefineOptions o;
  o.intervals = 30;
  const RefineResult a = refine_min_time(warm, kLimits, o, c), b = refine_min_time(warm, kLimits, o, c);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i) {
    const TrajectorySample &p = a.trajectory.samples[i], &q = b.trajectory.samples[i];
    ASSERT_EQ(p.t_s, q.t_s);
    ASSERT_EQ(p.x_m, q.x_m);
    ASSERT_EQ(p.y_m, q.y_m);
    ASSERT_EQ(p.theta_rad, q.theta_rad);
    ASSERT_EQ(p.v_mps, q.v_mps);
    ASSERT_EQ(p.omega_radps, q.omega_radps);
  }
}

TEST(RefineMinTime, IterationBudgetIsNotConverged) {
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  RefineOptions o;
  o.intervals = 30;
  o.max_iterations = 2;
  const RefineResult r = refine_min_time(warm, kLimits, o, corridor_map());
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
  EXPECT_NE(r.status.message.find("Maximum_Iterations_Exceeded"), std::string::npos) << r.status.message;
  EXPECT_EQ(r.termination, RefineTermination::kFailed);
  EXPECT_FALSE(r.hit_deadline);
  EXPECT_TRUE(r.trajectory.empty());
}

// The budget is the earlier of time_budget_s and the caller's deadline, in wall time: an expired or cancelled one
// runs no Ipopt iteration, in the m = 4 solve and in its m = 1 fallback alike, and the result says so.
TEST(RefineMinTime, AnExpiredOrCancelledDeadlineStopsEverySolve) {
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  RefineOptions o;
  o.intervals = 30;
  std::atomic<bool> cancel{true};
  for (const Deadline& deadline : {Deadline::after(0.0), Deadline::after(600.0, &cancel)}) {
    const RefineResult r = refine_min_time(warm, kLimits, o, corridor_map(), deadline);
    EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
    EXPECT_EQ(r.termination, RefineTermination::kDeadline);
    EXPECT_TRUE(r.hit_deadline);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.fell_back());  // the m = 4 solve was cut, then the m = 1 one
    EXPECT_EQ(r.clearance_subpoints, 1);
    EXPECT_NE(r.status.message.find("the deadline had expired"), std::string::npos) << r.status.message;
    EXPECT_TRUE(r.trajectory.empty());
  }
  const RefineResult ok = refine_min_time(warm, kLimits, o, corridor_map(), Deadline::after(600.0));
  EXPECT_EQ(ok.termination, RefineTermination::kImproved) << ok.status.message;
  EXPECT_FALSE(ok.hit_deadline);
}

TEST(RefineMinTime, BadInputsNameTheItem) {
  const Trajectory warm = warm_start(corridor_path(), kLimits);
  RefineOptions o;
  o.intervals = 1;
  EXPECT_EQ(refine_min_time(warm, kLimits, o).status.code, StatusCode::kBadInput);
  o.intervals = 10;
  o.mu_init = -1e-2;
  const RefineResult bad_mu = refine_min_time(warm, kLimits, o);
  EXPECT_EQ(bad_mu.status.code, StatusCode::kBadInput);
  EXPECT_NE(bad_mu.status.message.find("mu_init -0.01"), std::string::npos) << bad_mu.status.message;
  o.mu_init = RefineOptions{}.mu_init;
  Trajectory moving = warm;
  moving.samples.back().v_mps = 0.1;
  const RefineResult r = refine_min_time(moving, kLimits, o);
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_EQ(r.termination, RefineTermination::kBadInput);
  EXPECT_NE(r.status.message.find("at rest"), std::string::npos) << r.status.message;
  RefineClearance c = corridor_map();
  c.map.circles[0].radius_m = -1;
  EXPECT_EQ(refine_min_time(warm, kLimits, o, c).status.code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace huygens
