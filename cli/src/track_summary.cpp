// summary.json of `huygens track` (and of each run of `huygens compare`); docs/cli.md lists every key.
#include "controllers.hpp"
#include "summary_json.hpp"
#include "track_run.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

Json errors_json(const TrackingErrors& e) {
  return {{"e_x_m", number(e.e_x_m)}, {"e_y_m", number(e.e_y_m)}, {"e_theta_rad", number(e.e_theta_rad)}};
}

Json used_json(const TrackSetup& setup, const std::string& controller) {
  const TrackingSettings& t = setup.scenario.tracking;
  const EncoderOptions& e = t.simulation.encoder;
  Json gains = Json::object();
  for (const auto& [key, value] : controller_gains(controller, t)) gains[key] = number(value);
  return {
      {"scenario", setup.scenario_file},
      {"limits", summary::limits_json(setup.scenario.limits)},
      {"reference_limits", summary::limits_json(t.reference_limits)},
      {"sample_time_s", number(t.simulation.sample_time_s)},
      {"settle_time_s", number(t.simulation.settle_time_s)},
      {"encoder", {{"counts_per_rev", e.counts_per_rev}, {"noise_std_rad", number(e.noise_std_rad)}, {"seed", e.seed}}},
      {"start_offset", summary::pose_json(t.simulation.start_offset)},
      {"gains", gains}};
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
  json["reference_duration_s"] = number(setup.reference->duration());
  json["reference_length_m"] = number(setup.reference->path().length());
  json["simulated_s"] = number(samples.empty() ? 0.0 : samples.back().t_s);
  json["rows"] = samples.size();
  json["used"] = used_json(setup, run.controller);
  return summary::dump(json);
}

}  // namespace huygens
