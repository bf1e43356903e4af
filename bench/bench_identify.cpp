// Identification (issue 9): solve time per minute of 100 Hz log (Google Benchmark), and with `--campaign N` the
// N-seed campaign of docs/identification.md: bias, spread across seeds, reported std vs spread, 1024 vs 4096
// counts/rev, the equation-error fit alone, convergence from a crude initial guess.
//   build-f/bench/bench_identify --benchmark_min_time=1      (timings)
//   build-f/bench/bench_identify --campaign 20               (campaign table)
//   build-f/bench/bench_identify --explore 20                (the 1024 counts/rev variants of issue 9 (b))
//   build-f/bench/bench_identify --segment-rule 20           (the automatic segment length on those logs)
//   build-f/bench/bench_identify --sysid-lag                 (SysId's kA against the lag of the logged speed)
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <filesystem>

#include "huygens/estimation/sysid_fit.hpp"
#include "support/identify_cases.hpp"
#include "support/sysid_cases.hpp"

namespace huygens {
namespace {

void BM_Identify(benchmark::State& state, RobotDynamics truth, double counts_per_rev) {
  WheelLog log;
  simulate_log(truth, testing::log_options(1, counts_per_rev), &log);  // 60 s, of which 48 s are fitted
  const IdentifyOptions o = testing::identify_options(truth);
  for (auto _ : state) benchmark::DoNotOptimize(identify(log, o).solver.iterations);
  state.counters["log_min"] = log.t_s.back() / 60.0;
}
BENCHMARK_CAPTURE(BM_Identify, wheels_60s, testing::wheel_robot(), 4096.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Identify, unicycle_60s, testing::unicycle_robot(), 4096.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Identify, wheels_60s_1024_counts, testing::wheel_robot(), 1024.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Identify, unicycle_60s_1024_counts, testing::unicycle_robot(), 1024.0)->Unit(benchmark::kMillisecond);

/// Issue 10: the voltage model from a SysId log, the four-test fit alone (cross_validate off) and with the four
/// leave-one-test-out fits and simulations (what `huygens identify FILE.json` runs). `synthetic`: the 2 x 12 s
/// ramps and 2 x 2.5 s steps of tests/support/sysid_cases.hpp; `frc7028`: the real 195249 log (about 38 s of
/// tests at 200 Hz), when ../shared/data/real is there.
void BM_IdentifySysId(benchmark::State& state, bool real, bool cross_validate) {
  SysIdLog log;
  if (real) {
    const std::string path = std::string(HUYGENS_SOURCE_DIR) + "/../shared/data/real/frc7028-2022-tank/sysid_data20220317-195249.json";
    if (!std::filesystem::exists(path) || !read_sysid_log(path, &log).ok()) {
      state.SkipWithError("../shared/data/real is absent");
      return;
    }
  } else {
    log = testing::synthetic_linear_log(testing::synthetic_truth(), 2e-5, 3);
  }
  SysIdFitOptions o;
  o.cross_validate = cross_validate;
  double seconds = 0.0;
  for (const SysIdTest& t : log.tests) seconds += t.t_s.back() - t.t_s.front();
  for (auto _ : state) benchmark::DoNotOptimize(identify_sysid(log, o).fit.solver.iterations);
  state.counters["log_s"] = seconds;
}
BENCHMARK_CAPTURE(BM_IdentifySysId, synthetic_fit, false, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IdentifySysId, synthetic_fit_and_held_out, false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IdentifySysId, frc7028_fit, true, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IdentifySysId, frc7028_fit_and_held_out, true, true)->Unit(benchmark::kMillisecond);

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
  const Variant variants[] = {{"4096, defaults (automatic length)", 4096, 0.0, 1.0, 1.0},
                              {"1024, defaults (automatic length)", 1024, 0.0, 1.0, 1.0},
                              {"4096, 1 s segments", 4096, 1.0, 1.0, 1.0},   {"1024, 1 s segments", 1024, 1.0, 1.0, 1.0},
                              {"4096, 2 s segments", 4096, 2.0, 1.0, 1.0},
                              {"1024, 2 s segments", 1024, 2.0, 1.0, 1.0},   {"1024, 4 s segments", 1024, 4.0, 1.0, 1.0},
                              {"1024, 0.5 s segments", 1024, 0.5, 1.0, 1.0}, {"1024, 1 s, continuity x10", 1024, 1.0, 10.0, 1.0},
                              {"1024, 1 s, excitation x2", 1024, 1.0, 1.0, 2.0}};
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

/// The automatic segment length (identify.hpp) on the campaign's logs: `--segment-rule N` prints, per model and
/// encoder resolution, its range over N seeds (docs/identification.md, "Segment length").
void segment_rule(int seeds) {
  std::printf("| model | counts/rev | automatic segment length s: min | mean | max |\n|---|---|---|---|---|\n");
  for (const RobotDynamics& truth : {testing::wheel_robot(), testing::unicycle_robot()})
    for (double counts : {4096.0, 1024.0}) {
      double lo = 1e9, hi = 0.0, sum = 0.0;
      for (int s = 1; s <= seeds; ++s) {
        WheelLog log;
        simulate_log(truth, testing::log_options(static_cast<std::uint64_t>(s), counts), &log);
        const std::size_t n_fit = static_cast<std::size_t>(std::floor(0.8 * static_cast<double>(log.size())));
        const double len = automatic_segment_length_s(log, n_fit, log.angle_resolution_rad / std::sqrt(12.0));
        lo = std::min(lo, len), hi = std::max(hi, len), sum += len;
      }
      std::printf("| %s | %g | %.2f | %.2f | %.2f |\n", to_string(truth.model), counts, lo, sum / seeds, hi);
    }
}

/// SysId's regression (../shared/data/real/README.md, steps 1-5, one side, the dynamic tests' end not trimmed):
/// a = alpha v + beta V + gamma sgn(v) by OLS with a the central difference of the logged speed; kA = 1 / beta.
std::array<double, 3> sysid_style_ols(const SysIdLog& log) {
  auto noise_floor = [](const std::vector<double>& v) {  // RMS of v minus its 9-sample moving average
    double se = 0.0;
    int n = 0;
    for (std::size_t k = 4; k + 4 < v.size(); ++k, ++n) {
      double m = 0.0;
      for (std::size_t j = k - 4; j <= k + 4; ++j) m += v[j] / 9.0;
      se += (v[k] - m) * (v[k] - m);
    }
    return std::sqrt(se / std::max(1, n));
  };
  const double floor = std::min(noise_floor(log.tests[0].speed_left_mps), noise_floor(log.tests[1].speed_left_mps));
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d aty = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const SysIdTest& t = log.tests[i];
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t.volts_left_V[k] != 0.0 && std::abs(t.speed_left_mps[k]) >= floor) keep.push_back(k);
    if (keep.size() < 3) continue;
    const double dt = (t.t_s[keep.back()] - t.t_s[keep.front()]) / static_cast<double>(keep.size() - 1);
    std::vector<double> a(keep.size(), 0.0);
    for (std::size_t j = 1; j + 1 < keep.size(); ++j)
      a[j] = (t.speed_left_mps[keep[j + 1]] - t.speed_left_mps[keep[j - 1]]) / (2.0 * dt);
    std::size_t first = 0;
    if (i >= 2)
      for (std::size_t j = 0; j < a.size(); ++j)
        if (std::abs(a[j]) > std::abs(a[first])) first = j;
    for (std::size_t j = first; j < keep.size(); ++j) {
      const double v = t.speed_left_mps[keep[j]];
      const Eigen::Vector3d x(v, std::copysign(std::abs(t.volts_left_V[keep[j]]), v), v > 0 ? 1.0 : -1.0);
      ata += x * x.transpose(), aty += x * a[j];
    }
  }
  const Eigen::Vector3d c = ata.ldlt().solve(aty);
  return {-c(2) / c(1), -c(0) / c(1), 1.0 / c(1)};  // kS, kV, kA
}

