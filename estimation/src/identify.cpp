// identify(): the equation-error guess, the output-error fit, uncertainty and the held-out fit (identify.hpp).
#include "huygens/estimation/identify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <variant>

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

/// The held-out simulation of identify.hpp, step 4, with the fit's integration (integrate_interval).
template <typename Model>
HeldOutFit held_out_fit(const WheelLog& log, std::size_t n_fit, const Model& estimate, const IdentifyOptions& o) {
  HeldOutFit h;
  const WheelLog v = slice(log, n_fit, log.size());
  std::vector<double> al, ar;
  detail::differentiate(v.t_s, v.phi_left_rad, o.filter_half_window, &h.speed_measured_left, &al);
  detail::differentiate(v.t_s, v.phi_right_rad, o.filter_half_window, &h.speed_measured_right, &ar);
  const double half_q = 0.5 * log.angle_resolution_rad;
  const std::vector<double> p = param_table<Model>().values(estimate);
  const detail::IntervalModel m = detail::IntervalModel::of(o);
  std::vector<PlantState> x{
      {v.phi_left_rad[0] + half_q, v.phi_right_rad[0] + half_q, h.speed_measured_left[0], h.speed_measured_right[0]}};
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    PlantState next = x.back();
    detail::integrate_interval<Model>(p.data(), next.data(), v, k, m);
    for (double e : next)
      if (!std::isfinite(e)) return h;
    x.push_back(next);
  }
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
  if (initial_guess) {
    if (model_of(*initial_guess) != model) return bad("initial guess model", 0, "differs from the model to identify");
    std::string why;
    if (!is_valid(*initial_guess, &why)) {
      if (error) *error = "initial guess: " + why;
      return false;
    }
  }
  return true;
}

const char* to_string(InputHold hold) { return hold == InputHold::kZeroOrder ? "zoh" : "foh"; }

bool parse_input_hold(const std::string& text, InputHold* out) {
  if (text != "zoh" && text != "foh") return false;
  *out = text == "zoh" ? InputHold::kZeroOrder : InputHold::kFirstOrder;
  return true;
}

const char* to_string(IdentifyTermination termination) {
  switch (termination) {
    case IdentifyTermination::kConverged:
      return "converged";
    case IdentifyTermination::kEquationErrorOnly:
      return "equation_error_only";
    case IdentifyTermination::kNoConvergence:
      return "no_convergence";
    case IdentifyTermination::kDeadline:
      return "deadline";
    case IdentifyTermination::kFailedEvaluation:
      return "failed_evaluation";
    case IdentifyTermination::kRefused:
      return "refused";
  }
  return "";
}

namespace {

/// The report's entries of a model's parameters (table order), std infinity until the covariance says otherwise.
template <typename Model>
std::vector<ParameterEstimate> estimates(const std::vector<double>& p, const std::vector<double>& p0) {
  std::vector<ParameterEstimate> out;
  const std::vector<ParamField<Model>>& fields = param_table<Model>().params;
  const double none = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < fields.size(); ++i)
    out.push_back({fields[i].name, fields[i].key, fields[i].unit, p[i], none, none, p0[i], false, fields[i].held});
  return out;
}

