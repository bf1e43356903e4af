#include "huygens/estimation/wheel_log.hpp"

#include <cmath>

#include "huygens/model/pose.hpp"

namespace huygens {
namespace {

std::string where(const std::string& source, std::size_t row, const std::string& column) {
  return source + ":" + std::to_string(row) + ":" + column + ":";
}

std::size_t file_row(std::size_t k) { return k + 2; }  // line 1 is the header

Status pick(const CsvTable& table, const std::string& source, const char* a, double scale, const char* needs,
            std::vector<double>* left, std::vector<double>* right, bool* found) {
  const std::vector<double>* l = table.column(std::string(a) + "_left");
  const std::vector<double>* r = table.column(std::string(a) + "_right");
  *found = l || r;
  if (!*found) return Status::Ok();
  if (!l || !r)
    return Status::BadInput(where(source, 1, std::string(a) + (l ? "_right" : "_left")) + " missing column (" + a +
                            "_left and " + a + "_right go together)");
  if (!(scale > 0.0 && std::isfinite(scale)))
    return Status::BadInput(source + ": column '" + a + "_left' needs " + needs + " > 0");
  left->resize(l->size());
  right->resize(r->size());
  for (std::size_t k = 0; k < l->size(); ++k) (*left)[k] = scale * (*l)[k], (*right)[k] = scale * (*r)[k];
  return Status::Ok();
}

}  // namespace

Status validate_wheel_log(const WheelLog& log, const std::string& source, std::size_t min_rows) {
  const std::size_t n = log.t_s.size();
  const std::vector<double>* cols[] = {&log.t_s, &log.phi_left_rad, &log.phi_right_rad, &log.tau_left_Nm,
                                       &log.tau_right_Nm};
  const char* names[] = {"t", "phi_left", "phi_right", "tau_left", "tau_right"};
  for (int c = 0; c < 5; ++c)
    if (cols[c]->size() != n) return Status::BadInput(source + ": column '" + names[c] + "' has a different length");
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 5; ++c)
      if (!std::isfinite((*cols[c])[k]))
        return Status::BadInput(where(source, file_row(k), names[c]) + " value is not finite (" +
                                format_csv_number((*cols[c])[k]) + ")");
    if (k > 0 && !(log.t_s[k] > log.t_s[k - 1]))
      return Status::BadInput(where(source, file_row(k), "t") + " timestamp " + format_csv_number(log.t_s[k]) +
                              (log.t_s[k] == log.t_s[k - 1] ? " repeats" : " goes back from ") +
                              (log.t_s[k] == log.t_s[k - 1] ? std::string() : format_csv_number(log.t_s[k - 1])) +
                              ": timestamps must be strictly increasing");
  }
  if (n < min_rows)
    return Status::BadInput(where(source, n ? file_row(n - 1) : 1, "t") + " the log has " + std::to_string(n) +
                            " rows, fewer than the " + std::to_string(min_rows) + " it needs (parameters to identify)");
  return Status::Ok();
}

Status wheel_log_from_csv(const CsvTable& table, const std::string& source, const WheelLogReadOptions& options,
                          WheelLog* out) {
  *out = WheelLog{};
  const std::vector<double>* t = table.column("t");
  if (!t) return Status::BadInput(where(source, 1, "t") + " missing column");
  out->t_s = *t;
  bool found = false;
  Status s = pick(table, source, "phi", 1.0, "", &out->phi_left_rad, &out->phi_right_rad, &found);
  if (!s.ok()) return s;
  if (!found) {
    s = pick(table, source, "ticks", kTwoPi / options.counts_per_rev, "--counts-per-rev", &out->phi_left_rad,
             &out->phi_right_rad, &found);
    if (!s.ok()) return s;
    if (!found) return Status::BadInput(where(source, 1, "phi_left") + " missing column (or ticks_left, ticks_right)");
  }
  if (options.counts_per_rev > 0.0) out->angle_resolution_rad = kTwoPi / options.counts_per_rev;
  s = pick(table, source, "tau", 1.0, "", &out->tau_left_Nm, &out->tau_right_Nm, &found);
  if (!s.ok()) return s;
  if (found && options.motor_constant_Nm_per_A > 0.0) {  // it would be silently ignored
    return Status::BadInput(
        where(source, 1, "tau_left") + " --motor-constant " + format_csv_number(options.motor_constant_Nm_per_A) +
        " N m/A is given, but the log has torque columns: it converts current_left, current_right only");
  }
  if (!found) {
    s = pick(table, source, "current", options.motor_constant_Nm_per_A, "--motor-constant", &out->tau_left_Nm,
             &out->tau_right_Nm, &found);
    if (!s.ok()) return s;
    if (!found)
      return Status::BadInput(where(source, 1, "tau_left") + " missing column (or current_left, current_right)");
  }
  return validate_wheel_log(*out, source, options.min_rows);
}

Status read_wheel_log(const std::string& path, const WheelLogReadOptions& options, WheelLog* out) {
  CsvTable table;
  Status s = read_csv(path, &table, options.deadline);
  if (!s.ok()) return s;
  return wheel_log_from_csv(table, path, options, out);
}

CsvTable wheel_log_to_csv(const WheelLog& log, bool as_ticks) {
  CsvTable table;
  table.add_column("t", log.t_s);
  if (as_ticks && log.angle_resolution_rad > 0.0) {
    auto ticks = [&](const std::vector<double>& phi) {
      std::vector<double> c(phi.size());
      for (std::size_t k = 0; k < phi.size(); ++k) c[k] = std::round(phi[k] / log.angle_resolution_rad);
      return c;
    };
    table.add_column("ticks_left", ticks(log.phi_left_rad));
    table.add_column("ticks_right", ticks(log.phi_right_rad));
  } else {
    table.add_column("phi_left", log.phi_left_rad);
    table.add_column("phi_right", log.phi_right_rad);
  }
  table.add_column("tau_left", log.tau_left_Nm);
  table.add_column("tau_right", log.tau_right_Nm);
  return table;
}

std::vector<std::pair<std::size_t, std::size_t>> WheelLog::runs() const {
  std::vector<std::pair<std::size_t, std::size_t>> r;
  std::size_t begin = 0;
  for (std::size_t s : run_starts) {
    if (s > begin && s < size()) r.emplace_back(begin, s), begin = s;
  }
  if (begin < size()) r.emplace_back(begin, size());
  return r;
}

WheelLog slice(const WheelLog& log, std::size_t begin, std::size_t end) {
  WheelLog s;
  s.angle_resolution_rad = log.angle_resolution_rad;
  for (std::size_t r : log.run_starts)
    if (r > begin && r < end) s.run_starts.push_back(r - begin);
  auto cut = [&](const std::vector<double>& v) { return std::vector<double>(v.begin() + begin, v.begin() + end); };
  s.t_s = cut(log.t_s);
  s.phi_left_rad = cut(log.phi_left_rad);
  s.phi_right_rad = cut(log.phi_right_rad);
  s.tau_left_Nm = cut(log.tau_left_Nm);
  s.tau_right_Nm = cut(log.tau_right_Nm);
  return s;
}

}  // namespace huygens
