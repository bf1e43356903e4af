// summary.json of `huygens track` (and of each run of `huygens compare`); docs/cli.md lists every key.
#include "huygens/scenario/controller_names.hpp"
#include "report/summary_json.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

Json errors_json(const TrackingErrors& e) {
  return {{"e_x_m", number(e.e_x_m)}, {"e_y_m", number(e.e_y_m)}, {"e_theta_rad", number(e.e_theta_rad)}};
}

/// The plant used (docs/cli.md): the model, and for the dynamic plant its source, servo and imperfections.
Json plant_json(const TrackSetup& setup) {
  const SimulationOptions& o = setup.scenario.tracking.simulation;
  Json j = {{"model", to_string(o.plant.model)}};
  if (o.plant.model == PlantModel::kKinematic) return j;
  const PlantOptions p = loop_plant_options(o);
  const DrivePlant plant(p, setup.scenario.robot, setup.scenario.limits);
  const PlantImperfections& e = p.imperfections;
  j["dynamics_model"] = to_string(model_of(p.dynamics));
  j["source"] = setup.scenario.tracking.plant_source;
  j["input_limit"] = number(plant.input_limit());
  j["servo"] = {{"rate_hz", number(p.servo.rate_hz)},
                {"kp", {number(plant.kp(0)), number(plant.kp(1))}},
                {"ki", {number(plant.ki(0)), number(plant.ki(1))}}};
  j["imperfections"] = {
      {"radius_error", {{"left", number(e.radius_error_left)}, {"right", number(e.radius_error_right)}}},
      {"track_width_error", number(e.track_width_error)},
      {"latency_s", number(e.latency_s)},
      {"traction_mu", number(e.traction_mu)},
      {"input_noise_std", number(e.input_noise_std)},
      {"seed", e.seed}};
  return j;
}

Json used_json(const TrackSetup& setup, const std::string& controller) {
  const TrackingSettings& t = setup.scenario.tracking;
  const EncoderSpec& e = t.simulation.encoder;
  Json gains = Json::object();
  for (const auto& [key, value] : controller_gains(controller, t)) gains[key] = number(value);
  return {{"scenario", setup.scenario_file},
          {"limits", summary::limits_json(setup.scenario.limits)},
          {"reference_limits", summary::limits_json(t.reference_limits)},
          {"sample_time_s", number(t.simulation.sample_time_s)},
          {"settle_time_s", number(t.simulation.settle_time_s)},
          {"encoder",
           {{"counts_per_rev", static_cast<long long>(e.counts_per_rev)},
            {"noise_std_rad", number(e.noise_std_rad)},
            {"seed", e.seed}}},
          {"start_offset", summary::pose_json(t.simulation.start_offset)},
          {"gains", gains},
          {"estimator", to_string(t.simulation.estimator)},
          {"plant", plant_json(setup)}};
}

/// The synchronization run's own figures (docs/cli.md), and what it used beyond the common keys.
Json synchronization_json(const TrackSetup& setup, const WheelSimResult& wheels) {
  const WheelSimMetrics& m = wheels.metrics;
  const TrackingSettings& t = setup.scenario.tracking;
  Json law = nullptr;
  if (setup.scenario.time_law) {
    law = {{"coefficients", setup.scenario.time_law->coefficients},
           {"duration_s", number(setup.reference->duration())}};
  }
  return {
      {"epsilon0_rad", number(m.eps0_rad)},
      {"peak_torque_Nm", number(m.peak_torque_Nm)},
      {"e_settle_s", number(m.e_settle_s)},
      {"epsilon_settle_s", number(m.eps_settle_s)},
      {"settle_threshold_rad", number(WheelSimOptions{}.threshold_rad)},
      {"max_abs_e_after_2s_rad", number(m.max_abs_e_after_2s_rad)},
      {"max_abs_epsilon_rad", number(m.max_abs_eps_rad)},
      {"max_abs_epsilon_after_1s_rad", number(m.max_abs_eps_after_1s_rad)},
      {"max_velocity_error_radps", number(m.max_velocity_error_radps)},
      {"max_velocity_error_after_1s_radps", number(m.max_velocity_error_after_1s_radps)},
      {"clamped_torques", m.clamped_torques},
      {"beta_form", t.synchronization.beta_form == BetaForm::kCouplingWeighted ? "coupling_weighted" : "extraction"},
      {"coupling", coupling_form_name(wheels.coupling)},
      {"initial_wheel_error_rad",
       {{"left", number(t.initial_wheel_error_rad[0])}, {"right", number(t.initial_wheel_error_rad[1])}}},
      {"time_law", law}};
}

}  // namespace

std::string track_summary_json(const TrackSetup& setup, const ControllerRun& run) {
  const TrackingMetrics& m = run.result.metrics;
  const std::vector<TrackingSample>& samples = run.result.samples;
  Json json = {{"status", run.status_name()},
               {"message", run.message()},
               {"controller", run.controller},
               {"rms_lateral_error_m", number(m.rms_lateral_m)},
               {"max_lateral_error_m", number(m.max_lateral_m)},
               {"max_heading_error_rad", number(m.max_heading_rad)},
               {"settling_time_s", number(m.settling_time_s)},
               {"completion_time_s", number(m.completion_time_s)}};
  json["final_errors"] = errors_json(m.final_errors);
  json["final_distance_m"] = number(m.final_position_error_m);
  json["clipped_commands"] = m.clipped_commands;
  if (setup.scenario.tracking.simulation.plant.model == PlantModel::kDynamics) {
    const ServoStats& servo = run.result.servo;
    json["servo"] = {{"ticks", servo.ticks},
                     {"saturated_fraction", number(servo.saturated_fraction())},
                     {"peak_input", number(servo.peak_input)},
                     {"max_speed_error_radps", number(servo.max_speed_error_radps)}};
  }
  json["reference_duration_s"] = number(setup.reference_duration());
  json["reference_length_m"] = number(setup.built.path.length());
  json["simulated_s"] = number(samples.empty() ? 0.0 : samples.back().t_s);
  json["rows"] = samples.size();
  json["used"] = used_json(setup, run.controller);
  if (run.wheels) json["synchronization"] = synchronization_json(setup, *run.wheels);
  return summary::dump(json);
}

}  // namespace huygens
