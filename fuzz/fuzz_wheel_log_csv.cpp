// libFuzzer target: the CSV reader (model/csv.hpp) and the wheel-log reader behind `huygens identify LOG.csv`
// (estimation/wheel_log.hpp), with angles or ticks, torques or currents (with and without counts_per_rev and the
// motor constant). Asserts: one-line errors; a table that writes and reads back to the same cells; a log that
// validates and reads back from wheel_log_to_csv() to the same values.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_checks.hpp"
#include "huygens/estimation/wheel_log.hpp"
#include "huygens/model/csv.hpp"

namespace {

using huygens::fuzz::broken;
using huygens::fuzz::same;

void expect_same_table(const huygens::CsvTable& a, const huygens::CsvTable& b) {
  if (a.columns != b.columns || a.data.size() != b.data.size()) broken("csv round trip", "columns differ");
  for (std::size_t c = 0; c < a.data.size(); ++c)
    if (!same(a.data[c], b.data[c])) broken("csv round trip", "column " + a.columns[c] + " differs");
}

void read_log(const huygens::CsvTable& table, const huygens::WheelLogReadOptions& options) {
  huygens::WheelLog log;
  const huygens::Status status = huygens::wheel_log_from_csv(table, "fuzz.csv", options, &log);
  huygens::fuzz::expect_one_line_error(status, "wheel_log_from_csv");
  if (!status.ok()) return;
  if (const huygens::Status again = huygens::validate_wheel_log(log, "log", options.min_rows); !again.ok())
    broken("a read log validates", again.message);
  huygens::WheelLog back;
  huygens::WheelLogReadOptions plain;
  plain.min_rows = options.min_rows;
  if (const huygens::Status s = huygens::wheel_log_from_csv(huygens::wheel_log_to_csv(log), "back", plain, &back);
      !s.ok())
    broken("wheel_log_to_csv reads back", s.message);
  if (!same(log.t_s, back.t_s) || !same(log.phi_left_rad, back.phi_left_rad) ||
      !same(log.phi_right_rad, back.phi_right_rad) || !same(log.tau_left_Nm, back.tau_left_Nm) ||
      !same(log.tau_right_Nm, back.tau_right_Nm))
    broken("wheel log round trip", "values differ");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  huygens::CsvTable table;
  if (!huygens::fuzz::parse_fuzz_csv(data, size, &table)) return 0;
  huygens::CsvTable back;
  if (const huygens::Status s = huygens::parse_csv(huygens::write_csv_string(table), "back.csv", &back); !s.ok())
    broken("write_csv_string reads back", s.message);
  expect_same_table(table, back);

  huygens::WheelLogReadOptions options;  // angles and torques only
  read_log(table, options);
  options.counts_per_rev = 4096.0;         // ticks too (and the resolution of angles)
  options.motor_constant_Nm_per_A = 0.05;  // currents too
  read_log(table, options);
  options.counts_per_rev = 1e-300;  // a scale that overflows the angles
  options.motor_constant_Nm_per_A = 1e300;
  options.min_rows = 0;
  read_log(table, options);
  return 0;
}
