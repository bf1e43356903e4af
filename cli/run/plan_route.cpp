// `huygens plan` with `goal` and `map`: the route search (planner/route_planner.hpp) and its summary block.
#include "run/plan_route.hpp"

#include <cmath>
#include <sstream>

#include "huygens/config.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

Json points_json(const std::vector<Point2>& points) {
  Json list = Json::array();
  for (const Point2& p : points) list.push_back({number(p.x_m), number(p.y_m)});
  return list;
}

Json corners_json(const std::vector<RouteCorner>& corners) {
  Json list = Json::array();
  for (const RouteCorner& c : corners) {
    Json j = {{"vertex", {number(c.vertex.x_m), number(c.vertex.y_m)}},
              {"deflection_rad", number(c.deflection_rad)},
              {"kind", c.fillet ? "fillet" : "turn_in_place"}};
    if (c.fillet) {
      j["kappa_per_m"] = number(c.kappa_per_m);
      j["clothoid_length_m"] = number(c.clothoid_length_m);
      j["arc_length_m"] = number(c.arc_length_m);
      j["tangent_length_m"] = number(c.tangent_length_m);
      j["rule_sized"] = c.rule_sized;
    }
    list.push_back(j);
  }
  return list;
}

}  // namespace

Status require_route_planner(const Scenario& scenario, const std::string& command) {
  if (!HUYGENS_HAS_OMPL && scenario.route) {
    return Status::BadInput("`huygens " + command + "`: route planning not built (HUYGENS_WITH_OMPL=OFF)");
  }
  return Status::Ok();
}

PlanRequest plan_request(const Scenario& scenario, const Limits& limits, const ProfileOptions& speeds) {
  PlanRequest request{scenario.path, limits, speeds};
  if (scenario.route) {
    request.geometry =
        RouteSearch{{scenario.route->map, scenario.path.start, scenario.route->goal, scenario.robot.footprint_radius()},
                    scenario.route->planner};
  }
  return request;
}

Status plan_route_run(const Scenario& scenario, PlanRun* run) {
  PlanOptions options;
  options.transitions = run->used.transitions;
  run->plan = plan_path(plan_request(scenario, run->used.limits), options);
  const Status& status = run->plan.status;
  if (status.ok()) return status;
  return {status.code, scenario.source + ": " + status.message};
}

std::string trajectory_file_name(const PlanRun& run) {
  return run.plan.route && run.plan.route->result.approximate ? "approximate_trajectory.csv" : "trajectory.csv";
}

std::string route_summary_line(const PlanRoute& route) {
  const RouteResult& r = route.result;
  std::size_t fillets = 0;
  for (const RouteCorner& c : r.corners) fillets += c.fillet ? 1 : 0;
  std::ostringstream os;
  if (r.raw_route.size() == 1) {  // plan_route does not search when the goal is at the start position
    os << "plan: route: the goal is at the start position: no search, a turn in place of "
       << std::abs(std::remainder(route.request.goal.theta_rad - route.request.start.theta_rad, 2.0 * M_PI)) << " rad";
    return os.str();
  }
  os << "plan: route: " << route.options.name << ", " << r.stats.iterations << " iterations in "
     << 1e3 * r.stats.search_s << " ms (time budget " << (r.stats.time_budget_hit ? "hit" : "not hit") << "), ";
  if (r.stats.first_solution_iteration >= 0) {
    os << "first solution at iteration " << r.stats.first_solution_iteration << " (" << 1e3 * r.stats.first_solution_s
       << " ms)";
  } else {
    os << "no exact solution";
  }
  os << "; OMPL route " << r.stats.raw_length_m << " m, simplified " << r.stats.simplified_length_m << " m";
  if (r.stats.tangent_route) {
    os << ", tangent route " << r.stats.route_length_m
       << " m (the shortest path among the circles, as a polyline: the route)";
  }
  if (std::isfinite(r.length_lower_bound_m) && !r.approximate) {
    os << " (no route to the goal is shorter than " << r.length_lower_bound_m << " m)";
  }
  os << ", " << r.corners.size() << " corners (" << fillets << " fillets, " << r.corners.size() - fillets
     << " turns in place); clearance >= " << r.clearance.certified_lower_m << " m (needs " << r.required_distance_m
     << " m)";
  if (r.approximate) os << "; APPROXIMATE: ends " << r.goal_distance_m << " m from the goal";
  return os.str();
}

Json route_summary_json(const PlanRoute& route) {
  const RouteResult& r = route.result;
  const RouteStats& st = r.stats;
  std::size_t fillets = 0;
  for (const RouteCorner& c : r.corners) fillets += c.fillet ? 1 : 0;
  return {{"planner",
           {{"name", route.options.name},
            {"iterations", route.options.iterations},
            {"time_budget_s", number(route.options.time_budget_s)},
            {"seed", route.options.seed},
            {"goal_bias", number(route.options.goal_bias)},
            {"planning_margin_m", number(route.options.planning_margin_m)},
            {"fillets", route.options.fillets},
            {"tangent_route", route.options.tangent_route}}},
          {"iterations_run", st.iterations},
          {"time_budget_hit", st.time_budget_hit},
          {"first_solution_iteration", st.first_solution_iteration >= 0 ? Json(st.first_solution_iteration) : Json()},
          {"tree_vertices", st.tree_vertices},
          {"approximate", r.approximate},
          {"termination", route_termination_name(r.termination)},
          {"goal_distance_m", number(r.goal_distance_m)},
          {"map",
           {{"bounds",
             {number(route.request.map.x_min_m), number(route.request.map.y_min_m), number(route.request.map.x_max_m),
              number(route.request.map.y_max_m)}},
            {"circles", route.request.map.circles.size()},
            {"polygons", route.request.map.polygons.size()},
            {"clearance_m", number(route.request.map.clearance_m)}}},
          {"footprint_radius_m", number(route.request.footprint_radius_m)},
          {"required_distance_m", number(r.required_distance_m)},
          {"clearance_check",
           {{"ok", r.clearance.ok},
            {"certified_lower_m", number(r.clearance.certified_lower_m)},
            {"min_distance_m", number(r.clearance.min_distance_m)},
            {"min_at_s_m", number(r.clearance.min_at)},
            {"evaluations", r.clearance.evaluations}}},
          {"ompl_route_length_m", number(st.raw_length_m)},
          {"simplified_length_m", number(st.simplified_length_m)},
          {"tangent_route", st.tangent_route},
          {"route_length_m", number(st.route_length_m)},
          {"route_length_lower_bound_m", number(r.length_lower_bound_m)},
          {"fillets", fillets},
          {"turns_in_place_at_corners", r.corners.size() - fillets},
          {"ompl_route", points_json(r.raw_route)},
          {"route", points_json(r.route)},
          {"corners", corners_json(r.corners)}};
}

}  // namespace huygens
