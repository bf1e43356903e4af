// The OMPL route search (route_planner.hpp). OMPL's headers stay in this file.
//
// Reproducibility: every random number the search uses comes from the sampler below, whose OMPL RNG is given its
// own seed with RNG::setLocalSeed (OMPL's global seed, RNG::setSeed, is never touched, so any number of searches
// with any seeds run in one process). RRT*'s own goal bias is set to 0 (its RNG is drawn but never decides
// anything); the goal bias is applied by the sampler instead. The search stops on a count of iterations, so the
// same seed and iteration count give the same route; the wall-clock cap (a Deadline, polled by OMPL's
// PlannerTerminationCondition) only stops a search that runs too long.
#include "huygens/planner/route_planner.hpp"

#include "huygens/config.hpp"
#if HUYGENS_HAS_OMPL  // else plan_route says "route planning not built" (docs/architecture.md)
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/path_length_bound.hpp"
#include "route_geometry.hpp"

namespace huygens {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kGoalToleranceM = 1e-9;         ///< OMPL's goal threshold: the goal sample itself reaches it
constexpr double kClearanceSeedStepM = 0.01;     ///< re-check of the whole path: first sampling step along s [m]
constexpr double kClearanceResolutionM = 1e-7;   ///< ... and the shortest interval it bisects to [m]
constexpr double kTangentSlackM = 1e-6;          ///< step 2b inflates the circles this much beyond the threshold [m]
constexpr double kTangentRoundingM = 1e-12;      ///< ... and accepts a segment this much below it (rounding) [m]
constexpr double kTangentPieceRad = M_PI / 4.0;  ///< ... and turns at most this much at a corner, first

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

std::string point_text(const Point2& p) { return "(" + fmt(p.x_m) + ", " + fmt(p.y_m) + ")"; }

/// "map.obstacles[2] (circle) at (1, 1) r 0.5" / "map.obstacles[0] (polygon)" / "the walls of map.bounds": what a
/// distance was measured to.
std::string obstacle_text(const ObstacleMap& map, int index) {
  if (index == kWallsIndex) return "the walls of map.bounds";
  const int circles = static_cast<int>(map.circles.size());
  if (index < circles) {
    const CircleObstacle& c = map.circles[static_cast<std::size_t>(index)];
    return map.obstacle_name(index) + " at " + point_text({c.x_m, c.y_m}) + " r " + fmt(c.radius_m);
  }
  return map.obstacle_name(index);
}

/// Start or goal: inside the bounds and at least `required` from everything; else why not.
Status check_endpoint(const ObstacleMap& map, const Pose2& pose, const char* name, double required, double footprint) {
  const Point2 p{pose.x_m, pose.y_m};
  if (p.x_m < map.x_min_m || p.x_m > map.x_max_m || p.y_m < map.y_min_m || p.y_m > map.y_max_m) {
    return Status::NoSolution(std::string(name) + " " + point_text(p) + " is outside map.bounds [" + fmt(map.x_min_m) +
                              ", " + fmt(map.y_min_m) + ", " + fmt(map.x_max_m) + ", " + fmt(map.y_max_m) + "]");
  }
  const MapDistance d = nearest_distance(map, p);
  if (d.distance_m < required) {
    return Status::NoSolution(std::string(name) + " " + point_text(p) + " is in collision: " + fmt(d.distance_m) +
                              " m from " + obstacle_text(map, d.index) + ", the robot needs " + fmt(required) +
                              " m (footprint radius " + fmt(footprint) + " + clearance " + fmt(map.clearance_m) + ")");
  }
  return Status::Ok();
}

double polyline_length(const std::vector<Point2>& p) {
  double total = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) total += std::hypot(p[i].x_m - p[i - 1].x_m, p[i].y_m - p[i - 1].y_m);
  return total;
}

struct Search {
  std::vector<Point2> route;  ///< OMPL's path, empty when none
  bool exact = false;
  bool approach_discarded = false;  ///< an approximate route was found and dropped (see search())
  RouteStats stats;
};

#if HUYGENS_HAS_OMPL
namespace ob = ompl::base;
namespace og = ompl::geometric;

Point2 point_of(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

/// Uniform samples over the bounds from the search's own seeded RNG, the goal with probability goal_bias.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed, Point2 goal, double goal_bias)
      : ob::RealVectorStateSampler(space), goal_(goal), goal_bias_(goal_bias) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    if (rng_.uniform01() < goal_bias_) {
      auto* v = state->as<ob::RealVectorStateSpace::StateType>();
      v->values[0] = goal_.x_m;
      v->values[1] = goal_.y_m;
      return;
    }
    ob::RealVectorStateSampler::sampleUniform(state);
  }

 private:
  Point2 goal_;
  double goal_bias_;
};

