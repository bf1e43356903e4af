// Google Benchmark: grid computations of the minimum time against the exact profile (issue 3,
// "Benchmarks"), on the paths of bench_profile (profile_cases.hpp). Figures: docs/performance.md.
// Arguments: {case, grid points}, case 0 reference (stop), 1 reference (clothoid), N random N segments,
// -N random N segments without turns in place.
//  * BM_GridConservative, BM_GridRelaxed: the two independent grids of tests/support/profile_grids.hpp
//    (conservative = a feasible motion, an upper bound; relaxed = a lower bound). Timed per call, grid
//    construction (fill_grid, storage reused) included. Counters: rel_err = (grid - exact) / exact,
//    intervals (at least two per piece, so more than the nominal points on long random paths), exact_s.
//  * BM_GridTextbook: the plain textbook grid method of grid_topp.hpp (sampling the path's curvature
//    included). Counters as above, plus what its motion really does on a dense evaluation between the
//    points: omega_ratio and alpha_ratio (worst |omega|/omega_max, |alpha|/alpha_max; > 1 is a silent
//    violation) and omega_step_radps (omega changed instantly at a curvature jump: unbounded alpha).
#include <benchmark/benchmark.h>

#include "grid_topp.hpp"
#include "profile_cases.hpp"
#include "support/profile_grids.hpp"

namespace huygens::bench {
namespace {

constexpr int kDensePerInterval = 32;  // evaluation points per grid interval for the textbook motion

void set_error_counters(benchmark::State& state, const ProfileCase& c, double grid_s, std::size_t intervals) {
  state.counters["rel_err"] = (grid_s - c.exact_s) / c.exact_s;
  state.counters["exact_s"] = c.exact_s;
  state.counters["intervals"] = static_cast<double>(intervals);
  state.SetLabel(c.name);
}

template <double (*Time)(const testing::Grid&, const Limits&)>
void BM_Grid(benchmark::State& state) {
  const ProfileCase& c = profile_case(static_cast<int>(state.range(0)));
  const int points = static_cast<int>(state.range(1));
  testing::Grid g;
  double t = 0.0;
  for (auto _ : state) {
    testing::fill_grid(c.path, c.limits, points, g);
    t = Time(g, c.limits);
    keep(t);
  }
  set_error_counters(state, c, t, g.h.size());
}

void BM_GridConservative(benchmark::State& state) { BM_Grid<testing::conservative_time>(state); }
void BM_GridRelaxed(benchmark::State& state) { BM_Grid<testing::relaxed_time>(state); }

void BM_GridTextbook(benchmark::State& state) {
  const ProfileCase& c = profile_case(static_cast<int>(state.range(0)));
  const int points = static_cast<int>(state.range(1));
  TextbookGrid g;
  double t = 0.0;
  for (auto _ : state) {
    sample_textbook_grid(c.path, points, g);
    t = textbook_time(g, c.limits);
    keep(t);
  }
  set_error_counters(state, c, t, g.kappa.size() - 1);
  const DenseExcess e = evaluate_dense(c.path, g, c.limits, kDensePerInterval);
  state.counters["omega_ratio"] = e.omega_ratio;
  state.counters["alpha_ratio"] = e.alpha_ratio;
  state.counters["omega_step_radps"] = e.omega_step_radps;
}

const std::vector<int64_t> kPoints = {100, 1000, 10000};

BENCHMARK(BM_GridConservative)->ArgsProduct({{0, 1, 10, 100, 1000}, kPoints})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GridRelaxed)->ArgsProduct({{0, 1, 10, 100, 1000}, kPoints})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GridTextbook)->ArgsProduct({{0, 1, -100}, kPoints})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace huygens::bench

BENCHMARK_MAIN();
