// Implements conditions 1-5 of trajectory_check.hpp; the bounds are derived there.
#include "huygens/model/trajectory_check.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace huygens {
namespace {

enum Q : std::size_t { kV, kA, kOmega, kAlpha, kDv, kDomega, kTime, kFinite, kTheta, kX, kY, kS, kKappa, kCount };

struct QuantityInfo {
  const char* name;
  const char* unit;
  QuantityKind kind;
  const char* value_label;  ///< what worst_abs is, in violation lines
  const char* limit_label;  ///< what limit is, in violation lines
};
constexpr std::array<QuantityInfo, kCount> kInfo = {{
    {"v", "m/s", QuantityKind::kLimit, "|v|", "v_max"},
    {"a", "m/s^2", QuantityKind::kLimit, "|a|", "a_max"},
    {"omega", "rad/s", QuantityKind::kLimit, "|omega|", "omega_max"},
    {"alpha", "rad/s^2", QuantityKind::kLimit, "|alpha|", "alpha_max"},
    {"dv/dt", "", QuantityKind::kIncrement, "|dv|/(a_max h)", "limit"},
    {"domega/dt", "", QuantityKind::kIncrement, "|domega|/(alpha_max h)", "limit"},
    {"time increasing", "s", QuantityKind::kSampling, "h = t1 - t0", "minimum"},
    {"finite values", "", QuantityKind::kSampling, "non-finite values", "allowed"},
    {"theta consistency", "rad", QuantityKind::kConsistency, "|dtheta - h(omega0+omega1)/2|", "tolerance"},
    {"x consistency", "m", QuantityKind::kConsistency, "|dx - h(v0 cos theta0 + v1 cos theta1)/2|", "tolerance"},
    {"y consistency", "m", QuantityKind::kConsistency, "|dy - h(v0 sin theta0 + v1 sin theta1)/2|", "tolerance"},
    {"s consistency", "m", QuantityKind::kConsistency, "|ds - h(v0+v1)/2|", "tolerance"},
    {"kappa consistency", "rad/s", QuantityKind::kConsistency, "|omega - kappa v|", "tolerance"},
}};

constexpr double kNoEnd = std::numeric_limits<double>::quiet_NaN();  // t_end of a row, not an interval
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

class Checker {
 public:
  Checker(const Trajectory& trajectory, const Limits& limits, const CheckOptions& options)
      : tr_(trajectory), lim_(limits), opt_(options) {
    for (std::size_t q = 0; q < kCount; ++q) {
      w_[q].name = kInfo[q].name;
      w_[q].unit = kInfo[q].unit;
      w_[q].kind = kInfo[q].kind;
      w_[q].ratio = -1.0;  // nothing recorded yet
    }
    w_[kTime].worst_abs = kInf;
  }

  CheckReport run() {
    const std::vector<TrajectorySample>& s = tr_.samples;
    for (std::size_t i = 0; i < s.size(); ++i) {
      check_row(i);
      if (i + 1 < s.size()) check_interval(i);
    }
    const bool consistency = opt_.check_consistency;
    const std::array<bool, kCount> active = {true,
                                             true,
                                             true,
                                             true,
                                             true,
                                             true,
                                             true,
                                             true,
                                             consistency,
                                             consistency,
                                             consistency,
                                             consistency && opt_.check_arc_length,
                                             consistency && opt_.check_curvature};
    for (std::size_t q = 0; q < kCount; ++q) {
      if (!active[q]) continue;
      QuantityWorst w = w_[q];
      if (w.ratio < 0.0) {  // never evaluated (single sample, or every row exempt)
        w.ratio = 0.0;
        w.worst_abs = 0.0;
        w.row = opt_.row_base;
        w.time_s = s.empty() ? 0.0 : s.front().t_s;
      }
      report_.worst.push_back(w);
    }
    report_.ok = report_.violation_count == 0;
    return report_;
  }

 private:
  std::string prefix(std::size_t i) const {
    return "t=" + fmt(tr_.samples[i].t_s) + " s (row " + std::to_string(i + opt_.row_base) + "): ";
  }

  void add_violation(std::string line) {
    ++report_.violation_count;
    if (report_.violations.size() < CheckReport::kMaxViolationLines) report_.violations.push_back(std::move(line));
  }

  void set_worst(Q q, std::size_t i, double value, double limit, double ratio) {
    QuantityWorst& w = w_[q];
    w.worst_abs = value;
    w.limit = limit;
    w.ratio = ratio;
    w.row = i + opt_.row_base;
    w.time_s = tr_.samples[i].t_s;
  }

