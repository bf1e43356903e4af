#include "huygens/tracking/fleet_coordination.hpp"

#include <cmath>

#include "huygens/model/csv.hpp"

namespace huygens {

bool CoordinationGains::IsValid(std::string* error) const {
  const std::pair<const char*, double> gains[] = {{"k_xi", k_xi_per_s}, {"k_cc", k_cc_per_s2}, {"gamma", gamma}};
  for (const auto& [name, value] : gains) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      if (error)
        *error = std::string("coordination gain ") + name + " " + format_csv_number(value) + " must be positive";
      return false;
    }
  }
  return true;
}

double LeaderSpeed::w(double t) const { return w0 + w_amplitude * std::sin(w_frequency_radps * t + w_phase_rad); }

double LeaderSpeed::w_dot(double t) const {
  return w_amplitude * w_frequency_radps * std::cos(w_frequency_radps * t + w_phase_rad);
}

bool LeaderSpeed::IsValid(std::string* error) const {
  const double values[] = {theta, w0, w_amplitude, w_frequency_radps, w_phase_rad, theta_hat0};
  for (double v : values) {
    if (!std::isfinite(v)) {
      if (error) *error = "leader speed: a parameter is not finite";
      return false;
    }
  }
  return true;
}

void FormationSchedule::offset(int i, double t, double* d, double* d_dot, double* d_ddot) const {
  *d = *d_dot = *d_ddot = 0.0;
  if (steps.empty()) return;
  *d = steps.front().offsets[i];
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const double t0 = steps[k].t_s;
    if (t < t0) break;
    const double from = steps[k - 1].offsets[i], to = steps[k].offsets[i], T = switch_duration_s;
    const double u = (t - t0) / T;
    if (u >= 1.0) {
      *d = to;
      *d_dot = *d_ddot = 0.0;
      continue;
    }
    // Quintic smoothstep h(u) = 10u^3 - 15u^4 + 6u^5: h, h', h'' vanish at u = 0 and h', h'' at u = 1.
    const double h = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    const double h1 = 30.0 * u * u * (1.0 - u) * (1.0 - u);
    const double h2 = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
    *d = from + (to - from) * h;
    *d_dot = (to - from) * h1 / T;
    *d_ddot = (to - from) * h2 / (T * T);
  }
}

bool FormationSchedule::IsValid(int robots, std::string* error) const {
  const auto bad = [&](const std::string& what) {
    if (error) *error = "formation: " + what;
    return false;
  };
  if (!(switch_duration_s > 0.0) || !std::isfinite(switch_duration_s)) return bad("switch duration must be positive");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string at = "step " + std::to_string(k + 1);
    if (static_cast<int>(steps[k].offsets.size()) != robots) {
      return bad(at + " has " + std::to_string(steps[k].offsets.size()) + " offsets for " + std::to_string(robots) +
                 " robots");
    }
    if (!std::isfinite(steps[k].t_s)) return bad(at + ": time is not finite");
    if (k > 0 && !(steps[k].t_s >= steps[k - 1].t_s + switch_duration_s)) {
      return bad(at + " at t = " + format_csv_number(steps[k].t_s) + " s starts before the switch before it ends");
    }
    for (double d : steps[k].offsets) {
      if (!std::isfinite(d)) return bad(at + ": an offset is not finite");
    }
  }
  return true;
}

CoordinationRates coordination_law(const CoordinationState& x, double t, double neighbour_s_tilde_sum, int degree,
                                   const double d[3], bool leader, const CoordinationGains& g,
                                   const LeaderSpeed& speed) {
  CoordinationRates r;
  const double s_tilde = x.s - d[0];
  r.disagreement = degree * s_tilde - neighbour_s_tilde_sum;                                      // (L s~)_i
  const double feed = g.formation_law == FormationLaw::kDerivative ? d[2] + g.k_xi_per_s * d[1]   // (13), our reading
                                                                   : d[1] + g.k_xi_per_s * d[0];  // (13), printed
  const double v_cc = feed - g.k_cc_per_s2 * r.disagreement;
  r.xi_dot = -g.k_xi_per_s * x.xi + v_cc;  // (8)
  const double w = speed.w(t);
  const bool estimates = !leader && !speed.followers_know_theta;
  const double theta = estimates ? x.theta_hat : speed.theta;
  r.theta_hat_dot = estimates ? -g.gamma * w * r.disagreement : 0.0;  // (19)
  r.v_L_hat = w * theta;                                              // (17)
  r.s_dot = x.xi + r.v_L_hat;                                         // (8), (18)
  r.s_ddot = r.xi_dot + speed.w_dot(t) * theta + w * r.theta_hat_dot;
  return r;
}

}  // namespace huygens
