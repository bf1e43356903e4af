// WPILib SysId JSON logs: reading, the wheel log for identify(), and the track width of the spin tests
// (sysid_log.hpp; format: ../shared/data/real/README.md).
#include "huygens/estimation/sysid_log.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "huygens/model/input_text.hpp"
#include "huygens/model/pose.hpp"

namespace huygens {
namespace {

constexpr std::size_t kColumns = 9;
constexpr double kTimeTolerance = 1e-9;       // [s] timestamps this close count as equal when delaying the voltages
constexpr std::size_t kMaxReasonChars = 240;  // of a JSON parser's message: its words, not the input
constexpr const char* kColumnNames[kColumns] = {"t", "VL", "VR", "pL", "pR", "vL", "vR", "theta", "omega"};

Status bad(const std::string& source, const std::string& what) { return Status::BadInput(source + ": " + what); }

std::string number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

Status read_test(const nlohmann::json& rows, const std::string& source, const std::string& name, double upr,
                 SysIdTest* t) {
  const std::string at = "test '" + name + "'";
  if (!rows.is_array()) return bad(source, at + " must be an array of rows");
  if (rows.size() < 2) return bad(source, at + " has " + std::to_string(rows.size()) + " rows, fewer than 2");
  t->name = name;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const nlohmann::json& row = rows[k];
    const std::string where = at + " row " + std::to_string(k + 1);
    if (!row.is_array() || row.size() != kColumns)
      return bad(source, where + ": must be " + std::to_string(kColumns) +
                             " numbers [t, VL, VR, pL, pR, vL, vR, theta, omega]");
    double v[kColumns];
    for (std::size_t c = 0; c < kColumns; ++c) {
      if (!row[c].is_number()) return bad(source, where + " column " + kColumnNames[c] + ": not a number");
      v[c] = row[c].get<double>();
      if (!std::isfinite(v[c])) return bad(source, where + " column " + kColumnNames[c] + ": value is not finite");
    }
    if (k > 0 && !(v[0] > t->t_s.back()))
      return bad(source, where + " column t: timestamp " + number(v[0]) +
                             (v[0] == t->t_s.back() ? " repeats" : " goes back from " + number(t->t_s.back())) +
                             ": timestamps must be strictly increasing");
    t->t_s.push_back(v[0]);
    t->volts_left_V.push_back(v[1]);
    t->volts_right_V.push_back(v[2]);
    t->position_left_m.push_back(upr * v[3]);
    t->position_right_m.push_back(upr * v[4]);
    t->speed_left_mps.push_back(upr * v[5]);
    t->speed_right_mps.push_back(upr * v[6]);
    t->heading_rad.push_back(-v[7]);  // SysId's gyro angle grows clockwise; REP-103 is counter-clockwise
  }
  return Status::Ok();
}

/// The JSON text into *j; "SOURCE:LINE:COLUMN: invalid JSON: REASON" at the byte where the parser stopped otherwise
/// (nlohmann's reason, the token it last read as an excerpt).
Status parse_json(const std::string& text, const std::string& source, nlohmann::json* j) {
  try {
    *j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t line = 1, column = 1;  // of the byte e.byte (1-based) names
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n')
        ++line, column = 1;
      else
        ++column;
    }
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("column"));  // after "parse error at line L, column C"
    reason = colon == std::string::npos ? "parse error" : reason.substr(colon + 2);
    // nlohmann: "REASON; last read: 'TOKEN'" and maybe "; expected WHAT" after it; TOKEN is input
    const std::string kLastRead = "; last read: '";
    if (const std::size_t last = reason.find(kLastRead); last != std::string::npos) {
      const std::size_t token = last + kLastRead.size();
      std::size_t end = reason.rfind("'; expected ");
      if (end == std::string::npos || end < token) end = reason.size() - 1;  // the closing quote
      reason =
          reason.substr(0, token) + excerpt(std::string_view(reason).substr(token, end - token)) + reason.substr(end);
    }
    return Status::BadInput(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                            ": invalid JSON: " + excerpt(reason, kMaxReasonChars));
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range.406 "number overflow parsing '1e999'"
    const std::string what = e.what();
    const std::size_t id_end = what.find("] ");  // after nlohmann's "[json.exception.NAME.ID] "
    return bad(source, "invalid JSON: " +
                           excerpt(id_end == std::string::npos ? what : what.substr(id_end + 2), kMaxReasonChars));
  }
  return Status::Ok();
}

