// format_check_report (trajectory_check.hpp): the text `huygens check` prints and the test helpers show.
#include <cstdio>
#include <string>

#include "huygens/model/trajectory_check.hpp"

namespace huygens {
namespace {

template <typename... Args>
std::string printf_string(const char* format, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

}  // namespace

std::string format_check_report(const CheckReport& report, const Limits& limits) {
  std::string text =
      printf_string("limits: v_max %.9g m/s, a_max %.9g m/s^2, omega_max %.9g rad/s, alpha_max %.9g rad/s^2\n",
                    limits.v_max_mps, limits.a_max_mps2, limits.omega_max_radps, limits.alpha_max_radps2);
  if (!report.worst.empty())
    text += printf_string("%-18s %-17s %-17s %-8s %-14s %-8s %s\n", "quantity", "worst", "limit/tolerance", "unit",
                          "at t [s]", "row", "result");
  for (const QuantityWorst& w : report.worst)
    text += printf_string("%-18s %-17.10g %-17.10g %-8s %-14.9g %-8zu %s\n", w.name.c_str(), w.worst_abs, w.limit,
                          w.unit.c_str(), w.time_s, w.row, w.violated ? "VIOLATED" : "ok");
  if (!report.violations.empty()) {
    text += printf_string("violations (%zu):\n", report.violation_count);
    for (const std::string& line : report.violations) text += "  " + line + "\n";
    if (report.violation_count > report.violations.size())
      text += printf_string("  ... and %zu more\n", report.violation_count - report.violations.size());
  }
  text += report.ok ? "result: ok\n" : printf_string("result: VIOLATED (%zu violations)\n", report.violation_count);
  return text;
}

}  // namespace huygens
