#pragma once
// A synthetic SysId-style drivetrain log of known voltage-model gains (issue 10), shared by tests/estimation and
// bench/bench_identify.cpp (header-only).
#include <cmath>
#include <cstdint>
#include <random>

#include "huygens/estimation/sysid_log.hpp"
#include "huygens/model/plant.hpp"

namespace huygens::testing {

/// A SysId-style linear log of `truth` (the same voltages on both sides): quasistatic ramps of 0.25 V/s
/// for 12 s, steps of 6 V for 2.5 s, 200 Hz with +-0.5 ms jitter, positions floor-quantised to `q_m`, from rest.
inline SysIdLog synthetic_linear_log(const VoltageDynamics& truth, double q_m, std::uint64_t seed) {
  SysIdLog log;
  log.units_per_rotation_m = 2 * M_PI * truth.wheel_radius_m;
  log.position_resolution_m = q_m;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-5e-4, 5e-4);
  RobotDynamics d;
  d.model = DynamicsModel::kVoltage;
  d.voltage = truth;
  const double r = truth.wheel_radius_m;
  for (int i = 0; i < 4; ++i) {
    SysIdTest& t = log.tests[i];
    t.name = sysid_test_names()[i];
    const bool slow = i < 2;
    const double sign = i % 2 ? -1.0 : 1.0, duration = slow ? 12.0 : 2.5, t0 = 100.0 * (i + 1);
    for (int k = 0; k * 0.005 <= duration; ++k) {
      const double tk = t0 + k * 0.005 + (k ? jitter(rng) : 0.0);
      t.t_s.push_back(tk);
      const double v = k == 0 ? 0.0 : sign * (slow ? 0.25 * (tk - t0) : 6.0);
      t.volts_left_V.push_back(v), t.volts_right_V.push_back(v);
    }
    std::vector<PlantState> x;
    simulate_plant(d, t.t_s, t.volts_left_V, t.volts_right_V, {0, 0, 0, 0}, {2.5e-4, 0.0}, &x);
    for (const PlantState& s : x) {
      t.position_left_m.push_back(q_m * std::floor(r * s[0] / q_m));
      t.position_right_m.push_back(q_m * std::floor(r * s[1] / q_m));
      t.speed_left_mps.push_back(r * s[2]), t.speed_right_mps.push_back(r * s[3]);
      t.heading_rad.push_back(0.0);
    }
  }
  return log;
}

inline VoltageDynamics synthetic_truth() {
  VoltageDynamics v;
  v.wheel_radius_m = 0.0762;
  v.left = {0.65, 2.5, 0.30};   // kS, kV, kA: a 2022 FRC drivetrain (frc7028's gains)
  v.right = {0.70, 2.6, 0.25};
  return v;
}

}  // namespace huygens::testing
