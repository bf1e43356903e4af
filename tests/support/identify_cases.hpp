#pragma once
// The identification cases of issue 9, shared by tests/estimation and bench/bench_identify.cpp (header-only):
// the synchronization paper's wheel robot (r_w = 0.04, 2R = 0.29, H = 0.50, 0.52, friction of
// synchronization_wheels()) and the coordination paper's Table 1 unicycle (table1_unicycle()), 60 s logs at
// 100 Hz, 4096 counts/rev, +-1 ms jitter, sigma = 0.01 N m torque noise, multisine excitation with ramps.
#include <cstdint>

#include "huygens/estimation/identify.hpp"
#include "huygens/estimation/synthetic_log.hpp"

namespace huygens::testing {

inline RobotDynamics wheel_robot() { return synchronization_wheels(); }

inline RobotDynamics unicycle_robot() { return table1_unicycle(); }

inline DiffDriveGeometry geometry_of(const RobotDynamics& d) {
  if (const UnicycleDynamics* u = std::get_if<UnicycleDynamics>(&d)) return {u->wheel_radius_m, 2.0 * u->half_track_m};
  return {0.04, 0.29};
}

inline SimulateLogOptions log_options(std::uint64_t seed, double counts_per_rev = 4096.0, double duration_s = 60.0) {
  SimulateLogOptions o;
  o.excitation.duration_s = duration_s;
  o.excitation.seed = seed;
  o.seed = seed + 1000;
  o.encoder.counts_per_rev = counts_per_rev;
  return o;
}

inline IdentifyOptions identify_options(const RobotDynamics& d) {
  IdentifyOptions o;
  o.model = model_of(d);
  o.geometry = geometry_of(d);
  return o;
}

}  // namespace huygens::testing