/// A straight motion is valid when it keeps `threshold` from everything, decided exactly (segment_clearance).
class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const ObstacleMap& map, double threshold)
      : ob::MotionValidator(si), map_(map), threshold_(threshold) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = route::segment_clearance(map_, point_of(s1), point_of(s2)) >= threshold_;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    // Only the answer is used by the planners here (RRT*, RRT-Connect); the last valid state is the start.
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      if (last_valid.first) si_->copyState(last_valid.first, s1);
      last_valid.second = 0.0;
    }
    return ok;
  }

 private:
  const ObstacleMap& map_;
  double threshold_;
};

Search search(const RouteRequest& request, const RoutePlannerOptions& options, double threshold,
              const Deadline& deadline) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // OMPL prints nothing: the result says what happened
  const ObstacleMap& map = request.map;
  const Point2 goal{request.goal.x_m, request.goal.y_m};
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, map.x_min_m);
  bounds.setHigh(0, map.x_max_m);
  bounds.setLow(1, map.y_min_m);
  bounds.setHigh(1, map.y_max_m);
  space->setBounds(bounds);
  const std::uint32_t seed = options.seed;
  const double bias = options.goal_bias;
  space->setStateSamplerAllocator([seed, goal, bias](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed, goal, bias);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&map, threshold](const ob::State* s) { return nearest_distance(map, point_of(s)).distance_m >= threshold; });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, map, threshold));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), target(space);
  start[0] = request.start.x_m;
  start[1] = request.start.y_m;
  target[0] = goal.x_m;
  target[1] = goal.y_m;
  pdef->setStartAndGoalStates(start, target, kGoalToleranceM);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  Search out;
  int iteration = 0;
  const Clock::time_point t0 = Clock::now();
  const Deadline stop_at = deadline.within(options.time_budget_s);
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) {
    if (out.stats.first_solution_iteration < 0) {
      out.stats.first_solution_iteration = iteration;
      out.stats.first_solution_s = std::chrono::duration<double>(Clock::now() - t0).count();
    }
  });
  ob::PlannerPtr planner;
  if (options.name == "rrt_connect") {
    planner = std::make_shared<og::RRTConnect>(si);
  } else {
    auto rrt_star = std::make_shared<og::RRTstar>(si);
    rrt_star->setGoalBias(0.0);  // the sampler applies the goal bias from its own RNG
    planner = rrt_star;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerTerminationCondition ptc([&] {
    if (iteration >= options.iterations) return true;
    if (stop_at.expired()) {
      out.stats.time_budget_hit = true;
      return true;
    }
    ++iteration;
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  out.stats.search_s = std::chrono::duration<double>(Clock::now() - t0).count();
  out.stats.iterations = iteration;
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  out.stats.tree_vertices = static_cast<int>(data.numVertices());
  if (status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    out.exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (const ob::State* s : path->getStates()) out.route.push_back(point_of(s));
    // An approximate route is the robot's closest approach: it must start at the start (RRT-Connect may return a
    // branch of its goal tree, which starts at the goal) and end closer to the goal than the start is (on a huge
    // map a branch may end kilometres away). Otherwise there is no route to give.
    const Point2 from{request.start.x_m, request.start.y_m};
    const auto dist = [](const Point2& a, const Point2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); };
    if (!out.exact && !out.route.empty() &&
        (dist(out.route.front(), from) > kGoalToleranceM || !(dist(out.route.back(), goal) < dist(from, goal)))) {
      out.route.clear();
      out.approach_discarded = true;
    }
    if (out.exact && out.stats.first_solution_iteration < 0) {  // RRT-Connect stops at its first solution
      out.stats.first_solution_iteration = iteration;
      out.stats.first_solution_s = out.stats.search_s;
    }
  }
  return out;
}
#endif  // HUYGENS_HAS_OMPL

/// Drops a vertex closer than kLengthEps to the previous one (the last vertex is kept, replacing its neighbour).
std::vector<Point2> distinct(const std::vector<Point2>& p) {
  std::vector<Point2> out;
  for (const Point2& q : p) {
    if (!out.empty() && std::hypot(q.x_m - out.back().x_m, q.y_m - out.back().y_m) <= tol::kLengthEps) {
      if (out.size() > 1) out.back() = q;
      continue;
    }
    out.push_back(q);
  }
  return out;
}

/// Step 2b: the shortest path among the circles inflated a hair beyond `threshold` (less where the start or the goal
/// is nearer a circle than that: they must not lie inside an inflated circle, and they keep `threshold`), as a
/// circumscribed polyline (route_geometry.hpp), when every one of its segments keeps `threshold` from the whole map
/// (polygons and walls too; kTangentRoundingM for the rounding of a segment that touches an inflated circle
/// exactly); with finer pieces when the corners of coarser ones come too close to something. Empty when none does.
std::vector<Point2> tangent_route(const ObstacleMap& map, const Point2& start, const Point2& goal, double threshold) {
  double inflate = threshold + kTangentSlackM;
  for (const CircleObstacle& c : map.circles) {
    for (const Point2& p : {start, goal}) {
      inflate = std::min(inflate, std::max(threshold, std::hypot(p.x_m - c.x_m, p.y_m - c.y_m) - c.radius_m));
    }
  }
  const CirclePath path = shortest_path_among_circles(map, inflate, start, goal);
  if (!path.bound.reachable) return {};
  for (double piece = kTangentPieceRad; piece >= kTangentPieceRad / 8.0; piece *= 0.5) {
    std::vector<Point2> polyline = distinct(route::circumscribed_polyline(map, path, inflate, piece));
    bool ok = true;
    for (std::size_t k = 1; k < polyline.size() && ok; ++k) {
      ok = route::segment_clearance(map, polyline[k - 1], polyline[k]) >= threshold - kTangentRoundingM;
    }
    if (ok) return polyline;
  }
  return {};
}

bool finite(const Pose2& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.theta_rad); }

}  // namespace

