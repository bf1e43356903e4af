// A 10-member fleet (sinusoidal paths, ring graph: 20 directed edges) over DDS, one `huygens node fleet-member`
// process per robot started by `huygens launch fleet` (cli/run/node_fleet.hpp), against the same fleet in process
// (simulate_fleet). Over DDS the run is paced by the clock: at time scale K each member publishes 100 K messages per
// wall second; the counters give what arrived per wall second, the CPU of the launcher and its ten members
// (getrusage RUSAGE_CHILDREN: the reaped descendants) as a share of one core, and the measured delay. In process the
// same messages go through the MessageChannel as fast as the CPU allows. Figures in docs/performance.md ("Fleet over
// DDS"). Each DDS run takes about 5 s of wall time plus the launcher's 2 s start margin.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "huygens/model/sampling.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/fleet.hpp"
#include "nodes/child_process.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

constexpr int kMembers = 10;
constexpr double kWallRun_s = 5.0;  ///< wall time of each DDS run (its scenario duration is K times that)
constexpr int kBenchDomainId = 231;

/// Ten robots on parallel sinusoids, targets started apart, on a ring.
std::string scenario_yaml() {
  std::ostringstream y;
  y << "limits: {v_max: 4.0, a_max: 2.0, omega_max: 2.0, alpha_max: 4.0}\nfleet:\n  duration: 10\n  sample_time: "
       "0.01\n  robots:\n";
  for (int i = 0; i < kMembers; ++i) {
    const double s0 = 0.1 * (i % 7);
    y << "    - {s0: " << s0 << ", start: {x: " << s0 - 1.0 << ", y: " << 10.0 * i + 1.0
      << ", theta: 0.2}, path: {sinusoid: {amplitude: 10, wavenumber: 0.1, y0: " << 10.0 * i << "}}}\n";
  }
  y << "  graph: ring\n  leader: {theta: 2.0}\n";
  return y.str();
}

double cpu_of_children_s() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_Fleet10InProcess(benchmark::State& state) {
  const testing::TempDir dir("bench_fleet_dds");
  ScenarioResult loaded = load_scenario_file(dir.write("fleet10.yaml", scenario_yaml()));
  if (!loaded.status.ok()) return state.SkipWithError(loaded.status.message.c_str());
  FleetOptions o = *loaded.scenario.fleet;
  o.record_every = 0;
  const double messages = (static_cast<double>(sample_count(o.duration_s, o.sample_time_s)) + 1.0) * 2.0 *
                          static_cast<double>(o.edges.size());
  for (auto _ : state) {
    const FleetResult r = simulate_fleet(o);
    if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
    benchmark::DoNotOptimize(r.robots.data());
  }
  state.counters["messages_per_s"] = benchmark::Counter(messages, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["scenario_s_per_s"] = benchmark::Counter(o.duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Fleet10OverDds(benchmark::State& state) {
  const double K = static_cast<double>(state.range(0));
  const testing::TempDir dir("bench_fleet_dds_" + std::to_string(state.range(0)));
  const std::string scenario = dir.write("fleet10.yaml", scenario_yaml());
  nlohmann::json summary;
  double wall_s = 0.0, cpu_s = 0.0;
  for (auto _ : state) {
    testing::ChildProcess launch;
    const double cpu0 = cpu_of_children_s();
    const auto t0 = std::chrono::steady_clock::now();
    const std::string cmd = std::string("exec '") + HUYGENS_EXE + "' launch fleet '" + scenario + "' -o '" +
                            dir.file("out") + "' --time-scale " + std::to_string(K) + " --duration " +
                            std::to_string(K * kWallRun_s) + " --domain-id " + std::to_string(kBenchDomainId) +
                            " > /dev/null";
    launch.Start({"/bin/sh", "-c", cmd});
    int status = 0;
    if (!launch.WaitExit(120.0, &status) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      launch.Stop(SIGKILL);
      return state.SkipWithError("huygens launch fleet failed");
    }
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_s = cpu_of_children_s() - cpu0;
    state.SetIterationTime(wall_s);
    std::ifstream in(dir.file("out/summary.json"));
    summary = nlohmann::json::parse(in, nullptr, false);
  }
  if (!summary.is_object()) return state.SkipWithError("no summary.json");
  double received = 0.0, p99 = 0.0, median = 0.0, late = 0.0;
  for (const auto& m : summary["members"]) {
    received += m["summary"]["messages"]["received"].get<double>();
    p99 = std::max(p99, m["summary"]["delay"]["p99_wall_s"].get<double>());
    median = std::max(median, m["summary"]["delay"]["median_wall_s"].get<double>());
    late = std::max(late, m["summary"]["max_late_wall_s"].get<double>());
  }
  state.counters["received_per_wall_s"] = received / kWallRun_s;  // over the run, without the start
  state.counters["cpu_cores"] = cpu_s / wall_s;                   // launcher + members, start included
  state.counters["cpu_s"] = cpu_s;
  state.counters["max_median_delay_ms"] = 1e3 * median;
  state.counters["max_p99_delay_ms"] = 1e3 * p99;
  state.counters["max_late_ms"] = 1e3 * late;
}

BENCHMARK(BM_Fleet10InProcess)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fleet10OverDds)->Arg(1)->Arg(10)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace huygens

BENCHMARK_MAIN();
