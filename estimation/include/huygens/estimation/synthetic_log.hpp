#pragma once
// Synthetic identification logs from known dynamics, and excitation torque sequences to play on a robot.
//
// Excitation (per wheel, independent phases so both wheels and both body velocities cross zero):
//   multisine: tau(t) = offset + A / sqrt(n) sum_k sin(2 pi f_k t + phi_k), f_k log-spaced in [f_min, f_max],
//              random phases, plus a slow triangle "ramp" of amplitude A_ramp and period T_ramp that sweeps the
//              wheel speed slowly through zero (it makes Coulomb friction visible);
//   steps:     offset + piecewise-constant levels uniform in [-A, A], held for a random 0.5..2 s.
// Log (simulate_log): timestamps k / rate + U(-jitter, +jitter) (t_0 = 0); the plant (plant.hpp) is integrated
// with the *applied* torque held over each interval, with exact sgn() friction and RK4 steps <= max_step_s; the
// logged angles are the encoder's readings floor(phi / q) q + noise (model/encoder.hpp); the logged torque is the
// applied one plus N(0, sigma^2) noise (what a current sensor sees). Everything is seeded.
#include <cstdint>
#include <string>
#include <vector>

#include "huygens/estimation/wheel_log.hpp"
#include "huygens/model/encoder.hpp"
#include "huygens/model/plant.hpp"

namespace huygens {

enum class ExcitationKind { kMultisine, kSteps };
const char* to_string(ExcitationKind kind);
bool parse_excitation_kind(const std::string& text, ExcitationKind* out);

struct ExcitationOptions {
  ExcitationKind kind = ExcitationKind::kMultisine;
  double duration_s = 60.0;
  double rate_hz = 100.0;
  double amplitude_Nm = 0.6;  ///< A
  double offset_Nm = 0.0;     ///< constant torque added to both wheels
  int num_sines = 8;
  double f_min_hz = 0.05, f_max_hz = 2.0;
  double ramp_amplitude_Nm = 0.3;  ///< A_ramp (multisine only; 0 disables)
  double ramp_period_s = 20.0;     ///< T_ramp
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

/// Torques sampled at t (tau_left(t), tau_right(t)).
struct Excitation {
  std::vector<double> t_s, tau_left_Nm, tau_right_Nm;
};

/// The excitation on the uniform grid k / rate, k = 0 .. duration * rate.
Excitation make_excitation(const ExcitationOptions& options);
/// The excitation evaluated at arbitrary times (same seed, same signal).
Excitation make_excitation_at(const ExcitationOptions& options, const std::vector<double>& t_s);
/// t,tau_left,tau_right.
CsvTable excitation_to_csv(const Excitation& excitation);

struct SimulateLogOptions {
  ExcitationOptions excitation;
  double jitter_s = 1e-3;         ///< timestamps k / rate + U(-jitter, jitter); must stay below half the period
  EncoderSpec encoder;            ///< the logged angles are its readings (model/encoder.hpp; 0 counts: exact)
  double torque_noise_Nm = 0.01;  ///< sigma of the logged torque's noise
  double max_step_s = 1e-3;       ///< RK4 step bound of the truth simulation
  PlantState initial_state{0.0, 0.0, 0.0, 0.0};
  std::uint64_t seed = 1;  ///< jitter and noise (the excitation has its own seed)

  bool IsValid(std::string* error) const;
};

/// A log of `dynamics` driven by the excitation. kBadInput on invalid options or dynamics.
Status simulate_log(const RobotDynamics& dynamics, const SimulateLogOptions& options, WheelLog* log);

/// Same, with a given torque sequence (e.g. a real excitation file) instead of a generated one: the applied
/// torques are `applied` at its own timestamps, which the log keeps (no jitter added).
Status simulate_log_from(const RobotDynamics& dynamics, const Excitation& applied, const SimulateLogOptions& options,
                         WheelLog* log);

}  // namespace huygens
