// comparison.md and comparison.csv of `huygens compare`: one row per controller, the same quantities
// (docs/tracking.md defines them), in mm / deg / s in the Markdown table and in SI units at full
// precision in the CSV file. A value that is not finite (never settled, never completed) is "—" in the
// table and "nan" in the CSV file.
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "figures/plot_tracking.hpp"
#include "huygens/model/format_number.hpp"

namespace huygens {
namespace {

/// One column: its Markdown header, its CSV name, the value in SI units and the factor to the table's unit.
struct Column {
  const char* header;
  const char* csv_name;
  double (*value)(const TrackingMetrics&);
  double table_scale;
  int table_decimals;  ///< fixed decimals in comparison.md
};

const Column kColumns[] = {
    {"RMS lateral [mm]", "rms_lateral_m", [](const TrackingMetrics& m) { return m.rms_lateral_m; }, kMm, 2},
    {"max lateral [mm]", "max_lateral_m", [](const TrackingMetrics& m) { return m.max_lateral_m; }, kMm, 2},
    {"max heading [deg]", "max_heading_rad", [](const TrackingMetrics& m) { return m.max_heading_rad; }, kDeg, 2},
    {"settling time [s]", "settling_time_s", [](const TrackingMetrics& m) { return m.settling_time_s; }, 1.0, 2},
    {"completion time [s]", "completion_time_s", [](const TrackingMetrics& m) { return m.completion_time_s; }, 1.0, 2},
    {"final lateral [mm]", "final_lateral_m", [](const TrackingMetrics& m) { return m.final_errors.e_y_m; }, kMm, 2},
    {"final distance [mm]", "final_distance_m", [](const TrackingMetrics& m) { return m.final_position_error_m; }, kMm,
     2},
};

/// The drive input's unit: V for the voltage model, N m otherwise.
const char* input_unit(const SimulationOptions& o) {
  return model_of(o.plant.dynamics) == DynamicsModel::kVoltage ? "V" : "N m";
}

bool dynamic(const SimulationOptions& o) { return o.plant.model == PlantModel::kDynamics; }

/// The plant's line above the table: the model, its source and every imperfection (only for the dynamic plant).
std::string plant_text(const TrackSetup& setup) {
  const SimulationOptions& o = setup.scenario.tracking.simulation;
  const auto g = [](double x) { return format_number(x, 4); };
  if (!dynamic(o)) return "Plant: kinematic (ideal drives).";
  const PlantOptions p = loop_plant_options(o);
  const DrivePlant plant(p, setup.scenario.robot, setup.scenario.limits);
  const PlantImperfections& e = p.imperfections;
  std::ostringstream os;
  os << "Plant: dynamics, model " << to_string(model_of(p.dynamics)) << " from " << setup.scenario.tracking.plant_source
     << ", input limit " << g(plant.input_limit()) << " " << input_unit(o) << "; servo " << g(p.servo.rate_hz)
     << " Hz, kp " << g(plant.kp(0)) << " / " << g(plant.kp(1)) << ", ki " << g(plant.ki(0)) << " / " << g(plant.ki(1))
     << ". Imperfections: radius error " << g(100.0 * e.radius_error_left) << " % left, "
     << g(100.0 * e.radius_error_right) << " % right; track width error " << g(100.0 * e.track_width_error)
     << " %; latency " << g(1000.0 * e.latency_s) << " ms; traction mu "
     << (std::isfinite(e.traction_mu) ? g(e.traction_mu) : std::string("none")) << "; input noise "
     << g(e.input_noise_std) << " " << input_unit(o) << " (seed " << e.seed << "); encoder noise "
     << g(o.encoder.noise_std_rad) << " rad (seed " << o.encoder.seed << ").";
  return os.str();
}

}  // namespace

std::string comparison_markdown(const TrackSetup& setup, const std::vector<ControllerRun>& runs) {
  const TrackingSettings& t = setup.scenario.tracking;
  const Pose2& offset = t.simulation.start_offset;
  std::ostringstream md;
  const Limits& r = t.reference_limits;
  const auto g = [](double x) { return format_number(x, 4); };
  md << "# huygens compare: " << std::filesystem::path(setup.scenario_file).filename().string() << "\n\n"
     << "Reference: " << g(setup.reference->path().length_m()) << " m in " << g(setup.reference->duration())
     << " s under v " << g(r.v_max_mps) << " m/s, a " << g(r.a_max_mps2) << " m/s², ω " << g(r.omega_max_radps)
     << " rad/s, α " << g(r.alpha_max_radps2) << " rad/s²; sample time " << g(t.simulation.sample_time_s)
     << " s, encoders " << t.simulation.encoder.counts_per_rev << " counts/rev, start offset (" << g(kMm * offset.x_m)
     << " mm, " << g(kMm * offset.y_m) << " mm, " << g(kDeg * offset.theta_rad) << "°), estimator "
     << to_string(t.simulation.estimator) << ". Definitions: docs/tracking.md.\n\n";
  const bool servo = dynamic(t.simulation);
  if (servo) md << plant_text(setup) << "\n\n";
  md << "| controller | status |";
  for (const Column& c : kColumns) md << " " << c.header << " |";
  md << " clipped |";
  if (servo) md << " peak drive [" << input_unit(t.simulation) << "] | saturated [%] |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i <= std::size(kColumns) + (servo ? 2 : 0); ++i) md << "---:|";
  md << "\n";
  for (const ControllerRun& run : runs) {
    md << "| " << run.controller << " | " << run.status_name() << " |";
    for (const Column& c : kColumns)
      md << " " << value_text(c.table_decimals, c.table_scale * c.value(run.result.metrics)) << " |";
    md << " " << run.result.metrics.clipped_commands << " |";
    if (servo)
      md << " " << value_text(2, run.result.servo.peak_input) << " | "
         << value_text(1, 100.0 * run.result.servo.saturated_fraction()) << " |";
    md << "\n";
  }
  const char* gap = "\n";  // a blank line before the list of messages
  for (const ControllerRun& run : runs) {
    if (run.message().empty()) continue;
    md << gap << "- " << run.message() << "\n";
    gap = "";
  }
  return md.str();
}

std::string comparison_csv(const std::vector<ControllerRun>& runs, bool servo) {
  std::string csv = "controller,status";
  for (const Column& c : kColumns) csv += std::string(",") + c.csv_name;
  csv += servo ? ",clipped_commands,peak_drive_input,saturated_fraction\n" : ",clipped_commands\n";
  for (const ControllerRun& run : runs) {
    csv += run.controller + "," + run.status_name();
    for (const Column& c : kColumns) csv += "," + format_csv_number(c.value(run.result.metrics));
    csv += "," + std::to_string(run.result.metrics.clipped_commands);
    if (servo)
      csv += "," + format_csv_number(run.result.servo.peak_input) + "," +
             format_csv_number(run.result.servo.saturated_fraction());
    csv += "\n";
  }
  return csv;
}

}  // namespace huygens