/// What the status says when the result is not the converged estimate.
Status outcome_status(const IdentifyReport& rep) {
  const SolverSummary& s = rep.solver;
  const std::string after = " after " + std::to_string(s.iterations) + " iterations";
  switch (s.termination) {
    case IdentifyTermination::kConverged:
    case IdentifyTermination::kEquationErrorOnly:
      return Status::Ok();
    case IdentifyTermination::kNoConvergence:
      return Status::NotConverged("identify: the output-error fit stopped with " + s.detail + after +
                                  "; the estimate is its last iterate");
    case IdentifyTermination::kFailedEvaluation:
      if (s.iterations == 0)
        return Status::NotConverged("identify: refused: the model could not be evaluated at the initial guess (" +
                                    s.detail + ": non-finite simulation); no estimate, no std");
      return Status::NotConverged("identify: the output-error fit failed (" + s.detail + ")" + after +
                                  "; the estimate is its initial guess, without std");
    case IdentifyTermination::kRefused:
      return Status::NotConverged("identify: refused (" + std::string(to_string(rep.refusal)) + ")");
    case IdentifyTermination::kDeadline:
      break;
  }
  if (rep.parameters.empty())
    return Status::NotConverged("identify: the deadline expired during the equation-error guess; nothing estimated");
  std::string what;
  if (s.detail == "DEADLINE")
    what = "before the output-error fit; the estimate is the initial guess";
  else if (s.detail == "EQUATION_ERROR_ONLY")
    what = "after the equation-error estimate";
  else if (s.detail == "CONVERGENCE")
    what = "after the output-error fit converged" + after + "; the estimate is its result";
  else
    what = "during the output-error fit (Ceres: " + s.detail + after + "); the estimate is its last iterate";
  if (!s.covariance_computed) what += ", without std";
  if (rep.held_out.t_s.empty()) what += ", without the held-out fit";
  return Status::NotConverged("identify: the deadline expired " + what);
}

/// The checks after a fit (identify_checks.hpp, "physical" and "held out"): sets rep->refusal and a
/// kNotConverged status naming the first that fails.
template <typename Model>
void refuse_estimate(const ParamTable<Model>& table, const std::vector<double>& p, const HeldOutFit& h,
                     IdentifyReport* rep) {
  std::ostringstream m;
  m.precision(4);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParamField<Model>& f = table.params[i];
    const bool floored = f.bound == ParamBound::kPositive && p[i] <= kFloorMargin * kPositiveFloor;
    if (std::isfinite(p[i]) && !floored) continue;
    rep->refusal = IdentifyRefusal::kNonPhysical;
    m << "identify: refused: " << f.key << " = " << p[i] << " " << f.unit
      << (floored ? " is at its fit floor (not positive): the log does not support the model" : " is not finite");
    rep->status = Status::NotConverged(m.str());
    return;
  }
  if (h.t_s.empty()) return;
  const double worst = std::max(h.nrmse_speed_left, h.nrmse_speed_right);
  if (worst <= kMaxHeldOutSpeedNrmse) return;  // NaN-safe: a NaN NRMSE fails too
  rep->refusal = IdentifyRefusal::kHeldOutMisfit;
  m << "identify: refused: held-out speed NRMSE " << h.nrmse_speed_left << " / " << h.nrmse_speed_right
    << " (left / right) above " << kMaxHeldOutSpeedNrmse << ": the model does not predict the held-out log";
  rep->status = Status::NotConverged(m.str());
}

