// Identification (issue 9): solve time per minute of 100 Hz log (Google Benchmark), and with `--campaign N` the
// N-seed campaign of docs/identification.md: bias, spread across seeds, reported std vs spread, 1024 vs 4096
// counts/rev, the equation-error fit alone, convergence from a crude initial guess.
//   build-f/bench/bench_identify --benchmark_min_time=1      (timings)
//   build-f/bench/bench_identify --campaign 20               (campaign table)
//   build-f/bench/bench_identify --explore 20                (the 1024 counts/rev variants of issue 9 (b))
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "support/identify_cases.hpp"

namespace huygens {
namespace {

void BM_Identify(benchmark::State& state, RobotDynamics truth) {
  WheelLog log;
  simulate_log(truth, testing::log_options(1), &log);  // 60 s, of which 48 s are fitted
  const IdentifyOptions o = testing::identify_options(truth);
  for (auto _ : state) benchmark::DoNotOptimize(identify(log, o).solver.iterations);
  state.counters["log_min"] = log.t_s.back() / 60.0;
}
BENCHMARK_CAPTURE(BM_Identify, wheels_60s, testing::wheel_robot())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Identify, unicycle_60s, testing::unicycle_robot())->Unit(benchmark::kMillisecond);

/// Campaign statistics of one parameter over seeds.
struct Stats {
  double sum = 0, sum2 = 0, std_sum = 0, white_sum = 0;
  int n = 0;
  void add(double v, double s, double w) { sum += v, sum2 += v * v, std_sum += s, white_sum += w, ++n; }
  double mean() const { return sum / n; }
  double spread() const { return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0; }
};

/// The true value the fit can reach: for the unicycle, b1 is held at 0 and absorbed (wheel_dynamics.hpp).
std::vector<double> reachable_truth(const RobotDynamics& d) {
  std::vector<double> t = parameter_values(d);
  if (d.model == DynamicsModel::kUnicycle) {
    const UnicycleDynamics& u = d.unicycle;
    const double k1 = u.wheel_radius_m * u.wheel_radius_m * u.friction.b1_Nspm / 4.0;
    t[3] += 2 * k1, t[4] += 2 * k1, t[8] -= u.friction.b1_Nspm * u.half_track_m * u.half_track_m, t[6] = 0.0;
  }
  return t;
}

void campaign(const RobotDynamics& truth, double counts, bool output_error, int seeds) {
  const std::vector<double> t = reachable_truth(truth);
  const std::vector<std::string> names = parameter_names(truth.model);
  std::vector<Stats> stats(t.size());
  int converged = 0, crude_converged = 0;
  double time = 0, nrmse = 0;
  for (int s = 1; s <= seeds; ++s) {
    WheelLog log;
    simulate_log(truth, testing::log_options(static_cast<std::uint64_t>(s), counts), &log);
    IdentifyOptions o = testing::identify_options(truth);
    o.output_error = output_error;
    const IdentifyReport r = identify(log, o);
    converged += r.status.ok();
    time += r.solver.time_s;
    nrmse = std::max({nrmse, r.held_out.nrmse_speed_left, r.held_out.nrmse_speed_right});
    for (std::size_t i = 0; i < t.size(); ++i) stats[i].add(r.parameters[i].value, r.parameters[i].std, r.parameters[i].std_white);
    if (output_error) {  // crude initial guess: alternately x2.5 and /2.5 (b1 stays 0)
      RobotDynamics guess = truth;
      std::vector<double> p = parameter_values(truth);
      for (std::size_t i = 0; i < p.size(); ++i) p[i] *= (i + static_cast<std::size_t>(s)) % 2 ? 2.5 : 0.4;
      if (truth.model == DynamicsModel::kUnicycle) p[1] = std::copysign(std::min(std::abs(p[1]), 0.9 * p[0]), p[1]), p[6] = 0.0;
      guess = RobotDynamics{};
      guess.model = truth.model;
      if (truth.model == DynamicsModel::kWheels) guess.wheels.left = {p[0], p[1], p[2]}, guess.wheels.right = {p[3], p[4], p[5]};
      else guess.unicycle = truth.unicycle, guess.unicycle.m11_kgm2 = p[0], guess.unicycle.m12_kgm2 = p[1],
           guess.unicycle.coriolis_kgm2 = p[2], guess.unicycle.d11_Nms = p[3], guess.unicycle.d22_Nms = p[4],
           guess.unicycle.friction = {p[5], p[6], p[7], p[8]};
      o.initial_guess = guess;
      const IdentifyReport c = identify(log, o);
      bool ok = c.status.ok();
      for (std::size_t i = 0; i < t.size(); ++i)
        if (i != 6 || truth.model == DynamicsModel::kWheels)
          ok = ok && std::abs(c.parameters[i].value - r.parameters[i].value) <= 0.01 * std::abs(t[i]) + 3 * r.parameters[i].std;
      crude_converged += ok;
    }
  }
  std::printf("\n%s, %g counts/rev, %s, %d seeds: converged %d/%d, crude guess %d/%d, mean solve %.3f s, worst held-out speed NRMSE %.4f\n",
              to_string(truth.model), counts, output_error ? "output error" : "equation error alone", seeds, converged,
              seeds, crude_converged, output_error ? seeds : 0, time / seeds, nrmse);
  std::printf("| parameter | truth | bias %% | spread %% | mean reported std %% | reported/spread | white std/spread |\n"
              "|---|---|---|---|---|---|---|\n");
  const double scale_m = truth.model == DynamicsModel::kUnicycle ? t[0] : 0.0;  // m12 relative to m11
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ref = (i == 1 && scale_m > 0) ? scale_m : std::abs(t[i]);
    if (ref == 0.0) continue;
    const Stats& st = stats[i];
    const double spread = st.spread();
    std::printf("| %s | %.6g | %+.3f | %.3f | %.3f | %.2f | %.2f |\n", names[i].c_str(), t[i], 100 * (st.mean() - t[i]) / ref,
                100 * spread / ref, 100 * st.std_sum / st.n / ref, spread > 0 ? st.std_sum / st.n / spread : 0.0,
                spread > 0 ? st.white_sum / st.n / spread : 0.0);
  }
}