/// Issue 10: SysId's kA with the logged speed lagged like a TalonFX's (a trailing moving average over
/// `window_s`, delay window / 2), on the synthetic log of tests/support/sysid_cases.hpp (truth kA = 0.30):
/// `--sysid-lag` (docs/real_logs.md). Our fit uses the positions only, which the lag does not touch.
void sysid_lag() {
  const VoltageDynamics truth = testing::synthetic_truth();
  std::printf("| logged speed | SysId-style kS | kV | kA | truth kS, kV, kA (left) |\n|---|---|---|---|---|\n");
  for (double window : {0.0, 0.01, 0.05, 0.1}) {
    SysIdLog log = testing::synthetic_linear_log(truth, 2e-5, 3);
    for (SysIdTest& t : log.tests) {
      const std::vector<double> v = t.speed_left_mps;
      for (std::size_t k = 0; k < t.size(); ++k) {
        double sum = 0.0;
        int n = 0;
        for (std::size_t j = k + 1; j-- > 0 && t.t_s[k] - t.t_s[j] <= window;) sum += v[j], ++n;
        t.speed_left_mps[k] = sum / n;
      }
    }
    const std::array<double, 3> k = sysid_style_ols(log);
    std::printf("| %s | %.4f | %.4f | %.4f | %.2f, %.2f, %.2f |\n",
                window > 0 ? (std::to_string(static_cast<int>(1000 * window)) + " ms moving average").c_str() : "exact",
                k[0], k[1], k[2], truth.left.kS_V, truth.left.kV_Vspm, truth.left.kA_Vs2pm);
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
  if (argc >= 2 && std::strcmp(argv[1], "--sysid-lag") == 0) {
    huygens::sysid_lag();
    return 0;
  }
  if (argc >= 3 && std::strcmp(argv[1], "--segment-rule") == 0) {
    huygens::segment_rule(std::atoi(argv[2]));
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
