#include "huygens/estimation/synthetic_log.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "huygens/model/csv.hpp"
#include "huygens/model/pose.hpp"

namespace huygens {
namespace {

/// RK4 steps of at most this fraction of the plant's fastest time constant (stable up to ~2.8, accurate well below).
constexpr double kStableStepTimesStiffness = 0.5;
/// Most RK4 steps one simulated log may take (a few seconds to a minute of CPU).
constexpr double kMaxSimulationSteps = 1e9;

bool fail(std::string* error, const std::string& what, double value, const char* rule) {
  if (error) {
    std::ostringstream s;
    s << what << " " << value << " " << rule;
    *error = s.str();
  }
  return false;
}

/// The seeded signal of one wheel: multisine phases or a step schedule.
struct WheelSignal {
  std::vector<double> phases;
  std::vector<double> step_end_s, step_level_Nm;
};

WheelSignal draw(const ExcitationOptions& o, std::mt19937_64& rng, double t_end) {
  WheelSignal s;
  std::uniform_real_distribution<double> phase(0.0, kTwoPi), hold(0.5, 2.0), level(-1.0, 1.0);
  for (int k = 0; k < o.num_sines; ++k) s.phases.push_back(phase(rng));
  for (double t = 0.0; t <= t_end;) {
    t += hold(rng);
    s.step_end_s.push_back(t);
    s.step_level_Nm.push_back(o.amplitude_Nm * level(rng));
  }
  return s;
}

double triangle(double t, double period) {  // period-periodic, in [-1, 1], 0 at t = 0, rising
  const double u = t / period + 0.25;
  return 1.0 - 4.0 * std::abs(u - std::floor(u) - 0.5);
}

double evaluate(const ExcitationOptions& o, const WheelSignal& s, double t, double ramp_shift_s) {
  double tau = o.offset_Nm;
  if (o.kind == ExcitationKind::kSteps) {
    const auto it = std::upper_bound(s.step_end_s.begin(), s.step_end_s.end(), t);
    const std::size_t i = std::min<std::size_t>(it - s.step_end_s.begin(), s.step_level_Nm.size() - 1);
    return tau + s.step_level_Nm[i];
  }
  const double ratio = o.num_sines > 1 ? std::pow(o.f_max_hz / o.f_min_hz, 1.0 / (o.num_sines - 1)) : 1.0;
  double f = o.f_min_hz, sum = 0.0;
  for (int k = 0; k < o.num_sines; ++k, f *= ratio) sum += std::sin(kTwoPi * f * t + s.phases[k]);
  tau += o.amplitude_Nm * sum / std::sqrt(static_cast<double>(o.num_sines));
  if (o.ramp_amplitude_Nm > 0.0) tau += o.ramp_amplitude_Nm * triangle(t + ramp_shift_s, o.ramp_period_s);
  return tau;
}

}  // namespace

const char* to_string(ExcitationKind kind) { return kind == ExcitationKind::kMultisine ? "multisine" : "steps"; }

bool parse_excitation_kind(const std::string& text, ExcitationKind* out) {
  if (text == "multisine")
    *out = ExcitationKind::kMultisine;
  else if (text == "steps")
    *out = ExcitationKind::kSteps;
  else
    return false;
  return true;
}

bool ExcitationOptions::IsValid(std::string* error) const {
  if (!(duration_s > 0.0 && std::isfinite(duration_s)))
    return fail(error, "duration [s]", duration_s, "must be positive");
  if (!(rate_hz > 0.0 && std::isfinite(rate_hz))) return fail(error, "rate [Hz]", rate_hz, "must be positive");
  if (!(amplitude_Nm >= 0.0 && std::isfinite(amplitude_Nm)))
    return fail(error, "amplitude [N m]", amplitude_Nm, "must be >= 0");
  if (!std::isfinite(offset_Nm)) return fail(error, "offset [N m]", offset_Nm, "must be finite");
  if (num_sines < 1) return fail(error, "number of sines", num_sines, "must be >= 1");
  if (!(f_min_hz > 0.0 && f_max_hz >= f_min_hz && std::isfinite(f_max_hz)))
    return fail(error, "frequency band [Hz] from", f_min_hz, "must satisfy 0 < f_min <= f_max");
  if (!(ramp_amplitude_Nm >= 0.0)) return fail(error, "ramp amplitude [N m]", ramp_amplitude_Nm, "must be >= 0");
  if (!(ramp_period_s > 0.0)) return fail(error, "ramp period [s]", ramp_period_s, "must be positive");
  return true;
}

bool SimulateLogOptions::IsValid(std::string* error) const {
  if (!excitation.IsValid(error)) return false;
  if (!(jitter_s >= 0.0 && jitter_s < 0.5 / excitation.rate_hz))
    return fail(error, "timestamp jitter [s]", jitter_s, "must be >= 0 and below half the sample period");
  if (std::string why; !encoder.IsValid(&why)) {
    if (error) *error = "encoder: " + why;
    return false;
  }
  if (!(torque_noise_Nm >= 0.0)) return fail(error, "torque noise [N m]", torque_noise_Nm, "must be >= 0");
  if (!(max_step_s > 0.0)) return fail(error, "max step [s]", max_step_s, "must be positive");
  return true;
}

Excitation make_excitation_at(const ExcitationOptions& options, const std::vector<double>& t_s) {
  std::mt19937_64 rng(options.seed);
  const double t_end = t_s.empty() ? 0.0 : t_s.back();
  const WheelSignal left = draw(options, rng, t_end), right = draw(options, rng, t_end);
  Excitation e;
  e.t_s = t_s;
  for (double t : t_s) {
    e.tau_left_Nm.push_back(evaluate(options, left, t, 0.0));
    e.tau_right_Nm.push_back(evaluate(options, right, t, 0.25 * options.ramp_period_s));
  }
  return e;
}

Excitation make_excitation(const ExcitationOptions& options) {
  const auto n = static_cast<std::size_t>(std::floor(options.duration_s * options.rate_hz + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) / options.rate_hz;
  return make_excitation_at(options, t);
}

CsvTable excitation_to_csv(const Excitation& excitation) {
  CsvTable table;
  table.add_column("t", excitation.t_s);
  table.add_column("tau_left", excitation.tau_left_Nm);
  table.add_column("tau_right", excitation.tau_right_Nm);
  return table;
}

Status simulate_log_from(const RobotDynamics& dynamics, const Excitation& applied, const SimulateLogOptions& options,
                         WheelLog* log) {
  std::string why;
  if (!options.IsValid(&why)) return Status::BadInput("simulate-log: " + why);
  // The step follows the model's fastest time constant (RK4 diverges beyond ~2.8 of it: H_left 1e-12 kg m^2 wrote
  // 1e283 rad), and a model too stiff to simulate in kMaxSimulationSteps steps is refused up front.
  if (std::string invalid; !is_valid(dynamics, &invalid)) return Status::BadInput("dynamics: " + invalid);
  const double stiffness = plant_stiffness_per_s(dynamics, 0.0);
  const double step =
      stiffness > 0.0 ? std::min(options.max_step_s, kStableStepTimesStiffness / stiffness) : options.max_step_s;
  const double span = applied.t_s.empty() ? 0.0 : applied.t_s.back() - applied.t_s.front();
  const double steps = span / step + static_cast<double>(applied.t_s.size());
  if (!(steps <= kMaxSimulationSteps)) {
    std::ostringstream os;
    if (step < options.max_step_s) {  // the plant set the step
      os << "robot.dynamics: the plant's fastest time constant is " << 1.0 / stiffness
         << " s (check the inertias and damping): simulating " << span << " s with RK4 steps of " << step << " s takes "
         << steps << " steps, more than " << kMaxSimulationSteps;
    } else {  // the log's length did
      os << "simulate-log: " << span << " s at RK4 steps of " << step << " s takes " << steps << " steps, more than "
         << kMaxSimulationSteps;
    }
    return Status::BadInput(os.str());
  }
  std::vector<PlantState> x;
  Status s = simulate_plant(dynamics, applied.t_s, applied.tau_left_Nm, applied.tau_right_Nm, options.initial_state,
                            {step, 0.0}, &x);
  if (!s.ok()) return s;
  for (std::size_t k = 0; k < x.size(); ++k) {
    for (double v : x[k]) {
      if (!std::isfinite(v)) {
        return Status::NotConverged(
            "simulate-log: the plant's state is not finite at t = " + format_csv_number(applied.t_s[k]) + " s");
      }
    }
  }
  std::mt19937_64 rng(options.seed ^ 0x9e3779b97f4a7c15ull);
  std::normal_distribution<double> noise(0.0, 1.0);
  Encoder encoder(options.encoder);
  const double limit = input_limit(dynamics);  // N m, or V for the voltage model
  *log = WheelLog{};
  log->angle_resolution_rad = encoder.resolution_rad();
  log->t_s = applied.t_s;
  for (std::size_t k = 0; k < x.size(); ++k) {
    log->phi_left_rad.push_back(encoder.read(x[k][0]));
    log->phi_right_rad.push_back(encoder.read(x[k][1]));
    log->tau_left_Nm.push_back(std::clamp(applied.tau_left_Nm[k], -limit, limit) +
                               options.torque_noise_Nm * noise(rng));
    log->tau_right_Nm.push_back(std::clamp(applied.tau_right_Nm[k], -limit, limit) +
                                options.torque_noise_Nm * noise(rng));
  }
  return Status::Ok();
}

Status simulate_log(const RobotDynamics& dynamics, const SimulateLogOptions& options, WheelLog* log) {
  std::string why;
  if (!options.IsValid(&why)) return Status::BadInput("simulate-log: " + why);
  const ExcitationOptions& e = options.excitation;
  const auto n = static_cast<std::size_t>(std::floor(e.duration_s * e.rate_hz + 1e-9)) + 1;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> jitter(-options.jitter_s, options.jitter_s);
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) / e.rate_hz + (k ? jitter(rng) : 0.0);
  return simulate_log_from(dynamics, make_excitation_at(e, t), options, log);
}

}  // namespace huygens
