// Google Benchmark: the minimum-time refinement with Ipopt (issue 8, "Tests and benchmarks"). Figures and the command
// that produced them: docs/performance.md, section "Trajectory optimisation (Ipopt)".
//  * BM_Refine/MAP/N/HESSIAN: refine_min_time on a shipped scenario (0 map_office, 1 map_circles, 2 map_narrow: warm
//    start = the route's composite-path trajectory, clearance from its map; 3 default: the explicit path, no map),
//    N intervals, HESSIAN 1 exact / 0 L-BFGS, M clearance sub-intervals per interval near obstacles (1: the end
//    nodes only; 2; 4: the default). The route search and the warm start are outside the timed loop.
//    Counters: iterations (Ipopt, all rounds), rounds, warm_start_s, refined_s, gained_share = 1 - refined/warm,
//    ok (1 when the refinement was accepted and gained time), clearance_rows, ipopt_wall_ms (Ipopt's solves alone; the
//    rest is the set-up, the rebuild, the certified clearance check and the re-sampling at 10 ms), excess_mm (the
//    refined curve's least sampled clearance minus the required distance: the clearance the constraint wastes),
//    m_used (the m of the solve that gave the result: 1 after the fallback from M = 4).
#include <benchmark/benchmark.h>

#include <string>

#include "huygens/planner/min_time_refine.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/scenario/scenario.hpp"

namespace huygens::bench {
namespace {

const char* const kScenarios[] = {"map_office", "map_circles", "map_narrow", "default"};

struct RefineCase {
  std::string name;
  Limits limits;
  Trajectory warm_start;
  std::optional<RefineClearance> clearance;
};

/// The scenario's planned trajectory as `huygens plan` makes it (route or path, exact profile, rows every 10 ms).
RefineCase load(int index) {
  RefineCase c;
  c.name = kScenarios[index];
  const ScenarioResult s = load_scenario_file(std::string(HUYGENS_SOURCE_DIR) + "/examples/" + c.name + ".yaml");
  if (!s.status.ok()) return c;
  c.limits = s.scenario.limits;
  PlanRequest request{s.scenario.path, c.limits};
  if (s.scenario.route) {
    const RouteRequest route{s.scenario.route->map, s.scenario.path.start, s.scenario.route->goal,
                             s.scenario.robot.footprint_radius()};
    request.geometry = RouteSearch{route, s.scenario.route->planner};
    c.clearance = RefineClearance{route.map, route.footprint_radius_m};
  }
  const PlanResult planned = plan_trajectory(request);
  if (planned.outcome == PlanOutcome::kPlanned) c.warm_start = planned.trajectory;
  return c;
}

void BM_Refine(benchmark::State& state) {
  static RefineCase cases[4] = {load(0), load(1), load(2), load(3)};
  const RefineCase& c = cases[state.range(0)];
  RefineOptions o;
  o.intervals = static_cast<int>(state.range(1));
  o.exact_hessian = state.range(2) == 1;
  o.clearance_subpoints = static_cast<int>(state.range(3));
  o.time_budget_s = 60.0;
  RefineResult r;
  for (auto _ : state) {
    r = refine_min_time(c.warm_start, c.limits, o, c.clearance);
    benchmark::ClobberMemory();  // (DoNotOptimize on a double member garbled it with this GCC and benchmark)
  }
  state.SetLabel(c.name + (o.exact_hessian ? " exact" : " lbfgs") + " m" + std::to_string(o.clearance_subpoints) +
                 (r.status.ok() ? "" : " FAILED: " + r.status.message));
  state.counters["iterations"] = r.iterations;
  state.counters["rounds"] = r.rounds;
  state.counters["warm_start_s"] = r.warm_start_duration_s;
  state.counters["refined_s"] = r.duration_s;
  state.counters["gained_share"] = r.gained() ? 1.0 - r.duration_s / r.warm_start_duration_s : 0.0;
  state.counters["ok"] = r.gained() ? 1.0 : 0.0;
  state.counters["clearance_rows"] = r.clearance_constraints;
  state.counters["m_used"] = r.clearance_subpoints;         // 1 after a fallback from M = 4
  state.counters["ipopt_wall_ms"] = 1e3 * r.solve_seconds;  // of the last iteration: Ipopt alone
  if (r.clearance && c.clearance) {
    const double required = required_distance(c.clearance->map, c.clearance->footprint_radius_m);
    state.counters["excess_mm"] = 1e3 * (r.clearance->min_distance_m - required);
  }
}
BENCHMARK(BM_Refine)
    ->ArgsProduct({{0, 1, 2, 3}, {50, 100, 200}, {1}, {1, 2, 4}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
// L-BFGS: measured against the exact Hessian on the same problems (slow: one iteration each).
BENCHMARK(BM_Refine)
    ->ArgsProduct({{0, 1, 2, 3}, {50}, {0}, {4}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace huygens::bench

BENCHMARK_MAIN();