  /// Records `value` against `allowed` (all slack included) for sample or interval start i; `shown` is the
  /// limit reported; t_end is the interval's end time, NaN for a row.
  void record(Q q, std::size_t i, double value, double allowed, double shown, double t_end) {
    const double ratio = value == 0.0 ? 0.0 : value / allowed;  // 0 / 0 (zero tolerances) is no violation
    const double old = w_[q].ratio;
    if (!std::isnan(old) && (std::isnan(ratio) || ratio > old)) set_worst(q, i, value, shown, ratio);
    if (ratio <= 1.0) return;
    w_[q].violated = true;
    const std::string span = std::isnan(t_end) ? "" : " on [" + fmt(tr_.samples[i].t_s) + ", " + fmt(t_end) + "] s";
    const std::string unit = *kInfo[q].unit ? std::string(" ") + kInfo[q].unit : "";
    add_violation(prefix(i) + kInfo[q].name + ": " + kInfo[q].value_label + " = " + fmt(value) + unit + " > " +
                  kInfo[q].limit_label + " " + fmt(shown) + unit + span);
  }

  void check_row(std::size_t i) {
    const TrajectorySample& p = tr_.samples[i];
    const double k = 1.0 + opt_.limit_rel;
    std::string bad;
    const std::pair<const char*, double> fields[] = {
        {"t", p.t_s},
        {"s", p.s_m},
        {"x", p.x_m},
        {"y", p.y_m},
        {"theta", p.theta_rad},
        {"kappa", p.kappa_per_m},
        {"v", p.v_mps},
        {"a", p.a_mps2},
        {"omega", p.omega_radps},
        {"alpha", p.alpha_radps2},
        {"phi_left", i < tr_.phi_left_rad.size() ? tr_.phi_left_rad[i] : 0.0},
        {"phi_right", i < tr_.phi_right_rad.size() ? tr_.phi_right_rad[i] : 0.0},
    };
    double count = 0.0;
    for (const auto& [name, value] : fields) {
      if (std::isfinite(value)) continue;
      bad += std::string(bad.empty() ? "" : ", ") + name + " = " + fmt(value);
      ++count;
    }
    if (count > 0) {
      if (!w_[kFinite].violated) set_worst(kFinite, i, 0.0, 0.0, kInf);
      w_[kFinite].worst_abs += count;
      w_[kFinite].violated = true;
      add_violation(prefix(i) + "finite values: " + bad);
    }
    record(kV, i, std::fabs(p.v_mps), lim_.v_max_mps * k, lim_.v_max_mps, kNoEnd);
    record(kA, i, std::fabs(p.a_mps2), lim_.a_max_mps2 * k, lim_.a_max_mps2, kNoEnd);
    record(kOmega, i, std::fabs(p.omega_radps), lim_.omega_max_radps * k, lim_.omega_max_radps, kNoEnd);
    record(kAlpha, i, std::fabs(p.alpha_radps2), lim_.alpha_max_radps2 * k, lim_.alpha_max_radps2, kNoEnd);
    const bool turn_in_place = p.kappa_per_m == 0.0 && std::fabs(p.v_mps) <= opt_.curvature_abs_radps;
    if (opt_.check_consistency && opt_.check_curvature && !turn_in_place) {  // condition 5
      const double kv = p.kappa_per_m * p.v_mps;
      const double tol = opt_.curvature_abs_radps + opt_.roundoff_rel * (std::fabs(p.omega_radps) + std::fabs(kv));
      record(kKappa, i, std::fabs(p.omega_radps - kv), tol, tol, kNoEnd);
    }
  }

  /// Condition 4 for one quantity: |dp - h(f0+f1)/2| <= m h^2/4 (1+r)^2 + abs_tol + round-off.
  void residual(Q q, std::size_t i, double p0, double p1, double f0, double f1, double m, double abs_tol) {
    const double t0 = tr_.samples[i].t_s, t1 = tr_.samples[i + 1].t_s, h = t1 - t0;
    const double k = 1.0 + opt_.limit_rel;
    const double trapezoid = 0.5 * h * (f0 + f1);
    const double tol = 0.25 * m * h * h * k * k + abs_tol +
                       opt_.roundoff_rel * (std::fabs(p0) + std::fabs(p1) + 0.5 * h * (std::fabs(f0) + std::fabs(f1)));
    record(q, i, std::fabs((p1 - p0) - trapezoid), tol, tol, t1);
  }