/// "key 'KEY' is missing" or, when present, "key 'KEY' must be WHAT, got TYPE" (unless `ok` says it is WHAT).
Status key_of_type(const nlohmann::json& j, const std::string& source, const char* key,
                   bool (*ok)(const nlohmann::json&), const char* what) {
  if (!j.contains(key)) return bad(source, std::string("key '") + key + "' is missing");
  if (!ok(j[key])) return bad(source, std::string("key '") + key + "' must be " + what + ", got " + j[key].type_name());
  return Status::Ok();
}

double smallest_step(const std::vector<double>& p) {
  double q = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double d = std::abs(p[k] - p[k - 1]);
    if (d > 0.0 && (q == 0.0 || d < q)) q = d;
  }
  return q;
}

}  // namespace

const std::array<const char*, 4>& sysid_test_names() {
  static const std::array<const char*, 4> names = {"slow-forward", "slow-backward", "fast-forward", "fast-backward"};
  return names;
}

double SysIdLog::wheel_radius_m() const { return units_per_rotation_m / kTwoPi; }

Status parse_sysid_log(const std::string& text, const std::string& source, SysIdLog* out) {
  *out = SysIdLog{};
  nlohmann::json j;
  if (Status s = parse_json(text, source, &j); !s.ok()) return s;
  if (!j.is_object()) return bad(source, std::string("not a JSON object (a SysId log is one), got ") + j.type_name());
  if (!j.contains("sysid") || j["sysid"] != true) return bad(source, "key 'sysid' must be true (not a SysId log?)");
  const auto is_string = [](const nlohmann::json& x) { return x.is_string(); };
  const auto is_number = [](const nlohmann::json& x) { return x.is_number(); };
  if (Status s = key_of_type(j, source, "test", is_string, "a string"); !s.ok()) return s;
  const std::string test = j["test"].get<std::string>();
  if (test != "Drivetrain" && test != "Drivetrain (Angular)")
    return bad(source,
               "test '" + excerpt(test) + "' is not a drivetrain test ('Drivetrain' or 'Drivetrain (Angular)')");
  out->angular = test == "Drivetrain (Angular)";
  if (Status s = key_of_type(j, source, "unitsPerRotation", is_number, "a number"); !s.ok()) return s;
  const double upr = j["unitsPerRotation"].get<double>();
  if (!(upr > 0.0 && std::isfinite(upr))) return bad(source, "unitsPerRotation " + number(upr) + " must be > 0");
  out->units_per_rotation_m = upr;
  for (std::size_t i = 0; i < 4; ++i) {
    const char* name = sysid_test_names()[i];
    if (!j.contains(name)) return bad(source, std::string("test '") + name + "' is missing");
    if (Status s = read_test(j[name], source, name, upr, &out->tests[i]); !s.ok()) return s;
  }
  double q = 0.0;
  for (int i = 0; i < 2; ++i)
    for (const auto* p : {&out->tests[i].position_left_m, &out->tests[i].position_right_m}) {
      const double s = smallest_step(*p);
      if (s > 0.0 && (q == 0.0 || s < q)) q = s;
    }
  out->position_resolution_m = q;
  return Status::Ok();
}

Status read_sysid_log(const std::string& path, SysIdLog* out) {
  std::string text;
  if (Status s = read_input_file(path, &text); !s.ok()) return s;
  return parse_sysid_log(text, path, out);
}

