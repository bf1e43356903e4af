#pragma once
// Wheel logs whose torque is a continuous signal (header-only; tests/estimation): what a current sensor or a motor
// controller's effort reading gives, sampled at the log's rate. An independent simulation of the wheels model
// H_i w_i' = tau_i(t) - b_i w_i - c_i sgn(w_i) (exact sgn): its own fixed-step classical RK4 with fine_steps steps
// per logged interval, the torque evaluated at each stage's own time; neither plant.hpp's step_plant (torques held)
// nor the fit's integrator (estimation/src/identify_internal.hpp) is used, so a test of the fit's inter-sample
// model against it is not a test of one integrator against itself.
//
// Torque per wheel: tau(t) = A / sqrt(n) sum_k sin(2 pi f_k t + phi_k) + A_ramp tri(t / T_ramp), f_k log-spaced in
// [f_min, f_max], phases from the seed (independent per wheel); a triangle ramp sweeps the speed through zero.
// Logged: t_k = k / rate + U(-jitter, jitter), floor(phi / q) q with q = 2 pi / counts_per_rev, tau(t_k) + N(0, s^2).
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "huygens/estimation/wheel_log.hpp"
#include "huygens/model/wheel_dynamics.hpp"

namespace huygens::testing {

struct ContinuousLogOptions {
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  double rate_hz = 100.0;
  double jitter_s = 1e-3;
  double counts_per_rev = 4096.0;
  double torque_noise_Nm = 0.01;
  double amplitude_Nm = 0.6;
  int num_sines = 8;
  double f_min_hz = 0.1, f_max_hz = 5.0;
  double ramp_amplitude_Nm = 0.3, ramp_period_s = 20.0;
  int fine_steps = 50;       ///< RK4 steps per logged interval
  bool hold_torque = false;  ///< true: the torque of t_k held over [t_k, t_{k+1}) (the generator's own check)
};

/// The continuous torques of one seed.
class ContinuousTorque {
 public:
  explicit ContinuousTorque(const ContinuousLogOptions& o) : o_(o) {
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
    for (int k = 0; k < o.num_sines; ++k) {
      const double x = o.num_sines > 1 ? static_cast<double>(k) / (o.num_sines - 1) : 0.0;
      f_.push_back(o.f_min_hz * std::pow(o.f_max_hz / o.f_min_hz, x));
      phase_[0].push_back(phase(rng));
      phase_[1].push_back(phase(rng));
    }
    ramp_phase_ = {phase(rng) / (2.0 * M_PI), phase(rng) / (2.0 * M_PI)};
  }
  double operator()(int side, double t) const {
    double s = 0.0;
    for (std::size_t k = 0; k < f_.size(); ++k) s += std::sin(2.0 * M_PI * f_[k] * t + phase_[side][k]);
    const double u = t / o_.ramp_period_s + ramp_phase_[side];
    const double tri = 4.0 * std::abs(u - std::floor(u + 0.5)) - 1.0;  // in [-1, 1], period 1
    return o_.amplitude_Nm / std::sqrt(static_cast<double>(f_.size())) * s + o_.ramp_amplitude_Nm * tri;
  }

 private:
  ContinuousLogOptions o_;
  std::vector<double> f_;
  std::array<std::vector<double>, 2> phase_;
  std::array<double, 2> ramp_phase_{};
};

/// The log of `truth` driven by ContinuousTorque(o), from rest at angle 0.
inline WheelLog continuous_torque_log(const WheelDynamics& truth, const ContinuousLogOptions& o) {
  const ContinuousTorque tau(o);
  std::mt19937_64 rng(o.seed + 7919);
  std::uniform_real_distribution<double> jitter(-o.jitter_s, o.jitter_s);
  std::normal_distribution<double> noise(0.0, o.torque_noise_Nm);
  const WheelParams* wheel[2] = {&truth.left, &truth.right};
  double t_held = 0.0;  // the interval's start (hold_torque)
  auto accel = [&](int side, double t, double w) {
    const WheelParams& p = *wheel[side];
    if (o.hold_torque) t = t_held;
    const double sgn = w > 0.0 ? 1.0 : w < 0.0 ? -1.0 : 0.0;
    return (tau(side, t) - p.viscous_Nms * w - p.coulomb_Nm * sgn) / p.inertia_kgm2;
  };
  const double q = 2.0 * M_PI / o.counts_per_rev;
  const int rows = static_cast<int>(std::floor(o.duration_s * o.rate_hz)) + 1;
  WheelLog log;
  log.angle_resolution_rad = q;
  std::array<double, 2> phi{0.0, 0.0}, w{0.0, 0.0};
  double t = 0.0;
  for (int k = 0; k < rows; ++k) {
    const double tk = k == 0 ? 0.0 : k / o.rate_hz + jitter(rng);
    const double h = (tk - t) / o.fine_steps;
    t_held = t;
    for (int i = 0; i < o.fine_steps && k > 0; ++i, t += h)
      for (int side = 0; side < 2; ++side) {  // the wheels are independent: RK4 on (phi, w) of each
        const double t0 = t, w0 = w[side];
        const double k1w = accel(side, t0, w0), k1p = w0;
        const double k2w = accel(side, t0 + 0.5 * h, w0 + 0.5 * h * k1w), k2p = w0 + 0.5 * h * k1w;
        const double k3w = accel(side, t0 + 0.5 * h, w0 + 0.5 * h * k2w), k3p = w0 + 0.5 * h * k2w;
        const double k4w = accel(side, t0 + h, w0 + h * k3w), k4p = w0 + h * k3w;
        phi[side] += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
        w[side] += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
      }
    t = tk;
    log.t_s.push_back(tk);
    log.phi_left_rad.push_back(std::floor(phi[0] / q) * q);
    log.phi_right_rad.push_back(std::floor(phi[1] / q) * q);
    log.tau_left_Nm.push_back(tau(0, tk) + noise(rng));  // hold_torque: applied from t_k on
    log.tau_right_Nm.push_back(tau(1, tk) + noise(rng));
  }
  return log;
}

}  // namespace huygens::testing