const char* route_termination_name(RouteTermination termination) {
  switch (termination) {
    case RouteTermination::kExact:
      return "exact";
    case RouteTermination::kApproximate:
      return "approximate";
    case RouteTermination::kTimeout:
      return "timeout";
    case RouteTermination::kInvalidStart:
      return "invalid_start";
    case RouteTermination::kInvalidGoal:
      return "invalid_goal";
    case RouteTermination::kNotCertified:
      return "not_certified";
    case RouteTermination::kBadInput:
      return "bad_input";
  }
  return "bad_input";
}

bool RoutePlannerOptions::IsValid(std::string* error) const {
  std::string why;
  if (std::find(std::begin(kRoutePlannerNames), std::end(kRoutePlannerNames), name) == std::end(kRoutePlannerNames)) {
    why = "name '" + name + "' must be rrt_star or rrt_connect";
  } else if (iterations <= 0) {
    why = "iterations " + std::to_string(iterations) + " must be positive";
  } else if (!(time_budget_s > 0.0)) {
    why = "time_budget " + fmt(time_budget_s) + " s must be positive";
  } else if (!(goal_bias >= 0.0 && goal_bias < 1.0)) {
    why = "goal_bias " + fmt(goal_bias) + " must be in [0, 1)";
  } else if (!(planning_margin_m >= 0.0) || !std::isfinite(planning_margin_m)) {
    why = "planning_margin " + fmt(planning_margin_m) + " m must be finite and >= 0";
  }
  if (error) *error = why;
  return why.empty();
}