/// identify() of a model the output-error fit integrates (wheels, unicycle).
template <typename Model>
IdentifyReport identify_model(const WheelLog& log, const IdentifyOptions& o) {
  IdentifyReport rep;
  std::string why;
  if (!o.IsValid(&why)) return rep.status = Status::BadInput("identify: " + why), rep;
  const ParamTable<Model>& table = param_table<Model>();
  const std::size_t n_fit =
      static_cast<std::size_t>(std::floor((1.0 - o.held_out_fraction) * static_cast<double>(log.size())));
  const std::size_t min_rows = std::max<std::size_t>(table.params.size(), 2 * o.filter_half_window + 2);
  Status s = validate_wheel_log(log, "log", min_rows);
  if (!s.ok()) return rep.status = s, rep;
  const bool hold_out = o.held_out_fraction > 0.0;  // 0: every row is fitted, no held-out fit
  if (n_fit < min_rows || (hold_out && log.size() - n_fit < 2))
    return rep.status = Status::BadInput("identify: " + std::to_string(log.size()) +
                                         " rows leave too few to fit and to hold out"),
           rep;
  Model none;
  none.use_geometry(o.geometry);
  rep.estimate = rep.equation_error = none;                 // nothing estimated yet
  rep.solver.termination = IdentifyTermination::kDeadline;  // until a step completes
  rep.solver.detail = "DEADLINE";
  rep.solver.hit_deadline = true;
  rep.input_hold = o.input_hold;
  detail::WheelDerivatives derivatives;
  const bool derivatives_done = detail::wheel_derivatives(log, n_fit, o.filter_half_window, o.deadline, &derivatives);
  // The held parameters keep the guess's values (the model's defaults without one: the unicycle's b1 = 0).
  const Model given = o.initial_guess ? std::get<Model>(*o.initial_guess) : Model{};
  if (!o.initial_guess && !derivatives_done) return rep.status = outcome_status(rep), rep;
  const double q = log.angle_resolution_rad;
  const double sigma = o.angle_noise_rad > 0.0 ? o.angle_noise_rad
                       : q > 0.0               ? q / std::sqrt(12.0)
                                               : kUnknownAngleNoise_rad;
  std::array<double, 2> inertias{};  // the sign check's per-wheel regression (identify_checks.hpp)
  if (derivatives_done) {
    inertias = detail::per_wheel_inertias(log, n_fit, derivatives, o);
    rep.checks.left.inertia_unclamped = inertias[0], rep.checks.right.inertia_unclamped = inertias[1];
    const std::array<detail::InputShift, 2> shifts = detail::input_shifts(log, n_fit, derivatives, o);
    for (int side = 0; side < 2; ++side) {
      WheelExcitation& e = side ? rep.checks.right : rep.checks.left;
      e.input_shift_samples = shifts[side].shift_samples, e.input_shift_std_samples = shifts[side].std_samples;
      rep.checks.inter_sample_mismatch =
          rep.checks.inter_sample_mismatch ||
          (std::abs(e.input_shift_samples) > kInputShiftFlagSamples &&
           std::abs(e.input_shift_samples) > kInputShiftSigmas * e.input_shift_std_samples);
    }
    detail::measure_excitation(log, n_fit, derivatives, sigma, o.filter_half_window, &rep.checks);
    if (Status e = detail::excitation_status(rep.checks, &rep.refusal); !e.ok() && o.check_excitation)
      return rep.status = e, rep;
    rep.refusal = IdentifyRefusal::kNone;
  }
  Model guess = o.initial_guess ? given : detail::equation_error_fit(log, n_fit, derivatives, o, given);
  guess.use_geometry(o.geometry);  // geometry from the options, whatever the guess says
  rep.equation_error = guess;
  const std::vector<double> p0 = table.values(guess);

  std::vector<double> p = p0;
  rep.parameters = estimates<Model>(p, p0);
  for (int side = 0; side < 2 && derivatives_done; ++side) {
    if (inertias[side] >= 0.0) continue;
    rep.estimate = guess;
    rep.solver.termination = IdentifyTermination::kRefused;
    rep.solver.detail = "REFUSED";
    rep.solver.hit_deadline = false;
    rep.refusal = IdentifyRefusal::kSignInverted;
    std::ostringstream m;
    m << "identify: refused: the " << (side ? "right" : "left")
      << " wheel's torque and acceleration have opposite signs (per-wheel equation-error inertia " << inertias[side]
      << " kg m^2 < 0): an encoder or a motor wired backwards?";
    return rep.status = Status::NotConverged(m.str()), rep;
  }
  bool failed_evaluation = false;
  if (o.output_error && derivatives_done) {
    IdentifyOptions shooting = o;
    if (!(o.segment_length_s > 0.0)) shooting.segment_length_s = automatic_segment_length_s(log, n_fit, sigma);
    const detail::OutputErrorResult oe = detail::output_error_fit<Model>(log, n_fit, derivatives, shooting, p0, sigma);
    p = oe.p;
    rep.solver = oe.summary;
    rep.solver.segment_length_s = shooting.segment_length_s;
    rep.residual_sigma_rad = std::sqrt(oe.residual_variance) * sigma;
    rep.parameters = estimates<Model>(p, p0);
    for (std::size_t i = 0; i < p.size() && oe.covariance_ok; ++i) {
      ParameterEstimate& e = rep.parameters[i];
      if (e.held) continue;  // not estimated: std infinity
      e.std = std::sqrt(std::max(0.0, oe.covariance[i][i]));
      e.std_white = std::sqrt(std::max(0.0, oe.covariance_white[i][i]));
    }
    failed_evaluation = oe.summary.termination == IdentifyTermination::kFailedEvaluation;
  } else if (!o.output_error) {
    rep.solver.termination = IdentifyTermination::kEquationErrorOnly;
    rep.solver.detail = "EQUATION_ERROR_ONLY";
    rep.solver.hit_deadline = false;
  }
  for (ParameterEstimate& e : rep.parameters) e.identifiable = e.std <= o.identifiable_rel_std * std::abs(e.value);
  const Model estimate = detail::to_model<Model>(p, o.geometry);
  rep.estimate = estimate;
  if (hold_out && estimate.IsValid(&why) && !failed_evaluation) {
    if (o.deadline.expired())
      rep.solver.hit_deadline = true;
    else
      rep.held_out = held_out_fit(log, n_fit, estimate, o);
  }
  if (rep.solver.hit_deadline) rep.solver.termination = IdentifyTermination::kDeadline;
  rep.status = outcome_status(rep);
  if (failed_evaluation) {
    rep.refusal = IdentifyRefusal::kFailedEvaluation;
  } else if (rep.status.ok()) {
    refuse_estimate(table, p, rep.held_out, &rep);
  }
  return rep;
}

