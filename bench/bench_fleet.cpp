// One simulated second (100 samples of 10 ms, plants by RK4 in 2 ms steps) of coordinated path following
// (tracking/fleet.hpp) for 3, 30 and 300 robots on a ring and on a seeded random connected graph (a spanning tree
// plus n extra edges). Cost per sample should grow with robots + edges, not robots^2: the counters give the time
// per (robot + edge) and per robot. Figures in docs/performance.md ("Fleet").
#include <benchmark/benchmark.h>

#include <cmath>

#include "huygens/tracking/fleet.hpp"
#include "huygens/tracking/fleet_graph.hpp"

namespace huygens {
namespace {

FleetOptions fleet_of(int n, bool ring) {
  FleetOptions o;
  for (int i = 0; i < n; ++i) {
    FleetRobotSpec r;
    r.path.type = FleetPathType::kSinusoid;
    r.path.amplitude_m = 10.0;
    r.path.wavenumber = 0.1;
    r.path.y0_m = 10.0 * i;
    r.s0 = 0.1 * (i % 7);
    r.start = {r.s0 - 1.0, r.path.y0_m + 1.0, 0.2};
    o.robots.push_back(r);
  }
  o.edges = ring ? ring_edges(n) : random_connected_edges(n, n, 42);
  o.leader.theta = 2.0;
  o.duration_s = 1.0;
  o.record_every = 0;  // the simulation, not the recording
  return o;
}

void BM_FleetOneSecond(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool ring = state.range(1) == 0;
  const FleetOptions o = fleet_of(n, ring);
  for (auto _ : state) {
    const FleetResult r = simulate_fleet(o);
    if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
    benchmark::DoNotOptimize(r.robots.data());
  }
  const double size = static_cast<double>(n + o.edges.size());
  state.counters["edges"] = static_cast<double>(o.edges.size());
  state.counters["per_robot_plus_edge"] =
      benchmark::Counter(size, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["per_robot"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(ring ? "ring" : "random");
}
BENCHMARK(BM_FleetOneSecond)
    ->ArgsProduct({{3, 30, 300}, {0, 1}})
    ->ArgNames({"robots", "random"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace huygens

BENCHMARK_MAIN();