RouteResult plan_route(const RouteRequest& request, const Limits& limits, const RoutePlannerOptions& options,
                       const Deadline& deadline) {
  RouteResult result;  // termination kBadInput until the inputs are checked
  const auto fail = [&result](Status s) {
    result.status = std::move(s);
    return result;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(Status::BadInput("planner: " + why));
  if (!limits.IsValid(&why)) return fail(Status::BadInput("limits: " + why));
  if (Status s = validate_obstacle_map(request.map); !s.ok()) return fail(s);
  if (!finite(request.start)) return fail(Status::BadInput("start pose must be finite"));
  if (!finite(request.goal)) return fail(Status::BadInput("goal pose must be finite"));
  if (!std::isfinite(request.footprint_radius_m) || request.footprint_radius_m < 0.0) {
    return fail(Status::BadInput("robot.footprint_radius " + fmt(request.footprint_radius_m) + " m must be >= 0"));
  }
  if (std::hypot(request.goal.x_m - request.start.x_m, request.goal.y_m - request.start.y_m) <= tol::kLengthEps &&
      std::abs(std::remainder(request.goal.theta_rad - request.start.theta_rad, 2.0 * M_PI)) <= tol::kAngleEps) {
    // A plan of no motion would be an empty trajectory: refused rather than written (issue 23).
    return fail(Status::BadInput("goal (x " + fmt(request.goal.x_m) + ", y " + fmt(request.goal.y_m) + ", theta " +
                                 fmt(request.goal.theta_rad) + " rad) is the start pose: nothing to plan"));
  }
  const ObstacleMap& map = request.map;
  const double required = required_distance(map, request.footprint_radius_m);
  result.required_distance_m = required;
  if (Status s = check_endpoint(map, request.start, "start", required, request.footprint_radius_m); !s.ok()) {
    result.termination = RouteTermination::kInvalidStart;
    result.status = s;
    return result;
  }
  if (Status s = check_endpoint(map, request.goal, "goal", required, request.footprint_radius_m); !s.ok()) {
    result.termination = RouteTermination::kInvalidGoal;
    result.status = s;
    return result;
  }
  // The search keeps `margin` more than required, as far as the start and the goal allow it.
  const Point2 start{request.start.x_m, request.start.y_m}, goal{request.goal.x_m, request.goal.y_m};
  const double slack =
      std::min(nearest_distance(map, start).distance_m, nearest_distance(map, goal).distance_m) - required;
  const double threshold = required + std::clamp(slack, 0.0, options.planning_margin_m);

  Search found;
  if (std::hypot(goal.x_m - start.x_m, goal.y_m - start.y_m) <= tol::kLengthEps) {
    found.route = {start};  // already there: only the heading to turn
    found.exact = true;
  } else {
#if HUYGENS_HAS_OMPL
    found = search(request, options, threshold, deadline);
#else
    return fail(Status::BadInput("plan_route: route planning not built (HUYGENS_WITH_OMPL=OFF)"));
#endif
  }
  result.stats = found.stats;
  // The caller's deadline may have been the earlier one; without it the budget that stopped the search is ours.
  const bool callers = deadline.has_budget() || deadline.cancelled();
  if (found.route.empty()) {
    result.termination = RouteTermination::kTimeout;
    result.status = Status::NoSolution(
        "no route from " + point_text(start) + " to " + point_text(goal) + " within " +
        std::to_string(found.stats.iterations) + " iterations" +
        (found.stats.time_budget_hit
             ? callers ? " (deadline hit)" : " (time budget " + fmt(options.time_budget_s) + " s hit)"
             : "") +
        (found.approach_discarded
             ? "; the closest approach found does not start at the start or is no nearer the goal than the start"
             : ""));
    return result;
  }
  if (found.exact) {  // OMPL's ends are within kGoalToleranceM of the exact poses: use the exact ones
    found.route.front() = start;
    found.route.back() = goal;
  }
  result.raw_route = found.route;
  result.route = distinct(route::shortcut(map, distinct(found.route), threshold));
  result.stats.raw_length_m = polyline_length(result.raw_route);
  result.stats.simplified_length_m = polyline_length(result.route);
  result.approximate = !found.exact;
  const PathLengthBound bound = shortest_path_bound(map, required, start, goal);
  if (bound.reachable) result.length_lower_bound_m = bound.length_m;

  // Steps 3 and 4 on a polyline: the composite path, its corners and its certified clearance.
  const auto convert = [&](const std::vector<Point2>& polyline) {
    route::ConvertedRoute converted = route::polyline_to_path(
        map, polyline, request.start.theta_rad,
        found.exact ? std::optional<double>(request.goal.theta_rad) : std::nullopt, limits, required, options.fillets);
    result.route = polyline;
    result.path = std::move(converted.path);
    result.corners = std::move(converted.corners);
    const CompositePath& path = result.path;
    result.clearance = check_curve_clearance(
        map,
        [&path](double s) {
          const Pose2 p = path.eval(s).pose;
          return Point2{p.x_m, p.y_m};
        },
        0.0, path.length(), 1.0, required, kClearanceSeedStepM, kClearanceResolutionM);
  };
  const std::vector<Point2> searched = result.route;
  if (found.exact && options.tangent_route && searched.size() > 2) {
    const std::vector<Point2> tangent = tangent_route(map, start, goal, threshold);
    if (!tangent.empty() && polyline_length(tangent) < result.stats.simplified_length_m - tol::kLengthEps) {
      convert(tangent);
      result.stats.tangent_route = result.clearance.ok;  // else (not seen in the tests) the search's route below
    }
  }
  if (!result.stats.tangent_route) convert(searched);
  result.stats.route_length_m = polyline_length(result.route);
  const Point2 end = result.route.back();
  result.goal_distance_m = std::hypot(goal.x_m - end.x_m, goal.y_m - end.y_m);
  if (!result.clearance.ok) {
    result.termination = RouteTermination::kNotCertified;
    result.status =
        Status::NotConverged("route: the converted path comes within " + fmt(result.clearance.certified_lower_m) +
                             " m of " + obstacle_text(map, result.clearance.min_index) +
                             " near s = " + fmt(result.clearance.min_at) + " m; it needs " + fmt(required) + " m");
    return result;
  }
  if (result.approximate) {
    result.termination = RouteTermination::kApproximate;
    result.status = Status::NoSolution(
        "no route to the goal " + point_text(goal) + " within " + std::to_string(found.stats.iterations) +
        " iterations" + (found.stats.time_budget_hit ? callers ? " (deadline hit)" : " (time budget hit)" : "") +
        "; the closest route ends " + fmt(result.goal_distance_m) + " m from it");
    return result;
  }
  result.termination = RouteTermination::kExact;
  return result;
}

}  // namespace huygens
