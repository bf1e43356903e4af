// The files of `huygens fleet`: robot_<id>.csv, coordination.csv and summary.json (docs/cli.md).
#include <string>

#include "huygens/model/csv.hpp"
#include "huygens/scenario/schema_keys.hpp"
#include "run/fleet_run.hpp"

namespace huygens {
namespace {

using Field = double (*)(const FleetSample&);

struct Column {
  const char* name;
  Field field;
};

const Column kRobotColumns[] = {
    {"t", [](const FleetSample& s) { return s.t_s; }},
    {"x", [](const FleetSample& s) { return s.truth.x_m; }},
    {"y", [](const FleetSample& s) { return s.truth.y_m; }},
    {"theta", [](const FleetSample& s) { return s.truth.theta_rad; }},
    {"x_ref", [](const FleetSample& s) { return s.x_d_m; }},
    {"y_ref", [](const FleetSample& s) { return s.y_d_m; }},
    {"theta_ref", [](const FleetSample& s) { return s.theta_d_rad; }},
    {"e_x", [](const FleetSample& s) { return s.e_x_m; }},
    {"e_y", [](const FleetSample& s) { return s.e_y_m; }},
    {"e_theta", [](const FleetSample& s) { return s.e_theta_rad; }},
    {"v", [](const FleetSample& s) { return s.v_mps; }},
    {"omega", [](const FleetSample& s) { return s.omega_radps; }},
    {"w_left", [](const FleetSample& s) { return s.w_left_radps; }},
    {"w_right", [](const FleetSample& s) { return s.w_right_radps; }},
    {"tau_left", [](const FleetSample& s) { return s.tau_left_Nm; }},
    {"tau_right", [](const FleetSample& s) { return s.tau_right_Nm; }},
    {"v_cmd", [](const FleetSample& s) { return s.v_cmd_mps; }},
    {"omega_cmd", [](const FleetSample& s) { return s.omega_cmd_radps; }},
    {"s", [](const FleetSample& s) { return s.s; }},
    {"s_dot", [](const FleetSample& s) { return s.s_dot; }},
    {"xi", [](const FleetSample& s) { return s.xi; }},
    {"theta_hat", [](const FleetSample& s) { return s.theta_hat; }},
    {"v_L_hat", [](const FleetSample& s) { return s.v_L_hat_mps; }},
    {"d", [](const FleetSample& s) { return s.d; }},
};

std::string edge_name(const FleetEdgeMetrics& e) { return std::to_string(e.i + 1) + "-" + std::to_string(e.j + 1); }

}  // namespace

std::string fleet_robot_csv(const FleetResult& result, int i) {
  CsvTable table;
  for (const Column& c : kRobotColumns) {
    std::vector<double> values;
    values.reserve(result.samples[i].size());
    for (const FleetSample& s : result.samples[i]) values.push_back(c.field(s));
    table.add_column(c.name, std::move(values));
  }
  return write_csv_string(table);
}

std::string fleet_coordination_csv(const FleetOptions& options, const FleetResult& result) {
  CsvTable table;
  std::vector<double> t;
  for (const FleetSample& s : result.samples[0]) t.push_back(s.t_s);
  table.add_column("t", t);
  for (std::size_t e = 0; e < options.edges.size(); ++e) {
    const std::string a = std::to_string(options.edges[e].first + 1), b = std::to_string(options.edges[e].second + 1);
    std::vector<double> ds, dd;
    for (std::size_t k = 0; k < result.edge_s_diff.size(); ++k) {
      ds.push_back(result.edge_s_diff[k][e]);
      dd.push_back(result.edge_d_diff[k][e]);
    }
    table.add_column("s_" + a + "-s_" + b, ds);
    table.add_column("d_" + a + "-d_" + b, dd);
  }
  return write_csv_string(table);
}

summary::Json fleet_summary(const std::string& scenario_file, const FleetOptions& o, const FleetResult& r) {
  using summary::number;
  summary::Json j;
  j["scenario"] = scenario_file;
  j["status"] = r.diverged ? "diverged" : "ok";
  j["diverged"] = r.diverged;
  j["message"] = r.status.message;
  j["end_time_s"] = number(r.end_time_s);
  j["metrics_from_s"] = number(o.metrics_from_s);
  summary::Json robots = summary::Json::array();
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const FleetRobotMetrics& m = r.robots[i];
    summary::Json x;
    x["id"] = i + 1;
    x["final_position_error_m"] = number(m.final_position_error_m);
    x["final_heading_error_rad"] = number(m.final_heading_error_rad);
    x["rms_position_error_m"] = number(m.rms_position_error_m);
    x["rms_heading_error_rad"] = number(m.rms_heading_error_rad);
    x["final_theta_hat"] = number(m.final_theta_hat);
    x["max_abs_tau_Nm"] = number(m.max_abs_tau_Nm);
    x["max_abs_v_cmd_mps"] = number(m.max_abs_v_cmd_mps);
    x["max_abs_omega_cmd_radps"] = number(m.max_abs_omega_cmd_radps);
    x["clamped_samples"] = m.clamped_samples;
    robots.push_back(x);
  }
  j["robots"] = robots;
  summary::Json edges = summary::Json::array();
  for (const FleetEdgeMetrics& e : r.edges) {
    summary::Json x;
    x["edge"] = edge_name(e);
    x["final_error"] = number(e.final_error);
    x["rms_error"] = number(e.rms_error);
    x["max_abs_error"] = number(e.max_abs_error);
    edges.push_back(x);
  }
  j["coordination"] = edges;
  j["messages_lost"] = r.messages_lost;
  summary::Json used;
  used["robots"] = o.robots.size();
  used["edges"] = o.edges.size();
  used["duration_s"] = number(o.duration_s);
  used["sample_time_s"] = number(o.sample_time_s);
  used["limits"] = summary::limits_json(o.limits);
  used["torque_limit_Nm"] = number(o.plant.torque_limit_Nm);
  const auto block = [](const SchemaValues& values) {  // the scenario's field table, named key_unit
    summary::Json out = summary::Json::object();
    for (const auto& [name, value] : values) out[name] = number(value);
    return out;
  };
  used["gains"] = block(fleet_gains_values(o));
  used["leader"] = {{"theta", number(o.leader.theta)},
                    {"w_constant", number(o.leader.w0)},
                    {"w_amplitude", number(o.leader.w_amplitude)},
                    {"w_frequency_radps", number(o.leader.w_frequency_radps)},
                    {"estimate", !o.leader.followers_know_theta},
                    {"theta_hat0", number(o.leader.theta_hat0)}};
  used["position_noise_std_m"] = number(o.position_noise_std_m);
  used["friction"] = block(fleet_friction_values(o));
  used["delay_s"] = number(o.channel.delay_s);
  used["packet_loss"] = number(o.channel.packet_loss);
  used["predict_neighbours"] = o.predict_neighbours;
  for (const auto& [name, value] : fleet_divergence_values(o)) used[name] = number(value);
  j["values_used"] = used;
  return j;
}

}  // namespace huygens