/// The voltage model, fitted as the wheels model per wheel angle (voltage_dynamics.hpp: H = kA r, b = kV r, c = kS)
/// and reported back in kA, kV, kS.
IdentifyReport identify_voltage(const WheelLog& log, const IdentifyOptions& o) {
  IdentifyOptions w = o;
  w.model = DynamicsModel::kWheels;
  if (o.initial_guess) {
    if (const VoltageDynamics* v = std::get_if<VoltageDynamics>(&*o.initial_guess)) w.initial_guess = v->as_wheels();
  }
  IdentifyReport rep = identify_model<WheelDynamics>(log, w);
  if (rep.status.code == StatusCode::kBadInput) return rep;
  const double r = o.geometry.wheel_radius_m;
  rep.estimate = VoltageDynamics::from_wheels(std::get<WheelDynamics>(rep.estimate), r);
  rep.equation_error = VoltageDynamics::from_wheels(std::get<WheelDynamics>(rep.equation_error), r);
  // The map is linear and diagonal in table order, so each parameter's scale is its image of the all-ones wheels.
  WheelDynamics ones;
  param_table(ones).assign(std::vector<double>(param_table(ones).params.size(), 1.0), &ones);
  const VoltageDynamics scales = VoltageDynamics::from_wheels(ones, r);
  const std::vector<ParamField<VoltageDynamics>>& fields = param_table(scales).params;
  for (std::size_t i = 0; i < rep.parameters.size(); ++i) {
    ParameterEstimate& p = rep.parameters[i];
    const double scale = fields[i].get(scales);
    p.name = fields[i].name, p.key = fields[i].key, p.unit = fields[i].unit;
    p.value *= scale, p.std *= scale, p.std_white *= scale, p.initial *= scale;
  }
  std::string why;  // kV = b / r > 0 where the wheels model allows b = 0 (identify_checks.hpp, "physical")
  if (rep.status.ok() && !std::get<VoltageDynamics>(rep.estimate).IsValid(&why)) {
    rep.refusal = IdentifyRefusal::kNonPhysical;
    rep.status = Status::NotConverged("identify: refused: the estimate is not a valid voltage model: " + why);
  }
  return rep;
}

IdentifyReport identify_as(const WheelDynamics&, const WheelLog& log, const IdentifyOptions& o) {
  return identify_model<WheelDynamics>(log, o);
}
IdentifyReport identify_as(const UnicycleDynamics&, const WheelLog& log, const IdentifyOptions& o) {
  return identify_model<UnicycleDynamics>(log, o);
}
IdentifyReport identify_as(const VoltageDynamics&, const WheelLog& log, const IdentifyOptions& o) {
  return identify_voltage(log, o);
}

}  // namespace

IdentifyReport identify(const WheelLog& log, const IdentifyOptions& o) {
  return std::visit([&](const auto& model) { return identify_as(model, log, o); }, make_dynamics(o.model));
}

}  // namespace huygens
