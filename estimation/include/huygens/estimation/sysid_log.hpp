#pragma once
// WPILib SysId drivetrain logs (JSON, SysId 2022-2023; ../shared/data/real/README.md, docs/real_logs.md).
//
// A JSON object with "sysid": true, "test": "Drivetrain" or "Drivetrain (Angular)", "units", "unitsPerRotation"
// (metres per wheel rotation) and four tests "slow-forward", "slow-backward" (quasistatic voltage ramps),
// "fast-forward", "fast-backward" (voltage steps), each an array of rows [t, VL, VR, pL, pR, vL, vR, theta, omega]:
// t [s] (robot clock, each test on its own), VL, VR [V], pL, pR [wheel rotations], vL, vR [wheel rotations/s, the
// motor controller's filtered, lagged estimate], theta [rad] (gyro; it DEcreases when the robot turns
// counter-clockwise, the opposite of REP-103), omega (gyro rate: not dtheta/dt in these files, never used).
// Angular tests drive the left side with -V and the right with +V (a spin in place).
//
// Read into SI units: positions and speeds times unitsPerRotation (m, m/s), heading in REP-103 (-theta).
#include <array>
#include <string>
#include <vector>

#include "huygens/estimation/wheel_log.hpp"
#include "huygens/model/status.hpp"

namespace huygens {

/// One SysId test in SI units.
struct SysIdTest {
  std::string name;         ///< "slow-forward", ...
  std::vector<double> t_s;  ///< strictly increasing
  std::vector<double> volts_left_V, volts_right_V;
  std::vector<double> position_left_m, position_right_m;
  std::vector<double> speed_left_mps, speed_right_mps;  ///< as logged (filtered by the motor controller)
  std::vector<double> heading_rad;                      ///< REP-103 (counter-clockwise positive): -theta of the file

  std::size_t size() const { return t_s.size(); }
};

struct SysIdLog {
  bool angular = false;               ///< "Drivetrain (Angular)": spin-in-place tests
  double units_per_rotation_m = 0.0;  ///< metres per wheel rotation
  /// The smallest non-zero position step of the slow tests [m]: the encoder's resolution as logged.
  double position_resolution_m = 0.0;
  std::array<SysIdTest, 4> tests;  ///< slow-forward, slow-backward, fast-forward, fast-backward

  /// r = unitsPerRotation / (2 pi): the radius the voltage model's wheel angles use [m].
  double wheel_radius_m() const;
};

/// The four test names in SysIdLog::tests order.
const std::array<const char*, 4>& sysid_test_names();

/// Reads and checks a SysId JSON file. kBadInput, one line "FILE: test 'NAME' row R column C: message" (R 1-based
/// within the test's array) for: not JSON, "sysid" not true, an unknown "test", unitsPerRotation not > 0, a missing
/// test, a row that is not 9 numbers, a non-finite value, a repeated or decreasing timestamp, a test of < 2 rows.
Status read_sysid_log(const std::string& path, SysIdLog* out);
/// The same from JSON text; `source` names it in messages.
Status parse_sysid_log(const std::string& text, const std::string& source, SysIdLog* out);

/// The tests `which` (indices into tests) as one wheel log for identify() with DynamicsModel::kVoltage: wheel
/// angles phi = position / r [rad], inputs = volts, a run start at each test, resolution from position_resolution_m.
/// `input_delay_s` > 0 delays the voltages: the input at t is the logged voltage at t - delay (0 V before the test's
/// first sample), a dead time between the logged command and the motor (docs/real_logs.md).
/// `skip_onset_s` > 0 drops the first skip_onset_s seconds after the step of each fast test (from its first sample
/// with a non-zero logged voltage): that test then starts in motion, and the fit's first shooting segment there
/// begins at a free state (docs/real_logs.md, "Where we differ, and why"). A fast test that ends before (or never
/// steps) is left out; identify_sysid() rejects that case first.
WheelLog sysid_wheel_log(const SysIdLog& log, const std::vector<int>& which, double input_delay_s = 0.0,
                         double skip_onset_s = 0.0);

/// The first sample of `test` with a non-zero logged voltage on either side (test.size() if none).
std::size_t step_onset(const SysIdTest& test);

/// The logged voltages of `test` delayed by `delay_s` (as in sysid_wheel_log); `right` picks the side.
std::vector<double> delayed_volts(const SysIdTest& test, bool right, double delay_s);

/// Track width from the spin-in-place tests (angular files). Per test, the wheel-distance difference
/// d = (pR - pR0) - (pL - pL0) against the REP-103 heading change psi = heading - heading0 is a line through the
/// origin, d = w psi (a spin in place turns each wheel by psi w / 2); its least-squares slope is the test's estimate.
struct TrackWidthEstimate {
  Status status;
  double track_width_m = 0.0;  ///< mean of the four tests
  double std_m = 0.0;          ///< their spread / sqrt(4): the mean's standard error
  std::array<double, 4> per_test_m{};
  double sysid_formula_m = 0.0;  ///< SysId's (sum |dpL| + sum |dpR|) / sum |dtheta| over the four tests
};
TrackWidthEstimate track_width_from_spin(const SysIdLog& log);

}  // namespace huygens
