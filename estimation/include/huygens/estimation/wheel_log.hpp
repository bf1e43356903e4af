#pragma once
// Logged wheel data for identification (docs/identification.md, "Log format").
//
// CSV, columns matched by name (other columns ignored):
//   t [s]                                   strictly increasing (jitter allowed)
//   phi_left, phi_right [rad]               or  ticks_left, ticks_right [counts] with counts_per_rev
//   tau_left, tau_right [N m]               or  current_left, current_right [A] with motor_constant_Nm_per_A
// Rejected with one line "FILE:ROW:COLUMN: message" (ROW the 1-based line in the file): a missing column, NaN or
// infinite value, a repeated or decreasing timestamp, fewer data rows than `min_rows`.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/csv.hpp"
#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"

namespace huygens {

struct WheelLog {
  std::vector<double> t_s;
  std::vector<double> phi_left_rad, phi_right_rad;
  std::vector<double> tau_left_Nm, tau_right_Nm;
  /// Encoder resolution q = 2 pi / counts_per_rev [rad]; 0 when unknown (angles logged in radians).
  double angle_resolution_rad = 0.0;
  /// Rows (> 0, increasing) where an independent recording begins (the four tests of a SysId file, sysid_log.hpp):
  /// no derivative filter, segment or continuity crosses them. Empty: one recording.
  std::vector<std::size_t> run_starts;

  std::size_t size() const { return t_s.size(); }
  /// [begin, end) of every recording, in order.
  std::vector<std::pair<std::size_t, std::size_t>> runs() const;
};

struct WheelLogReadOptions {
  double counts_per_rev = 0.0;           ///< required for ticks_* columns; also sets q for phi_* columns when > 0
  double motor_constant_Nm_per_A = 0.0;  ///< required for current_* columns: tau = k_t i
  std::size_t min_rows = 2;              ///< e.g. the number of parameters to identify
  Deadline deadline;                     ///< polled while parsing (read_csv): kNotConverged once it expired
};

/// Builds a log from a parsed table; `source` names the file in messages.
Status wheel_log_from_csv(const CsvTable& table, const std::string& source, const WheelLogReadOptions& options,
                          WheelLog* out);
/// Reads and checks the file at `path`.
Status read_wheel_log(const std::string& path, const WheelLogReadOptions& options, WheelLog* out);

/// Checks an in-memory log (sizes, finite values, strictly increasing time, min_rows); same messages, rows
/// counted as in a file with a header line.
Status validate_wheel_log(const WheelLog& log, const std::string& source, std::size_t min_rows);

/// The table t,phi_left,phi_right,tau_left,tau_right (or ticks_left,ticks_right instead of angles when
/// `as_ticks` and the resolution is known).
CsvTable wheel_log_to_csv(const WheelLog& log, bool as_ticks = false);

/// The rows [begin, end) of a log.
WheelLog slice(const WheelLog& log, std::size_t begin, std::size_t end);

}  // namespace huygens
