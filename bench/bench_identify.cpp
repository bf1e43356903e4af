// Identification (issue 9): solve time per minute of 100 Hz log (Google Benchmark), and with `--campaign N` the
// N-seed campaign of docs/identification.md: bias, spread across seeds, reported std vs spread, 1024 vs 4096
// counts/rev, the equation-error fit alone, convergence from a crude initial guess.
//   build-f/bench/bench_identify --benchmark_min_time=1      (timings)
//   build-f/bench/bench_identify --campaign 20               (campaign table)
//   build-f/bench/bench_identify --explore 20                (the 1024 counts/rev variants of issue 9 (b))
//   build-f/bench/bench_identify --segment-rule 20           (the automatic segment length on those logs)
//   build-f/bench/bench_identify --sysid-lag                 (SysId's kA against the lag of the logged speed)
//   build-f/bench/bench_identify --sysid-pipeline FILE.json [--window A:B] [--delay D] [--duration S]   (SysId's gains,
//   variants) build-f/bench/bench_identify --sysid-synthetic           (SysId's kA and ours on two-part synthetic
//   plants)
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include <filesystem>

#include "huygens/estimation/sysid_fit.hpp"
#include "huygens/estimation/sysid_pipeline.hpp"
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
BENCHMARK_CAPTURE(BM_Identify, unicycle_60s_1024_counts, testing::unicycle_robot(), 1024.0)
    ->Unit(benchmark::kMillisecond);

/// Issue 10: the voltage model from a SysId log, the four-test fit alone (cross_validate off) and with the four
/// leave-one-test-out fits and simulations (what `huygens identify FILE.json` runs). `synthetic`: the 2 x 12 s
/// ramps and 2 x 2.5 s steps of tests/support/sysid_cases.hpp; `frc7028`: the real 195249 log (about 38 s of
/// tests at 200 Hz), when ../shared/data/real is there.
void BM_IdentifySysId(benchmark::State& state, bool real, bool cross_validate) {
  SysIdLog log;
  if (real) {
    const std::string path =
        std::string(HUYGENS_SOURCE_DIR) + "/../shared/data/real/frc7028-2022-tank/sysid_data20220317-195249.json";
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
  if (const UnicycleDynamics* held = std::get_if<UnicycleDynamics>(&d)) {
    const UnicycleDynamics& u = *held;
    const double k1 = u.wheel_radius_m * u.wheel_radius_m * u.friction.b1_Nspm / 4.0;
    t[3] += 2 * k1, t[4] += 2 * k1, t[8] -= u.friction.b1_Nspm * u.half_track_m * u.half_track_m, t[6] = 0.0;
  }
  return t;
}

void campaign(const RobotDynamics& truth, double counts, bool output_error, int seeds) {
  const std::vector<double> t = reachable_truth(truth);
  const std::vector<std::string> names = parameter_names(model_of(truth));
  const bool unicycle = model_of(truth) == DynamicsModel::kUnicycle;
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
    for (std::size_t i = 0; i < t.size(); ++i)
      stats[i].add(r.parameters[i].value, r.parameters[i].std, r.parameters[i].std_white);
    if (output_error) {  // crude initial guess: alternately x2.5 and /2.5 (b1 stays 0)
      std::vector<double> p = parameter_values(truth);
      for (std::size_t i = 0; i < p.size(); ++i) p[i] *= (i + static_cast<std::size_t>(s)) % 2 ? 2.5 : 0.4;
      if (unicycle) p[1] = std::copysign(std::min(std::abs(p[1]), 0.9 * p[0]), p[1]), p[6] = 0.0;
      RobotDynamics guess = truth;
      std::visit([&](auto& m) { param_table(m).assign(p, &m); }, guess);
      o.initial_guess = guess;
      const IdentifyReport c = identify(log, o);
      bool ok = c.status.ok();
      for (std::size_t i = 0; i < t.size(); ++i)
        if (!c.parameters[i].held)
          ok = ok && std::abs(c.parameters[i].value - r.parameters[i].value) <=
                         0.01 * std::abs(t[i]) + 3 * r.parameters[i].std;
      crude_converged += ok;
    }
  }
  std::printf(
      "\n%s, %g counts/rev, %s, %d seeds: converged %d/%d, crude guess %d/%d, mean solve %.3f s, worst held-out speed "
      "NRMSE %.4f\n",
      to_string(model_of(truth)), counts, output_error ? "output error" : "equation error alone", seeds, converged,
      seeds, crude_converged, output_error ? seeds : 0, time / seeds, nrmse);
  std::printf(
      "| parameter | truth | bias %% | spread %% | mean reported std %% | reported/spread | white std/spread |\n"
      "|---|---|---|---|---|---|---|\n");
  const double scale_m = unicycle ? t[0] : 0.0;  // m12 relative to m11
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ref = (i == 1 && scale_m > 0) ? scale_m : std::abs(t[i]);
    if (ref == 0.0) continue;
    const Stats& st = stats[i];
    const double spread = st.spread();
    std::printf("| %s | %.6g | %+.3f | %.3f | %.3f | %.2f | %.2f |\n", names[i].c_str(), t[i],
                100 * (st.mean() - t[i]) / ref, 100 * spread / ref, 100 * st.std_sum / st.n / ref,
                spread > 0 ? st.std_sum / st.n / spread : 0.0, spread > 0 ? st.white_sum / st.n / spread : 0.0);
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
                              {"4096, 1 s segments", 4096, 1.0, 1.0, 1.0},
                              {"1024, 1 s segments", 1024, 1.0, 1.0, 1.0},
                              {"4096, 2 s segments", 4096, 2.0, 1.0, 1.0},
                              {"1024, 2 s segments", 1024, 2.0, 1.0, 1.0},
                              {"1024, 4 s segments", 1024, 4.0, 1.0, 1.0},
                              {"1024, 0.5 s segments", 1024, 0.5, 1.0, 1.0},
                              {"1024, 1 s, continuity x10", 1024, 1.0, 10.0, 1.0},
                              {"1024, 1 s, excitation x2", 1024, 1.0, 1.0, 2.0}};
  const RobotDynamics truth = testing::wheel_robot();
  std::printf(
      "| variant | H_left spread %% | H_right spread %% | mean reported std H %% | converged "
      "|\n|---|---|---|---|---|\n");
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
      std::printf("| %s | %g | %.2f | %.2f | %.2f |\n", to_string(model_of(truth)), counts, lo, sum / seeds, hi);
    }
}

