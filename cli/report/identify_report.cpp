// report.json and robot.yaml of `huygens identify` (docs/cli.md). Parameters are keyed by their robot.yaml names
// (scenario_robot.hpp's table), so the report, the file and docs/scenario.md spell each one the same way.
#include <algorithm>
#include <cmath>
#include <limits>

#include "run/identify_run.hpp"
#include "huygens/scenario/robot_keys.hpp"
#include "report/summary_json.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

const ParameterEstimate* find_parameter(const IdentifyReport& report, const std::string& name) {
  const auto it = std::find_if(report.parameters.begin(), report.parameters.end(),
                               [&](const ParameterEstimate& p) { return p.name == name; });
  return it == report.parameters.end() ? nullptr : &*it;
}

Json parameters_json(const IdentifyReport& report) {
  Json parameters = Json::object();
  for (const DynamicsKey& k : dynamics_keys(report.estimate.model)) {
    const ParameterEstimate* p = find_parameter(report, k.parameter);
    if (!p) continue;
    const double relative = p->value != 0.0 ? p->std / std::abs(p->value) : std::numeric_limits<double>::infinity();
    parameters[k.key] = {{"name", p->name},
                         {"unit", k.unit},
                         {"estimate", number(p->value)},
                         {"std", number(p->std)},
                         {"std_white", number(p->std_white)},
                         {"relative_std", number(relative)},
                         {"identifiable", p->identifiable},
                         {"equation_error", number(p->initial)}};
  }
  return parameters;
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
  Json j = {{"iterations", s.iterations},
            {"time_s", number(s.time_s)},
            {"termination", s.termination},
            {"converged", s.converged}};
  j["initial_cost"] = number(s.initial_cost);
  j["final_cost"] = number(s.final_cost);
  j["segments"] = s.num_segments;
  j["segment_length_s"] = number(s.segment_length_s);  // the one used (automatic when the option is 0)
  j["covariance_rank_deficient"] = s.covariance_rank_deficient;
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
  j["time_budget_s"] = o.time_budget_s;
  j["identifiable_rel_std"] = o.identifiable_rel_std;
  return j;
}

}  // namespace

std::string not_identifiable_keys(const IdentifyReport& report) {
  std::string keys;
  for (const DynamicsKey& k : dynamics_keys(report.estimate.model)) {
    const ParameterEstimate* p = find_parameter(report, k.parameter);
    if (p && !p->identifiable) keys += (keys.empty() ? "" : ", ") + std::string(k.key);
  }
  return keys;
}

std::string identify_report_json(const IdentifyRun& run) {
  const IdentifyReport& r = run.report;
  Json j = {{"status", r.status.ok() ? "converged" : "not_converged"}, {"message", r.status.message}};
  j["model"] = to_string(r.estimate.model);
  j["log"] = {{"rows", run.log.size()}, {"duration_s", number(run.log.t_s.back() - run.log.t_s.front())}};
  j["parameters"] = parameters_json(r);
  Json flagged = Json::array();
  for (const DynamicsKey& k : dynamics_keys(r.estimate.model)) {
    if (const ParameterEstimate* p = find_parameter(r, k.parameter); p && !p->identifiable) flagged.push_back(k.key);
  }
  j["not_identifiable"] = flagged;
  j["residual_sigma_rad"] = number(r.residual_sigma_rad);
  j["held_out"] = held_out_json(run);
  j["solver"] = solver_json(r.solver);
  j["used"] = used_json(run);
  return summary::dump(j);
}

std::string identified_robot_yaml(const IdentifyRun& run) {
  RobotSpec robot = run.robot;
  RobotDynamics estimate = run.report.estimate;
  if (run.robot.dynamics) {  // the torque limit is not identified: keep the input's
    estimate.wheels.torque_limit_Nm = estimate.unicycle.torque_limit_Nm = estimate.voltage.voltage_limit_V =
        run.robot.dynamics->torque_limit_Nm();
  }
  robot.dynamics = estimate;
  const std::string flagged = not_identifiable_keys(run.report);
  return robot_yaml(robot, {"huygens identify " + run.command.log_csv + " --model " + to_string(estimate.model) +
                                ": estimated dynamics (std and fit quality in report.json)",
                            flagged.empty() ? "every parameter is identifiable from this log (std <= 20 % of value)"
                                            : "not identifiable from this log (std > 20 % of value), written as "
                                              "estimated: " +
                                                  flagged});
}

}  // namespace huygens
