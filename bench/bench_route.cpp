// Google Benchmark: the OMPL route search (issue 7, "Tests and benchmarks"). Figures and the command that produced
// them: docs/performance.md, section "Route search (OMPL)".
//  * BM_RouteFirstSolution/{0 office, 1 circles, 2 narrow}: plan_route stopped at the iteration where the full run
//    first knew an exact solution (same seed: the same samples), i.e. the time to the first solution, set-up,
//    simplification, conversion and the clearance re-check included.
//  * BM_RouteBudget/{0,1,2}: the shipped scenario as it is (RRT*, its iteration budget): the time to the budget.
//    Counters: first_solution_iteration, ompl_route_m, route_m, duration_s (exact time-optimal profile), fillets,
//    turns (corners turned in place).
//  * BM_RouteConnect/{0,1,2}: RRT-Connect instead (stops at its first solution).
//  * BM_RouteRandomMaps: 20 seeded random maps (tests/support/random_maps.hpp), 1,500 RRT* iterations each.
//  * BM_ShortestPathBound/{0,1,2}: shortest_path_bound (path_length_bound.hpp), the lower bound plan_route reports.
//  * BM_ShortestPathBoundCircles/N: the same on a seeded field of N circles (radius 0.3-1.3 m) in 100 m x 100 m,
//    corner to corner: its cost against the number of circles (kMaxBoundCircles caps it).
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "huygens/scenario/scenario.hpp"
#include "huygens/planner/path_length_bound.hpp"
#include "huygens/planner/route_planner.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "support/random_maps.hpp"

namespace huygens::bench {
namespace {

const char* const kMaps[] = {"map_office", "map_circles", "map_narrow"};

struct MapCase {
  std::string name;
  RouteRequest request;
  RoutePlannerOptions options;
  Limits limits;
};

MapCase load(int index) {
  const std::string name = kMaps[index];
  const ScenarioResult s = load_scenario_file(std::string(HUYGENS_SOURCE_DIR) + "/examples/" + name + ".yaml");
  MapCase c{name, {}, {}, {}};
  if (!s.status.ok() || !s.scenario.route) return c;
  c.request = {s.scenario.route->map, s.scenario.path.start, s.scenario.route->goal,
               s.scenario.robot.footprint_radius()};
  c.options = s.scenario.route->planner;
  c.limits = s.scenario.limits;
  return c;
}

void set_counters(benchmark::State& state, const MapCase& c, const RouteResult& r) {
  const ProfileResult profile = compute_speed_profile(r.path, c.limits);
  std::size_t fillets = 0;
  for (const RouteCorner& corner : r.corners) fillets += corner.fillet ? 1 : 0;
  state.counters["first_solution_iteration"] = r.stats.first_solution_iteration;
  state.counters["ompl_route_m"] = r.stats.raw_length_m;
  state.counters["route_m"] = r.stats.route_length_m;
  state.counters["duration_s"] = profile.duration_s;
  state.counters["fillets"] = static_cast<double>(fillets);
  state.counters["turns"] = static_cast<double>(r.corners.size() - fillets);
  state.SetLabel(c.name);
}

void run_map(benchmark::State& state, MapCase c) {
  RouteResult r;
  for (auto _ : state) {
    r = plan_route(c.request, c.limits, c.options);
    benchmark::DoNotOptimize(r.path.length());
  }
  if (!r.status.ok()) {
    state.SkipWithError(r.status.message.c_str());
    return;
  }
  set_counters(state, c, r);
}

void BM_RouteFirstSolution(benchmark::State& state) {
  MapCase c = load(static_cast<int>(state.range(0)));
  const RouteResult full = plan_route(c.request, c.limits, c.options);
  if (full.stats.first_solution_iteration < 0) {
    state.SkipWithError("no solution");
    return;
  }
  c.options.iterations = full.stats.first_solution_iteration;
  run_map(state, c);
}

void BM_RouteBudget(benchmark::State& state) { run_map(state, load(static_cast<int>(state.range(0)))); }

void BM_RouteConnect(benchmark::State& state) {
  MapCase c = load(static_cast<int>(state.range(0)));
  c.options.name = "rrt_connect";
  run_map(state, c);
}

void BM_RouteRandomMaps(benchmark::State& state) {
  const Limits limits{0.2, 0.2, 0.7853981633974483, 0.7853981633974483};
  RoutePlannerOptions options;
  options.iterations = 1500;
  int found = 0;
  for (auto _ : state) {
    found = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const testing::RandomMapCase m = testing::random_map(seed);
      const RouteResult r = plan_route({m.map, m.start, m.goal, m.footprint_radius_m}, limits, options);
      found += r.status.ok() ? 1 : 0;
    }
  }
  state.counters["routes_of_20"] = found;
}

void BM_ShortestPathBound(benchmark::State& state) {
  const MapCase c = load(static_cast<int>(state.range(0)));
  const double required = required_distance(c.request.map, c.request.footprint_radius_m);
  PathLengthBound b;
  for (auto _ : state) {
    b = shortest_path_bound(c.request.map, required, {c.request.start.x_m, c.request.start.y_m},
                            {c.request.goal.x_m, c.request.goal.y_m});
    benchmark::ClobberMemory();  // (DoNotOptimize on a double member garbled it with this GCC and benchmark)
  }
  state.SetLabel(c.name);
  state.counters["bound_m"] = b.length_m;
  state.counters["graph_nodes"] = b.graph_nodes;
}

void BM_ShortestPathBoundCircles(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ObstacleMap map;
  map.x_max_m = map.y_max_m = 100.0;
  for (int i = 0; i < state.range(0); ++i) map.circles.push_back({100.0 * u(rng), 5.0 + 90.0 * u(rng), 0.3 + u(rng)});
  PathLengthBound b;
  for (auto _ : state) {
    b = shortest_path_bound(map, 0.3, {0.1, 0.1}, {99.9, 99.9});
    benchmark::ClobberMemory();
  }
  state.counters["bound_m"] = b.length_m;
  state.counters["graph_nodes"] = b.graph_nodes;
}

BENCHMARK(BM_RouteFirstSolution)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RouteBudget)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RouteConnect)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RouteRandomMaps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShortestPathBound)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShortestPathBoundCircles)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace huygens::bench

BENCHMARK_MAIN();
