// libFuzzer target: the WPILib SysId JSON reader behind `huygens identify SYSID.json` (estimation/sysid_log.hpp)
// and what identification does with a log it accepted before any fit: the wheel log of its tests (with an input
// delay and a skipped onset), the step onsets and, for a spin-in-place log, the track width.
// Asserts: one-line errors; the wheel log of an accepted file passes validate_wheel_log (finite values, strictly
// increasing time), as identify() requires.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_checks.hpp"
#include "huygens/estimation/sysid_log.hpp"
#include "huygens/estimation/wheel_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  huygens::SysIdLog log;
  const huygens::Status status = huygens::parse_sysid_log(text, "fuzz.json", &log);
  huygens::fuzz::expect_one_line_error(status, "parse_sysid_log");
  if (!status.ok()) return 0;
  for (const huygens::SysIdTest& test : log.tests) (void)huygens::step_onset(test);
  for (const double delay_s : {0.0, 0.02}) {
    for (const double skip_s : {0.0, 0.1}) {
      const huygens::WheelLog wheels = huygens::sysid_wheel_log(log, {0, 1, 2, 3}, delay_s, skip_s);
      if (const huygens::Status s = huygens::validate_wheel_log(wheels, "sysid", 0); !s.ok())
        huygens::fuzz::broken("the wheel log of an accepted SysId file validates", s.message);
    }
  }
  if (log.angular) (void)huygens::track_width_from_spin(log);
  return 0;
}