  /// Condition 3: |dq| / (q_max h) against 1 + r plus the round-off of the stored values.
  void increment(Q q, std::size_t i, double q0, double q1, double q_max) {
    const double h = tr_.samples[i + 1].t_s - tr_.samples[i].t_s;
    const double allowed = 1.0 + opt_.limit_rel + opt_.roundoff_rel * (std::fabs(q0) + std::fabs(q1)) / (q_max * h);
    record(q, i, std::fabs(q1 - q0) / (q_max * h), allowed, 1.0, tr_.samples[i + 1].t_s);
  }

  void check_interval(std::size_t i) {
    const TrajectorySample& p0 = tr_.samples[i];
    const TrajectorySample& p1 = tr_.samples[i + 1];
    const double h = p1.t_s - p0.t_s;
    const double smallest = w_[kTime].worst_abs;  // a NaN step stays the worst
    if (w_[kTime].ratio < 0.0 || (!std::isnan(smallest) && !(h >= smallest)))
      set_worst(kTime, i, h, 0.0, h > 0.0 ? 0.0 : kInf);
    if (!(h > 0.0)) {  // the bounds below need h > 0; the interval is already a violation
      w_[kTime].violated = true;
      add_violation(prefix(i) + "time increasing: t = " + fmt(p0.t_s) + " s is followed by t = " + fmt(p1.t_s) +
                    " s (row " + std::to_string(i + 1 + opt_.row_base) + ")");
      return;
    }
    increment(kDv, i, p0.v_mps, p1.v_mps, lim_.a_max_mps2);
    increment(kDomega, i, p0.omega_radps, p1.omega_radps, lim_.alpha_max_radps2);
    if (!opt_.check_consistency) return;
    const double m_xy = lim_.planar_acceleration_bound_mps2();
    residual(kTheta, i, p0.theta_rad, p1.theta_rad, p0.omega_radps, p1.omega_radps, lim_.alpha_max_radps2,
             opt_.consistency_abs_rad);
    residual(kX, i, p0.x_m, p1.x_m, p0.v_mps * std::cos(p0.theta_rad), p1.v_mps * std::cos(p1.theta_rad), m_xy,
             opt_.consistency_abs_m);
    residual(kY, i, p0.y_m, p1.y_m, p0.v_mps * std::sin(p0.theta_rad), p1.v_mps * std::sin(p1.theta_rad), m_xy,
             opt_.consistency_abs_m);
    if (opt_.check_arc_length)
      residual(kS, i, p0.s_m, p1.s_m, p0.v_mps, p1.v_mps, lim_.a_max_mps2, opt_.consistency_abs_m);
  }

  const Trajectory& tr_;
  const Limits& lim_;
  const CheckOptions& opt_;
  std::array<QuantityWorst, kCount> w_;
  CheckReport report_;
};

}  // namespace

bool CheckOptions::IsValid(std::string* error) const {
  const std::pair<const char*, double> fields[] = {{"limit_rel", limit_rel},
                                                   {"consistency_abs_m", consistency_abs_m},
                                                   {"consistency_abs_rad", consistency_abs_rad},
                                                   {"curvature_abs_radps", curvature_abs_radps},
                                                   {"roundoff_rel", roundoff_rel}};
  for (const auto& [name, value] : fields) {
    if (std::isfinite(value) && value >= 0.0) continue;
    if (error) *error = std::string("check option ") + name + " " + fmt(value) + " must be finite and >= 0";
    return false;
  }
  return true;
}

const QuantityWorst* CheckReport::find(std::string_view name) const {
  for (const QuantityWorst& w : worst)
    if (w.name == name) return &w;
  return nullptr;
}

CheckReport check_trajectory(const Trajectory& trajectory, const Limits& limits, const CheckOptions& options) {
  const auto unusable = [](std::string line) {  // input the conditions cannot even be evaluated on
    CheckReport report;
    report.ok = false;
    report.violations.push_back(std::move(line));
    report.violation_count = 1;
    return report;
  };
  std::string error;
  if (!limits.IsValid(&error)) return unusable("invalid limits: " + error);
  if (!options.IsValid(&error)) return unusable(error);
  const std::size_t n = trajectory.samples.size(), n_left = trajectory.phi_left_rad.size();
  if ((n_left != 0 && n_left != n) || trajectory.phi_right_rad.size() != n_left)
    return unusable("wheel angles: " + std::to_string(n_left) + " left and " +
                    std::to_string(trajectory.phi_right_rad.size()) + " right values for " + std::to_string(n) +
                    " samples");
  return Checker(trajectory, limits, options).run();
}

}  // namespace huygens