/// Issue 9 (b): the H spread at 1024 counts/rev for variants of the output-error fit (segment length, continuity
/// weight), against 4096 counts/rev with the defaults: `--explore N` (docs/identification.md).
void explore(int seeds) {
  struct Variant {
    const char* name;
    double counts, segment_s, continuity;
    double excitation_scale;
  };
  const Variant variants[] = {{"4096, defaults", 4096, 1.0, 1.0, 1.0},       {"1024, defaults", 1024, 1.0, 1.0, 1.0},
                              {"4096, 2 s segments", 4096, 2.0, 1.0, 1.0},
                              {"1024, 2 s segments", 1024, 2.0, 1.0, 1.0},   {"1024, 4 s segments", 1024, 4.0, 1.0, 1.0},
                              {"1024, 0.5 s segments", 1024, 0.5, 1.0, 1.0}, {"1024, continuity x10", 1024, 1.0, 10.0, 1.0},
                              {"1024, excitation x2", 1024, 1.0, 1.0, 2.0}};
  const RobotDynamics truth = testing::wheel_robot();
  std::printf("| variant | H_left spread %% | H_right spread %% | mean reported std H %% | converged |\n|---|---|---|---|---|\n");
  for (const Variant& v : variants) {
    Stats hl, hr;
    int converged = 0;
    for (int s = 1; s <= seeds; ++s) {
      WheelLog log;
      SimulateLogOptions lo = testing::log_options(static_cast<std::uint64_t>(s), v.counts);
      lo.excitation.amplitude_Nm *= v.excitation_scale;
      lo.excitation.ramp_amplitude_Nm *= v.excitation_scale;
      simulate_log(truth, lo, &log);
      IdentifyOptions o = testing::identify_options(truth);
      o.segment_length_s = v.segment_s;
      o.continuity_weight = v.continuity;
      const IdentifyReport r = identify(log, o);
      converged += r.status.ok();
      hl.add(r.parameters[0].value, r.parameters[0].std, r.parameters[0].std_white);
      hr.add(r.parameters[3].value, r.parameters[3].std, r.parameters[3].std_white);
    }
    std::printf("| %s | %.3f | %.3f | %.3f | %d/%d |\n", v.name, 100 * hl.spread() / 0.5, 100 * hr.spread() / 0.52,
                50 * (hl.std_sum / hl.n / 0.5 + hr.std_sum / hr.n / 0.52), converged, seeds);
  }
}

}  // namespace
}  // namespace huygens

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "--campaign") == 0) {
    const int seeds = std::atoi(argv[2]);
    for (const huygens::RobotDynamics& d : {huygens::testing::wheel_robot(), huygens::testing::unicycle_robot()})
      for (double counts : {4096.0, 1024.0})
        for (bool oe : {true, false}) huygens::campaign(d, counts, oe, seeds);
    return 0;
  }
  if (argc >= 3 && std::strcmp(argv[1], "--explore") == 0) {
    huygens::explore(std::atoi(argv[2]));
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
