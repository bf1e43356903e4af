#pragma once
// A synthetic SysId-style drivetrain log of known voltage-model gains (issue 10), shared by tests/estimation and
// bench/bench_identify.cpp (header-only).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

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
  const RobotDynamics d = truth;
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

/// A plant whose step response has two parts (docs/real_logs.md item 6): the speed approaches its final value
/// (|V| - kS) / kV, a share `fast_share` of it with time constant tau_fast_s and the rest with tau_slow_s. A first-
/// order plant of kA is fast_share 1, tau_fast_s kA / kV. The motor sees the logged command `lead_s` late; below kS
/// the wheel stays at rest (or coasts to rest).
struct TwoPartPlant {
  double kS_V = 0.70, kV_Vspm = 2.5;
  double tau_fast_s = 0.12, tau_slow_s = 0.4, fast_share = 1.0;
  double lead_s = 0.0;
};

/// A SysId-style linear log of `plant` (both sides alike) with TalonFX-like logging: the command logged, positions
/// (Falcon 500 on a 6 in wheel, 11.25:1, floor-quantised) and speeds updated every 20 ms and held between, the speed
/// over the trailing 100 ms of positions. Ramps of 0.25 V/s for 14 s, steps of 7 V for 2.5 s, 200 Hz, from rest;
/// 20 Euler substeps per sample. (The Python generator of the first version of docs/real_logs.md item 6, ported.)
inline SysIdLog synthetic_talonfx_log(const TwoPartPlant& plant) {
  constexpr double kUnitsPerRotation = 0.4788, dt = 0.005, kFrame = 0.02, kSpeedWindow = 0.1;
  constexpr int kSub = 20;
  const double q = kUnitsPerRotation / (2048 * 11.25);
  SysIdLog log;
  log.units_per_rotation_m = kUnitsPerRotation;
  log.position_resolution_m = q;
  const int lead = static_cast<int>(std::lround(plant.lead_s / dt));
  for (int i = 0; i < 4; ++i) {
    SysIdTest& test = log.tests[i];
    test.name = sysid_test_names()[i];
    const bool slow = i < 2;
    const double sign = i % 2 ? -1.0 : 1.0, t0 = 100.0 * (i + 1);
    const int n = static_cast<int>((slow ? 14.0 : 2.5) / dt);
    double v1 = 0.0, v2 = 0.0, p = 0.0, held_p = 0.0, held_v = 0.0;
    long last_frame = -1;
    std::vector<double> command;
    std::vector<std::pair<double, double>> history;  // (t, quantised position) of the earlier samples
    for (int k = 0; k < n; ++k) {
      const double t = k * dt, V = k > 0 ? sign * (slow ? 0.25 * t : 7.0) : 0.0;
      command.push_back(V);
      const double Va = k - lead >= 0 ? command[static_cast<std::size_t>(k - lead)] : 0.0;
      const double p_q = q * std::floor(p / q);
      if (const long frame = static_cast<long>(t / kFrame); frame != last_frame) {
        last_frame = frame, held_p = p_q;
        const auto oldest = std::find_if(history.begin(), history.end(),
                                         [&](const auto& h) { return h.first >= t - kSpeedWindow - 1e-9; });
        held_v = oldest != history.end() && t > oldest->first ? (held_p - oldest->second) / (t - oldest->first) : 0.0;
      }
      history.emplace_back(t, p_q);
      test.t_s.push_back(t0 + t);
      test.volts_left_V.push_back(V), test.volts_right_V.push_back(V);
      test.position_left_m.push_back(held_p), test.position_right_m.push_back(held_p);
      test.speed_left_mps.push_back(held_v), test.speed_right_mps.push_back(held_v);
      test.heading_rad.push_back(0.0);
      const double h = dt / kSub;
      for (int s = 0; s < kSub; ++s) {
        if (std::abs(Va) <= plant.kS_V && std::abs(v1 + v2) < 1e-4) {
          v1 = v2 = 0.0;
          continue;
        }
        const double target =
            std::abs(Va) > plant.kS_V ? std::copysign((std::abs(Va) - plant.kS_V) / plant.kV_Vspm, Va) : 0.0;
        v1 += h * (plant.fast_share * target - v1) / plant.tau_fast_s;
        v2 += h * ((1.0 - plant.fast_share) * target - v2) / plant.tau_slow_s;
        p += h * (v1 + v2);
      }
    }
  }
  return log;
}

inline VoltageDynamics synthetic_truth() {
  VoltageDynamics v;
  v.wheel_radius_m = 0.0762;
  v.left = {0.65, 2.5, 0.30};  // kS, kV, kA: a 2022 FRC drivetrain (frc7028's gains)
  v.right = {0.70, 2.6, 0.25};
  return v;
}

}  // namespace huygens::testing
