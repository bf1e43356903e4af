// The readers on large and hostile input (docs/reliability.md, "Bounded time and memory"): time per byte of a CSV
// wheel log, of a wide header (one header line of N unique names: the duplicate check is a hash set, linear in N; a
// search per name took 10 s for 10^5 names), of a wide header over many short rows (rejected at row 2; it reserved
// columns x lines before), and of the bundled scenarios.
//   build/bench/bench_readers --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "huygens/model/csv.hpp"
#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A header of `n` unique names "c0,c1,...", then `rows` lines "0".
std::string wide_csv(std::size_t n, std::size_t rows) {
  std::string text;
  for (std::size_t i = 0; i < n; ++i) text += (i ? ",c" : "c") + std::to_string(i);
  text += "\n";
  for (std::size_t r = 0; r < rows; ++r) text += "0\n";
  return text;
}

void run_csv(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    CsvTable table;
    benchmark::DoNotOptimize(parse_csv(text, "bench.csv", &table).ok());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_CsvWheelLog(benchmark::State& state) {
  run_csv(state, file_text(std::string(HUYGENS_SOURCE_DIR) + "/data/sync_wheels_multisine.csv"));
}
BENCHMARK(BM_CsvWheelLog)->Unit(benchmark::kMillisecond);

void BM_CsvWideHeader(benchmark::State& state) {
  run_csv(state, wide_csv(static_cast<std::size_t>(state.range(0)), 0));
}
BENCHMARK(BM_CsvWideHeader)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

void BM_CsvWideHeaderShortRows(benchmark::State& state) { run_csv(state, wide_csv(2000, 1000000)); }
BENCHMARK(BM_CsvWideHeaderShortRows)->Unit(benchmark::kMillisecond);

void BM_ParseScenario(benchmark::State& state, const char* name) {
  const std::string text = file_text(std::string(HUYGENS_SOURCE_DIR) + "/examples/" + name);
  for (auto _ : state) benchmark::DoNotOptimize(parse_scenario(text, name).status.ok());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK_CAPTURE(BM_ParseScenario, default, "default.yaml")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ParseScenario, fleet_composite, "fleet_composite.yaml")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace huygens

BENCHMARK_MAIN();
