// report.json and robot.yaml of `huygens identify` (docs/cli.md). Parameters are keyed by their robot.yaml names
// (the model's ParamTable, carried by each ParameterEstimate), so the report, the file and docs/scenario.md spell
// each one the same way.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <variant>

#include "report/summary_json.hpp"
#include "run/identify_run.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

Json parameters_json(const IdentifyReport& report) {
  Json parameters = Json::object();
  for (const ParameterEstimate& p : report.parameters) {
    const double relative = p.value != 0.0 ? p.std / std::abs(p.value) : std::numeric_limits<double>::infinity();
    parameters[p.key] = {{"name", p.name},
                         {"unit", p.unit},
                         {"estimate", number(p.value)},
                         {"std", number(p.std)},
                         {"std_white", number(p.std_white)},
                         {"relative_std", number(relative)},
                         {"identifiable", p.identifiable},
                         {"equation_error", number(p.initial)}};
  }
  return parameters;
}

Json wheel_checks_json(const WheelExcitation& e) {
  return {{"forward_rows", number(e.forward_rows)},
          {"backward_rows", number(e.backward_rows)},
          {"forward_fraction", number(e.forward_fraction)},
          {"backward_fraction", number(e.backward_fraction)},
          {"speed_spread", number(e.speed_spread)},
          {"acceleration_snr", number(e.acceleration_snr)},
          {"acceleration_z", number(e.acceleration_z)},
          {"inertia_unclamped", number(e.inertia_unclamped)},
          {"input_shift_samples", number(e.input_shift_samples)},
          {"input_shift_std_samples", number(e.input_shift_std_samples)}};
}

Json held_out_json(const IdentifyRun& run) {
  const HeldOutFit& h = run.report.held_out;
  Json j = {{"fraction", run.options.held_out_fraction}, {"rows", h.t_s.size()}};
  j["t_start_s"] = number(h.t_s.empty() ? NAN : h.t_s.front());
  j["t_end_s"] = number(h.t_s.empty() ? NAN : h.t_s.back());
  j["nrmse_angle_left"] = number(h.nrmse_angle_left);
  j["nrmse_angle_right"] = number(h.nrmse_angle_right);
  j["nrmse_speed_left"] = number(h.nrmse_speed_left);
  j["nrmse_speed_right"] = number(h.nrmse_speed_right);
  return j;
}

Json solver_json(const SolverSummary& s) {
  Json j = {{"iterations", s.iterations},          {"time_s", number(s.time_s)},     {"termination", s.detail},
            {"outcome", to_string(s.termination)}, {"hit_deadline", s.hit_deadline}, {"converged", s.converged()}};
  j["initial_cost"] = number(s.initial_cost);
  j["final_cost"] = number(s.final_cost);
  j["segments"] = s.num_segments;
  j["segment_length_s"] = number(s.segment_length_s);  // the one used (automatic when the option is 0)
  j["covariance_rank_deficient"] = s.covariance_rank_deficient;
  j["covariance_computed"] = s.covariance_computed;
  return j;
}

Json used_json(const IdentifyRun& run) {
  const IdentifyOptions& o = run.options;
  Json j = {{"log", run.command.log_csv}, {"robot", run.command.robot}, {"model", to_string(o.model)}};
  j["wheel_radius_m"] = o.geometry.wheel_radius_m;
  j["track_width_m"] = o.geometry.track_width_m;
  j["counts_per_rev"] = run.command.counts_per_rev;
  j["motor_constant_Nm_per_A"] = run.command.motor_constant_Nm_per_A;
  j["angle_resolution_rad"] = run.log.angle_resolution_rad;
  j["coulomb_width_radps"] = o.coulomb_width_radps;
  j["substeps"] = o.substeps;
  j["segment_length_s"] = o.segment_length_s;
  j["continuity_weight"] = o.continuity_weight;
  j["filter_half_window"] = o.filter_half_window;
  j["max_iterations"] = o.max_iterations;
  j["time_budget_s"] = run.command.time_budget_s;
  j["input_hold"] = to_string(o.input_hold);
  if (run.lattice_searched) {
    j["angle_lattice"] = {{"found", run.lattice.found},
                          {"counts_per_rev", number(run.lattice.counts_per_rev)},
                          {"steps", run.lattice.steps},
                          {"worst_residual_counts", number(run.lattice.worst_residual_counts)}};
  }
  if (std::filesystem::is_directory(run.command.log_csv)) {
    j["joint_states"] = run.command.joint_states;
    j["time_source"] = run.command.receive_time ? "receive_time" : "header_stamp";
  }
  j["identifiable_rel_std"] = o.identifiable_rel_std;
  return j;
}

}  // namespace

