// The figure of `huygens track`: on the left the path to scale (reference, true path, odometry estimate
// dashed, start and end poses), a zoom to scale near the start and the key numbers; on the right e_x and
// e_y, e_theta, v and omega against time, v and omega with the reference and their +-limits.
#include <filesystem>
#include <string>

#include "figures/plot_tracking.hpp"
#include "huygens/model/format_number.hpp"

namespace huygens {
namespace {

constexpr double kLimitHeadroom = 1.3;  // y range of the v and omega panels: +-limit times this

plot::Panel path_panel(const TrackSetup& setup, const ControllerRun& run, const plot::Cell& cell, bool zoom) {
  plot::Panel p = zoom ? start_zoom_panel(setup, cell) : reference_path_panel(setup, cell);
  const std::vector<TrackingSample>& samples = run.result.samples;
  p.series.push_back(run_path_series(samples, true, plot::colour::kVermillion, "odometry", plot::LineStyle::kDashed));
  add_run_path(p, run);
  if (!samples.empty()) {
    const Pose2& start = samples.front().truth;
    p.arrows.push_back({start.x_m, start.y_m, start.theta_rad, controller_colour(run.controller), "robot start"});
  }
  return p;
}

plot::Panel notes_panel(const TrackSetup& setup, const ControllerRun& run, const plot::Cell& cell) {
  const TrackingMetrics& m = run.result.metrics;
  const SimulationOptions& sim = setup.scenario.tracking.simulation;
  plot::Panel p;
  p.cell = cell;
  p.title = "summary";
  const std::string status = run.status_name();
  p.text_lines = {
      "status: " + status + (run.message().empty() ? "" : ": " + plot::literal(run.message())),
      "lateral error e#dy#u: RMS " + format_number(kMm * m.rms_lateral_m, 4) + " mm, max " +
          format_number(kMm * m.max_lateral_m, 4) + " mm; max heading error " +
          format_number(kDeg * m.max_heading_rad, 4) + "°",
      "settling time " + value_text(2, m.settling_time_s) + " s, completion time " +
          value_text(2, m.completion_time_s) + " s (reference " + format_fixed(setup.reference_duration(), 2) + " s)",
      "at the end: e#dy#u " + format_number(kMm * m.final_errors.e_y_m, 3) + " mm, e#dθ#u " +
          format_number(kDeg * m.final_errors.e_theta_rad, 3) + "°, " +
          format_number(kMm * m.final_position_error_m, 3) + " mm to the end pose",
      "clipped commands: " + std::to_string(m.clipped_commands) + "; T#ds#u " + format_number(sim.sample_time_s, 6) +
          " s, encoders " + std::to_string(static_cast<long long>(sim.encoder.counts_per_rev)) + " counts/rev",
      "start offset: " + format_number(kMm * sim.start_offset.x_m, 4) + " mm, " +
          format_number(kMm * sim.start_offset.y_m, 4) + " mm, " + format_number(kDeg * sim.start_offset.theta_rad, 4) +
          "°"};
  return p;
}

plot::Panel errors_panel(const ControllerRun& run, double t_end) {
  plot::Panel p = plot::time_panel({0, 2, 1, 3}, "position errors in the target's frame", "error [mm]", t_end, false);
  const auto& samples = run.result.samples;
  p.series.push_back(time_series(
      samples, [](const TrackingSample& s) { return s.errors.e_x_m; }, kMm, plot::colour::kSky, "e#dx#u (along)"));
  p.series.push_back(time_series(
      samples, [](const TrackingSample& s) { return s.errors.e_y_m; }, kMm, controller_colour(run.controller),
      "e#dy#u (lateral)"));
  p.hlines = {{0.0, plot::colour::kGrey, "", plot::LineStyle::kSolid, 1.0}};
  p.legend = plot::LegendPlace::kTopRight;
  return p;
}

plot::Panel heading_panel(const ControllerRun& run, double t_end) {
  plot::Panel p = plot::time_panel({1, 2, 1, 3}, "heading error e#dθ#u", "e#dθ#u [°]", t_end, false);
  p.series.push_back(time_series(
      run.result.samples, [](const TrackingSample& s) { return s.errors.e_theta_rad; }, kDeg,
      controller_colour(run.controller), "e#dθ#u"));
  p.hlines = {{0.0, plot::colour::kGrey, "", plot::LineStyle::kSolid, 1.0}};
  return p;
}

/// v or omega: the true value, the reference's, and the +-limits.
plot::Panel velocity_panel(const ControllerRun& run, double t_end, bool angular, double limit) {
  plot::Panel p = angular ? plot::time_panel({3, 2, 1, 3}, "angular velocity ω", "ω [rad/s]", t_end, true)
                          : plot::time_panel({2, 2, 1, 3}, "linear speed v", "v [m/s]", t_end, false);
  const auto& samples = run.result.samples;
  p.y_range = plot::Range{-kLimitHeadroom * limit, kLimitHeadroom * limit};
  p.series.push_back(reference_velocity_series(samples, angular));
  p.series.push_back(time_series(samples,
                                 angular ? SampleField([](const TrackingSample& s) { return s.omega_radps; })
                                         : SampleField([](const TrackingSample& s) { return s.v_mps; }),
                                 1.0, controller_colour(run.controller), "robot"));
  p.hlines = plot::limit_lines(limit, angular ? "ω#dmax#u" : "v#dmax#u", angular ? "rad/s" : "m/s");
  p.legend = plot::LegendPlace::kBottomLeft;
  return p;
}

}  // namespace

plot::Figure track_figure(const TrackSetup& setup, const ControllerRun& run) {
  plot::Figure f;
  f.rows = 4;
  f.cols = 5;
  f.title = "huygens track: " + plot::literal(std::filesystem::path(setup.scenario_file).filename().string()) + ", " +
            run.controller + " — " + run.status_name();
  f.panels.push_back(path_panel(setup, run, {0, 0, 2, 2}, false));
  f.panels.push_back(path_panel(setup, run, {2, 0, 1, 2}, true));
  f.panels.push_back(notes_panel(setup, run, {3, 0, 1, 2}));
  const double t_end = run_end_time(setup);
  const Limits& l = setup.scenario.limits;
  f.panels.push_back(errors_panel(run, t_end));
  f.panels.push_back(heading_panel(run, t_end));
  f.panels.push_back(velocity_panel(run, t_end, false, l.v_max_mps));
  f.panels.push_back(velocity_panel(run, t_end, true, l.omega_max_radps));
  return f;
}

}  // namespace huygens