/// Issue 10: SysId's kA with the logged speed lagged like a TalonFX's (a trailing moving average over
/// `window_s`, delay window / 2), on the synthetic log of tests/support/sysid_cases.hpp with both sides given the
/// left truth (SysId fits one set of gains to both sides), through SysId's pipeline (sysid_pipeline.hpp):
/// `--sysid-lag` (docs/real_logs.md). Our fit uses the positions only, which the lag does not touch.
void sysid_lag() {
  VoltageDynamics truth = testing::synthetic_truth();
  truth.right = truth.left;
  std::printf("| logged speed | SysId's pipeline: kS | kV | kA | truth kS, kV, kA |\n|---|---|---|---|---|\n");
  for (double window : {0.0, 0.01, 0.05, 0.1}) {
    SysIdLog log = testing::synthetic_linear_log(truth, 2e-5, 3);
    for (SysIdTest& t : log.tests)
      for (std::vector<double>* speed : {&t.speed_left_mps, &t.speed_right_mps}) {
        const std::vector<double> v = *speed;
        for (std::size_t k = 0; k < t.size(); ++k) {
          double sum = 0.0;
          int n = 0;
          for (std::size_t j = k + 1; j-- > 0 && t.t_s[k] - t.t_s[j] <= window;) sum += v[j], ++n;
          (*speed)[k] = sum / n;
        }
      }
    const SysIdPipelineResult k = sysid_pipeline(log);
    std::printf("| %s | %.4f | %.4f | %.4f | %.2f, %.2f, %.2f |\n",
                window > 0 ? (std::to_string(static_cast<int>(1000 * window)) + " ms moving average").c_str() : "exact",
                k.kS_V, k.kV_Vspm, k.kA_Vs2pm, truth.left.kS_V, truth.left.kV_Vspm, truth.left.kA_Vs2pm);
  }
}

