// identify(): the equation-error guess, the output-error fit, uncertainty and the held-out fit (identify.hpp).
#include "huygens/estimation/identify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "identify_internal.hpp"

namespace huygens {
namespace {

double nrmse(const std::vector<double>& sim, const std::vector<double>& meas) {
  double mean = 0.0, se = 0.0, var = 0.0;
  for (double m : meas) mean += m;
  mean /= static_cast<double>(meas.size());
  for (std::size_t k = 0; k < meas.size(); ++k) {
    se += (sim[k] - meas[k]) * (sim[k] - meas[k]);
    var += (meas[k] - mean) * (meas[k] - mean);
  }
  return var > 0.0 ? std::sqrt(se / var) : std::numeric_limits<double>::infinity();
}

HeldOutFit held_out_fit(const WheelLog& log, std::size_t n_fit, const RobotDynamics& d, const IdentifyOptions& o) {
  HeldOutFit h;
  const WheelLog v = slice(log, n_fit, log.size());
  std::vector<double> al, ar;
  detail::differentiate(v.t_s, v.phi_left_rad, o.filter_half_window, &h.speed_measured_left, &al);
  detail::differentiate(v.t_s, v.phi_right_rad, o.filter_half_window, &h.speed_measured_right, &ar);
  const double half_q = 0.5 * log.angle_resolution_rad;
  const PlantState x0{v.phi_left_rad[0] + half_q, v.phi_right_rad[0] + half_q, h.speed_measured_left[0],
                      h.speed_measured_right[0]};
  std::vector<PlantState> x;
  const double step =
      1.01 * (v.t_s.back() - v.t_s.front()) / static_cast<double>(v.size() - 1) / o.substeps;  // as in the fit (about)
  if (!simulate_plant(d, v.t_s, v.tau_left_Nm, v.tau_right_Nm, x0, {step, o.coulomb_width_radps}, &x).ok()) return h;
  h.t_s = v.t_s;
  std::vector<double> pl, pr;
  for (const PlantState& s : x) {
    pl.push_back(s[0] - half_q), pr.push_back(s[1] - half_q);
    h.speed_simulated_left.push_back(s[2]), h.speed_simulated_right.push_back(s[3]);
  }
  h.nrmse_angle_left = nrmse(pl, v.phi_left_rad);
  h.nrmse_angle_right = nrmse(pr, v.phi_right_rad);
  h.nrmse_speed_left = nrmse(h.speed_simulated_left, h.speed_measured_left);
  h.nrmse_speed_right = nrmse(h.speed_simulated_right, h.speed_measured_right);
  return h;
}

}  // namespace

bool IdentifyOptions::IsValid(std::string* error) const {
  auto bad = [error](const std::string& what, double v, const char* rule) {
    if (error) {
      std::ostringstream s;
      s << what << " " << v << " " << rule;
      *error = s.str();
    }
    return false;
  };
  if (!geometry.IsValid(error)) return false;
  if (!(coulomb_width_radps > 0.0))
    return bad("Coulomb smoothing width [rad/s]", coulomb_width_radps, "must be positive");
  if (!(segment_length_s >= 0.0 && std::isfinite(segment_length_s)))
    return bad("segment length [s]", segment_length_s, "must be >= 0 (0: automatic)");
  if (!(continuity_weight > 0.0)) return bad("continuity weight", continuity_weight, "must be positive");
  if (!(held_out_fraction >= 0.0 && held_out_fraction < 0.9))
    return bad("held-out fraction", held_out_fraction, "must be in [0, 0.9)");
  if (filter_half_window < 2) return bad("filter half window", filter_half_window, "must be >= 2 samples");
  if (!(angle_noise_rad >= 0.0)) return bad("angle noise [rad]", angle_noise_rad, "must be >= 0");
  if (substeps < 1) return bad("substeps", substeps, "must be >= 1");
  if (max_iterations < 1) return bad("max iterations", max_iterations, "must be >= 1");
  if (!(time_budget_s > 0.0)) return bad("time budget [s]", time_budget_s, "must be positive");
  if (initial_guess) {
    if (initial_guess->model != model) return bad("initial guess model", 0, "differs from the model to identify");
    std::string why;
    if (!initial_guess->IsValid(&why)) {
      if (error) *error = "initial guess: " + why;
      return false;
    }
  }
  return true;
}

namespace {

/// The voltage model as the wheels model per wheel angle (voltage_dynamics.hpp): H = kA r, b = kV r, c = kS.
RobotDynamics voltage_as_wheels(const RobotDynamics& d) {
  RobotDynamics w;
  w.wheels.left = d.voltage.as_wheel_params(d.voltage.left);
  w.wheels.right = d.voltage.as_wheel_params(d.voltage.right);
  w.wheels.torque_limit_Nm = d.voltage.voltage_limit_V;
  return w;
}

/// The wheels report of a voltage log back in kA, kV, kS (r the wheel radius).
void wheels_to_voltage(double r, IdentifyReport* rep) {
  auto convert = [r](const RobotDynamics& w) {
    RobotDynamics d;
    d.model = DynamicsModel::kVoltage;
    d.voltage.wheel_radius_m = r;
    d.voltage.left = {w.wheels.left.coulomb_Nm, w.wheels.left.viscous_Nms / r, w.wheels.left.inertia_kgm2 / r};
    d.voltage.right = {w.wheels.right.coulomb_Nm, w.wheels.right.viscous_Nms / r, w.wheels.right.inertia_kgm2 / r};
    return d;
  };
  rep->estimate = convert(rep->estimate);
  rep->equation_error = convert(rep->equation_error);
  const std::vector<std::string> names = parameter_names(DynamicsModel::kVoltage);
  for (std::size_t i = 0; i < rep->parameters.size(); ++i) {
    ParameterEstimate& p = rep->parameters[i];
    const double scale = i % 3 == 2 ? 1.0 : 1.0 / r;  // kS is in V already
    p.name = names[i];
    p.value *= scale, p.std *= scale, p.std_white *= scale, p.initial *= scale;
  }
}

}  // namespace

IdentifyReport identify(const WheelLog& log, const IdentifyOptions& o) {
  if (o.model == DynamicsModel::kVoltage) {
    IdentifyOptions w = o;
    w.model = DynamicsModel::kWheels;
    if (o.initial_guess) w.initial_guess = voltage_as_wheels(*o.initial_guess);
    IdentifyReport rep = identify(log, w);
    if (rep.status.code != StatusCode::kBadInput) wheels_to_voltage(o.geometry.wheel_radius_m, &rep);
    return rep;
  }
  IdentifyReport rep;
  std::string why;
  if (!o.IsValid(&why)) return rep.status = Status::BadInput("identify: " + why), rep;
  const std::vector<std::string> names = parameter_names(o.model);
  const std::size_t n_fit =
      static_cast<std::size_t>(std::floor((1.0 - o.held_out_fraction) * static_cast<double>(log.size())));
  const std::size_t min_rows = std::max<std::size_t>(names.size(), 2 * o.filter_half_window + 2);
  Status s = validate_wheel_log(log, "log", min_rows);
  if (!s.ok()) return rep.status = s, rep;
  const bool hold_out = o.held_out_fraction > 0.0;  // 0: every row is fitted, no held-out fit
  if (n_fit < min_rows || (hold_out && log.size() - n_fit < 2))
    return rep.status = Status::BadInput("identify: " + std::to_string(log.size()) +
                                         " rows leave too few to fit and to hold out"),
           rep;
  const double b1 =
      o.initial_guess && o.model == DynamicsModel::kUnicycle ? o.initial_guess->unicycle.friction.b1_Nspm : 0.0;
  rep.equation_error = o.initial_guess ? *o.initial_guess : detail::equation_error_fit(log, n_fit, o, b1);
  rep.equation_error.model = o.model;
  if (o.model == DynamicsModel::kUnicycle) {  // geometry from the options, whatever the guess says
    rep.equation_error.unicycle.wheel_radius_m = o.geometry.wheel_radius_m;
    rep.equation_error.unicycle.half_track_m = 0.5 * o.geometry.track_width_m;
  }
  const std::vector<double> p0 = parameter_values(rep.equation_error);
  const double q = log.angle_resolution_rad;
  const double sigma = o.angle_noise_rad > 0.0 ? o.angle_noise_rad : q > 0.0 ? q / std::sqrt(12.0) : 1e-3;

  std::vector<double> p = p0, stds(p0.size(), std::numeric_limits<double>::infinity()), white = stds;
  if (o.output_error) {
    IdentifyOptions shooting = o;
    if (!(o.segment_length_s > 0.0)) shooting.segment_length_s = automatic_segment_length_s(log, n_fit, sigma);
    const detail::OutputErrorResult oe = detail::output_error_fit(log, n_fit, shooting, p0, sigma);
    p = oe.p;
    rep.solver = oe.summary;
    rep.solver.segment_length_s = shooting.segment_length_s;
    rep.residual_sigma_rad = std::sqrt(oe.residual_variance) * sigma;
    if (oe.covariance_ok)
      for (std::size_t i = 0; i < p.size(); ++i) {
        stds[i] = std::sqrt(std::max(0.0, oe.covariance[i][i]));
        white[i] = std::sqrt(std::max(0.0, oe.covariance_white[i][i]));
      }
    if (o.model == DynamicsModel::kUnicycle) stds[6] = white[6] = std::numeric_limits<double>::infinity();  // b1 held
  } else {
    rep.solver.termination = "EQUATION_ERROR_ONLY";
    rep.solver.converged = true;
  }
  rep.estimate = detail::to_dynamics(o.model, p, o.geometry);
  for (std::size_t i = 0; i < p.size(); ++i)
    rep.parameters.push_back(
        {names[i], p[i], stds[i], white[i], p0[i], stds[i] <= o.identifiable_rel_std * std::abs(p[i])});
  if (hold_out && rep.estimate.IsValid(&why)) rep.held_out = held_out_fit(log, n_fit, rep.estimate, o);
  if (!rep.solver.converged)
    rep.status =
        Status::NotConverged("identify: the output-error fit stopped with " + rep.solver.termination + " after " +
                             std::to_string(rep.solver.iterations) + " iterations; the estimate is its last iterate");
  return rep;
}

}  // namespace huygens