summary::Json identify_checks_json(const IdentifyReport& r) {
  const IdentifyChecks& c = r.checks;
  Json j = {{"refusal", to_string(r.refusal)}, {"input_hold", to_string(r.input_hold)}};
  j["excitation_measured"] = c.excitation_measured;
  j["speed_threshold_radps"] = number(c.speed_threshold_radps);
  j["acceleration_noise_radps2"] = number(c.acceleration_noise_radps2);
  j["inter_sample_mismatch"] = c.inter_sample_mismatch;
  j["left"] = wheel_checks_json(c.left);
  j["right"] = wheel_checks_json(c.right);
  j["thresholds"] = {{"motion_counts", kMotionCounts},
                     {"min_direction_rows", kMinDirectionRows},
                     {"min_speed_spread", kMinSpeedSpread},
                     {"min_acceleration_z", kMinAccelerationZ},
                     {"max_held_out_speed_nrmse", kMaxHeldOutSpeedNrmse}};
  return j;
}

std::string not_identifiable_keys(const IdentifyReport& report) {
  std::string keys;
  for (const ParameterEstimate& p : report.parameters)
    if (!p.identifiable) keys += (keys.empty() ? "" : ", ") + p.key;
  return keys;
}

std::string identify_report_json(const IdentifyRun& run) {
  const IdentifyReport& r = run.report;
  Json j = {{"status", r.status.ok() ? "converged" : "not_converged"}, {"message", r.status.message}};
  j["model"] = to_string(model_of(r.estimate));
  j["log"] = {{"rows", run.log.size()}, {"duration_s", number(run.log.t_s.back() - run.log.t_s.front())}};
  j["parameters"] = parameters_json(r);
  Json flagged = Json::array();
  for (const ParameterEstimate& p : r.parameters)
    if (!p.identifiable) flagged.push_back(p.key);
  j["not_identifiable"] = flagged;
  j["residual_sigma_rad"] = number(r.residual_sigma_rad);
  j["held_out"] = held_out_json(run);
  j["checks"] = identify_checks_json(r);
  j["solver"] = solver_json(r.solver);
  j["used"] = used_json(run);
  return summary::dump(j);
}

std::string identified_robot_yaml(const IdentifyRun& run) {
  RobotSpec robot = run.robot;
  RobotDynamics estimate = run.report.estimate;
  if (run.robot.dynamics) {  // the input limit is not identified: keep the input's, when it is in the same unit
    std::visit(
        [](const auto& given, auto& m) {
          const auto &from = param_table(given).input_limit, &to = param_table(m).input_limit;
          if (std::string(from.unit) == to.unit) m.*(to.member) = given.*(from.member);
        },
        *run.robot.dynamics, estimate);
  }
  robot.dynamics = estimate;
  const std::string flagged = not_identifiable_keys(run.report);
  return robot_yaml(robot, {"huygens identify " + run.command.log_csv + " --model " + to_string(model_of(estimate)) +
                                ": estimated dynamics (std and fit quality in report.json)",
                            flagged.empty() ? "every parameter is identifiable from this log (std <= 20 % of value)"
                                            : "not identifiable from this log (std > 20 % of value), written as "
                                              "estimated: " +
                                                  flagged});
}

}  // namespace huygens