/// `--sysid-pipeline FILE [--window A:B] [--delay D] [--duration S]`: SysId's gains from a SysId JSON log through
/// sysid_pipeline.hpp, with its window variants (docs/real_logs.md item 6); one line.
int sysid_pipeline_command(int argc, char** argv) {
  auto usage = [](const std::string& why) {
    std::fprintf(stderr,
                 "bench_identify --sysid-pipeline: %s (usage: --sysid-pipeline FILE.json [--window A:B] [--delay D] "
                 "[--duration S])\n",
                 why.c_str());
    return 2;
  };
  auto number = [](const std::string& text, double* out) {
    char* end = nullptr;
    *out = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() && std::isfinite(*out);
  };
  if (argc < 3) return usage("a SysId JSON file is needed");
  const std::string path = argv[2];
  SysIdPipelineOptions o;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg != "--window" && arg != "--delay" && arg != "--duration") return usage("unknown argument '" + arg + "'");
    if (i + 1 >= argc) return usage(arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--delay") {
      if (!number(value, &o.delay_s)) return usage("--delay '" + value + "' is not a number");
    } else if (arg == "--duration") {
      double d = 0.0;
      if (!number(value, &d)) return usage("--duration '" + value + "' is not a number");
      o.step_duration_s = d;
    } else {
      const std::size_t colon = value.find(':');
      double lo = 0.0, hi = 0.0;
      if (colon == std::string::npos || !number(value.substr(0, colon), &lo) || !number(value.substr(colon + 1), &hi))
        return usage("--window '" + value + "' is not A:B (seconds after the step)");
      o.window_s = std::make_pair(lo, hi);
    }
  }
  if (std::string why; !o.IsValid(&why)) return usage(why);
  SysIdLog log;
  if (const Status s = read_sysid_log(path, &log); !s.ok()) return std::fprintf(stderr, "%s\n", s.message.c_str()), 2;
  const SysIdPipelineResult r = sysid_pipeline(log, o);
  if (!r.status.ok()) return std::fprintf(stderr, "%s: %s\n", path.c_str(), r.status.message.c_str()), 2;
  std::string steps;
  for (const SysIdPipelineStep& s : r.steps)
    steps += (steps.empty() ? "" : ", ") + s.test.substr(5) + (s.right ? " right" : " left") + " from " +
             std::to_string(static_cast<int>(std::lround(1000 * s.start_after_step_s))) + " ms";
  std::printf(
      "%s: SysId's pipeline kS %.4f V, kV %.4f V s/m, kA %.4f V s^2/m, R^2 %.3f; speed threshold %.4f m/s, "
      "step duration %.2f s; %zu quasistatic + %zu dynamic samples; windows %s\n",
      path.c_str(), r.kS_V, r.kV_Vspm, r.kA_Vs2pm, r.r_squared, r.speed_threshold_mps, r.step_duration_s,
      r.quasistatic_samples, r.dynamic_samples, steps.c_str());
  return 0;
}

/// `--sysid-synthetic`: SysId's pipeline and our fit (identify_sysid, the defaults of `huygens identify`) on the
/// synthetic TalonFX-like logs of tests/support/sysid_cases.hpp: a first-order and a two-part plant, each with and
/// without a 60 ms command lead (docs/real_logs.md item 6).
void sysid_synthetic() {
  struct Case {
    const char* name;
    testing::TwoPartPlant plant;
  };
  testing::TwoPartPlant first, two;
  two.tau_fast_s = 0.05, two.tau_slow_s = 0.4, two.fast_share = 0.8;
  testing::TwoPartPlant first_lead = first, two_lead = two;
  first_lead.lead_s = two_lead.lead_s = 0.06;
  const Case cases[] = {{"first order, kA 0.30", first},
                        {"the same, motion 60 ms after the command", first_lead},
                        {"two parts: 80 % with 0.05 s, 20 % with 0.4 s", two},
                        {"two parts, motion 60 ms after the command", two_lead}};
  std::printf(
      "| plant | SysId's pipeline: kA | ours: kA | ours: held-out fast-forward position NRMSE |\n|---|---|---|---|\n");
  for (const Case& c : cases) {
    const SysIdLog log = testing::synthetic_talonfx_log(c.plant);
    const SysIdPipelineResult s = sysid_pipeline(log);
    auto ours = [&log](double delay) {
      SysIdFitOptions o;
      o.input_delay_s = delay;
      const SysIdFitReport r = identify_sysid(log, o);
      return std::make_pair(r.fit.parameters[0].value, r.tests[2].nrmse_position_held_out);  // left kA, fast-forward
    };
    const auto [ka, nrmse] = ours(0.0);
    if (c.plant.lead_s > 0.0) {
      const auto [ka_d, nrmse_d] = ours(c.plant.lead_s);
      std::printf("| %s | %.3f | %.3f (%.3f with `--input-delay %g`) | %.3f (%.3f) |\n", c.name, s.kA_Vs2pm, ka, ka_d,
                  c.plant.lead_s, nrmse, nrmse_d);
    } else {
      std::printf("| %s | %.3f | %.3f | %.3f |\n", c.name, s.kA_Vs2pm, ka, nrmse);
    }
  }
  SysIdPipelineOptions later;
  later.delay_s = 0.005;
  std::printf("\nFirst order, SysId's window started one sample (5 ms) after its cut: kA %.4f\n",
              sysid_pipeline(testing::synthetic_talonfx_log(first), later).kA_Vs2pm);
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
  if (argc >= 2 && std::strcmp(argv[1], "--sysid-pipeline") == 0) return huygens::sysid_pipeline_command(argc, argv);
  if (argc >= 2 && std::strcmp(argv[1], "--sysid-synthetic") == 0) {
    huygens::sysid_synthetic();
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
