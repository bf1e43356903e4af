// Gain tuning on the paper's example (examples/planned_trajectories.yaml): the time `huygens tune` spends
// with its defaults (150 evaluations at most, 6 seeded offsets plus the scenario's own), per controller.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/tuning.hpp"

namespace {

using namespace huygens;

void BM_TunePaperExample(benchmark::State& state) {
  const ScenarioResult sr = load_scenario_file(HUYGENS_SOURCE_DIR "/examples/planned_trajectories.yaml");
  if (!sr.status.ok()) {
    state.SkipWithError(sr.status.message.c_str());
    return;
  }
  const Scenario& sc = sr.scenario;
  PlanResult plan = plan_trajectory({sc.path, sc.tracking.reference_limits});
  const PlannedMotion ref(std::move(plan.built.path), std::move(plan.profile));
  TrackingProblem problem{&ref, sc.robot, sc.limits, sc.tracking.simulation};
  const std::string controller = controller_names(ControllerLevel::kKinematic)[state.range(0)];
  state.SetLabel(controller);
  TuneOptions o;
  o.controller = controller;
  o.offsets = seeded_offsets(6, 1);
  o.offsets.push_back(sc.tracking.simulation.start_offset);
  for (auto _ : state) {
    const TuneReport r = tune_gains(problem, sc.tracking.gains, o);
    state.counters["evaluations"] = r.evaluations;
    state.counters["initial_cost"] = r.initial_cost;
    state.counters["best_cost"] = r.best_cost;
  }
}
BENCHMARK(BM_TunePaperExample)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
