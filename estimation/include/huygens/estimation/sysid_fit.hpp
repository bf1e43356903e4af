#pragma once
// The voltage model V = kS sgn(v) + kV v + kA a per side (voltage_dynamics.hpp) identified from a SysId log by
// identify() (output error on the measured positions, the model integrated on the logged timestamps,
// equation-error initial guess, cluster-robust uncertainty, identifiability flag), and judged on held-out tests:
// for each of the four tests, the model fitted on the other three is simulated open loop from the test's first
// sample (measured position, logged speed) through its logged voltages and compared with the measured positions
// and speeds; a reference parameter set (SysId's published one) is simulated the same way (docs/real_logs.md).
#include <optional>
#include <string>
#include <vector>

#include "huygens/estimation/identify.hpp"
#include "huygens/estimation/sysid_log.hpp"

namespace huygens {

struct SysIdFitOptions {
  /// sgn(v) smoothing width [m/s] (identify.hpp's coulomb_width in wheel speed is this / r). Near v = 0 the model's
  /// stiffness is kS / (kA width): classical RK4 needs h kS / (kA width) < 2.8, i.e. with 4 steps per 5 ms sample
  /// and kS = 0.85 V, kA >= 0.019 V s^2/m at 20 mm/s (the equation-error kA of these logs goes down to 0.045).
  /// 20 mm/s is small against the tests' speeds (0.5 to 3 m/s); its bias: docs/real_logs.md.
  double coulomb_width_mps = 0.02;
  int substeps = 4;
  double segment_length_s = 1.0;
  bool cross_validate = true;                   ///< the leave-one-test-out fits (else `tests` is empty)
  std::vector<int> held_out_tests{0, 1, 2, 3};  ///< which tests (SysIdLog::tests indices) to hold out in turn
  std::optional<VoltageDynamics> reference;     ///< simulated on every test beside ours (with no input delay)
  /// Dead time between the logged voltage and the motor [s], >= 0: our model (fit and simulations) sees the
  /// voltage logged input_delay_s earlier. 0: none, as SysId assumes (docs/real_logs.md, "Dead time").
  double input_delay_s = 0.0;
  /// The fits leave out the first skip_onset_s [s] after the step of each fast test, in [0, 1): those tests then
  /// start in motion, at a free state (sysid_wheel_log). The held-out simulations still run from rest through the
  /// whole test. 0: none. An experiment on the step onsets (the 2022 logs' command lead, the 2023 logs' voltage
  /// spikes): it helps the 2023 logs and breaks the 5409 fits (docs/real_logs.md, "Where we differ, and why").
  double skip_onset_s = 0.0;
  int max_iterations = 100;
  /// Wall-clock budget of all the fits together (identify.hpp, "Deadline"); default: none.
  Deadline deadline;

  /// Width > 0, substeps >= 1, delay and skip in [0, 1) s, held-out indices in 0..3, a valid reference; else
  /// names the first bad one.
  bool IsValid(std::string* error) const;
};

/// One test simulated with the model fitted without it (held out), our all-test fit and the reference.
struct SysIdTestSimulation {
  std::string test;
  std::vector<double> t_s;                                                  ///< from the test's start
  std::vector<double> speed_logged_left_mps, speed_logged_right_mps;        ///< the controller's (lagged) estimate
  std::vector<double> speed_positions_left_mps, speed_positions_right_mps;  ///< local cubic fit of the positions
  std::vector<double> speed_held_out_left_mps, speed_held_out_right_mps;    ///< simulated, model without this test
  std::vector<double> speed_reference_left_mps, speed_reference_right_mps;  ///< simulated, reference (if any)
  /// RMS(simulated - measured position) / std(measured position) over the test, both sides together, and the same
  /// for the speed against speed_positions. held_out: the leave-this-test-out fit; all: the four-test fit.
  double nrmse_position_held_out = 0.0, nrmse_position_all = 0.0, nrmse_position_reference = 0.0;
  double nrmse_speed_held_out = 0.0, nrmse_speed_all = 0.0, nrmse_speed_reference = 0.0;
  bool held_out_converged = false;
};

struct SysIdFitReport {
  /// Of the four-test fit (kNotConverged: estimate is the last iterate); kNotConverged too when the deadline stopped
  /// a leave-one-test-out fit.
  Status status;
  IdentifyReport fit;                             ///< four tests; parameters in parameter_names(kVoltage) order
  std::optional<TrackWidthEstimate> track_width;  ///< angular logs
  std::vector<SysIdTestSimulation> tests;         ///< one per held_out_tests entry (cross_validate), in its order
  /// Lag of the logged speed behind the speed of the positions [s]: the shift that best aligns them on the
  /// fast tests (evidence for kA: docs/real_logs.md).
  double logged_speed_lag_s = 0.0;
  bool hit_deadline = false;  ///< the deadline stopped the four-test fit or a leave-one-test-out fit
};

/// Identifies the voltage model of both sides of `log` (geometry: r = unitsPerRotation / 2 pi).
SysIdFitReport identify_sysid(const SysIdLog& log, const SysIdFitOptions& options);

}  // namespace huygens