std::vector<double> delayed_volts(const SysIdTest& t, bool right, double delay_s) {
  const std::vector<double>& v = right ? t.volts_right_V : t.volts_left_V;
  if (!(delay_s > 0.0)) return v;
  std::vector<double> out(t.size(), 0.0);
  std::size_t j = 0;  // the last sample at or before t_k - delay
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double at = t.t_s[k] - delay_s + kTimeTolerance;  // a delay of whole samples picks the sample exactly
    while (j + 1 < t.size() && t.t_s[j + 1] <= at) ++j;
    out[k] = t.t_s[j] <= at ? v[j] : 0.0;
  }
  return out;
}

std::size_t step_onset(const SysIdTest& t) {
  std::size_t k = 0;
  while (k < t.size() && t.volts_left_V[k] == 0.0 && t.volts_right_V[k] == 0.0) ++k;
  return k;
}

WheelLog sysid_wheel_log(const SysIdLog& log, const std::vector<int>& which, double input_delay_s,
                         double skip_onset_s) {
  WheelLog w;
  const double r = log.wheel_radius_m();
  w.angle_resolution_rad = log.position_resolution_m / r;
  for (int i : which) {
    const SysIdTest& t = log.tests[i];
    std::size_t first = 0;
    if (skip_onset_s > 0.0 && i >= 2) {  // tests[2], tests[3]: the fast (step) tests
      const std::size_t onset = step_onset(t);
      first = onset;
      if (onset < t.size())
        while (first < t.size() && t.t_s[first] < t.t_s[onset] + skip_onset_s - kTimeTolerance) ++first;
    }
    if (first >= t.size()) continue;
    if (!w.t_s.empty()) w.run_starts.push_back(w.size());
    const double shift = w.t_s.empty() ? 0.0 : w.t_s.back() + 1.0 - t.t_s.front();  // keep time increasing
    const std::vector<double> vl = delayed_volts(t, false, input_delay_s), vr = delayed_volts(t, true, input_delay_s);
    for (std::size_t k = first; k < t.size(); ++k) {
      w.t_s.push_back(t.t_s[k] + shift);
      w.phi_left_rad.push_back(t.position_left_m[k] / r);
      w.phi_right_rad.push_back(t.position_right_m[k] / r);
      w.tau_left_Nm.push_back(vl[k]);
      w.tau_right_Nm.push_back(vr[k]);
    }
  }
  return w;
}

TrackWidthEstimate track_width_from_spin(const SysIdLog& log) {
  TrackWidthEstimate e;
  if (!log.angular) return e.status = Status::BadInput("track width: not an angular (spin-in-place) log"), e;
  double wheels = 0.0, turned = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const SysIdTest& t = log.tests[i];
    double dd = 0.0, pp = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double d = (t.position_right_m[k] - t.position_right_m[0]) - (t.position_left_m[k] - t.position_left_m[0]);
      const double psi = t.heading_rad[k] - t.heading_rad[0];
      dd += d * psi, pp += psi * psi;
      if (k > 0) {
        wheels += std::abs(t.position_left_m[k] - t.position_left_m[k - 1]) +
                  std::abs(t.position_right_m[k] - t.position_right_m[k - 1]);
        turned += std::abs(t.heading_rad[k] - t.heading_rad[k - 1]);
      }
    }
    if (!(pp > 0.0))
      return e.status =
                 Status::BadInput(std::string("track width: the heading never changes in test '") + t.name + "'"),
             e;
    e.per_test_m[i] = dd / pp;
  }
  double mean = 0.0, var = 0.0;
  for (double w : e.per_test_m) mean += w / 4.0;
  for (double w : e.per_test_m) var += (w - mean) * (w - mean) / 3.0;
  e.track_width_m = mean;
  e.std_m = std::sqrt(var / 4.0);
  e.sysid_formula_m = wheels / turned;
  return e;
}

}  // namespace huygens
