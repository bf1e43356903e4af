// The figure of `huygens compare`: on the left every controller's true path over the reference, to
// scale, whole and near the start, and one line of numbers per controller; on the right e_y, e_theta,
// e_x and v of every controller against time.
#include <filesystem>
#include <string>

#include "figures/plot_tracking.hpp"
#include "huygens/model/format_number.hpp"

namespace huygens {
namespace {

constexpr double kLimitHeadroom = 1.3;  // y range of the v panel: +-v_max times this

plot::Panel overlay_panel(const TrackSetup& setup, const std::vector<ControllerRun>& runs, const plot::Cell& cell,
                          bool zoom) {
  plot::Panel p = zoom ? start_zoom_panel(setup, cell) : reference_path_panel(setup, cell);
  for (const ControllerRun& run : runs) add_run_path(p, run);
  if (!runs.empty() && !runs.front().result.samples.empty()) {
    const Pose2& start = runs.front().result.samples.front().truth;  // the same for every controller
    p.arrows.push_back({start.x_m, start.y_m, start.theta_rad, plot::colour::kPurple, "robot start"});
  }
  return p;
}

plot::Panel notes_panel(const std::vector<ControllerRun>& runs, const plot::Cell& cell) {
  plot::Panel p;
  p.cell = cell;
  p.title = "per controller (comparison.md has the whole table)";
  for (const ControllerRun& run : runs) {
    const TrackingMetrics& m = run.result.metrics;
    p.text_lines.push_back(run.controller + ": " + run.status_name() + "; e#dy#u RMS " +
                           format_number(kMm * m.rms_lateral_m, 4) + " mm, max " +
                           format_number(kMm * m.max_lateral_m, 4) + " mm; max e#dθ#u " +
                           format_number(kDeg * m.max_heading_rad, 4) + "°");
    p.text_lines.push_back("      settled at " + value_text(1, m.settling_time_s) + " s, done at " +
                           value_text(1, m.completion_time_s) + " s, ends " +
                           format_number(kMm * m.final_position_error_m, 3) + " mm to the end pose");
  }
  return p;
}

/// One quantity of every run against time.
plot::Panel quantity_panel(const std::vector<ControllerRun>& runs, int row, const char* title, const char* y_label,
                           SampleField field, double scale, double t_end) {
  plot::Panel p = plot::time_panel({row, 2, 1, 3}, title, y_label, t_end, row == 3);
  for (const ControllerRun& run : runs) {
    p.series.push_back(
        time_series(run.result.samples, field, scale, controller_colour(run.controller), run.controller));
  }
  p.hlines = {{0.0, plot::colour::kGrey, "", plot::LineStyle::kSolid, 1.0}};
  return p;
}

}  // namespace

plot::Figure compare_figure(const TrackSetup& setup, const std::vector<ControllerRun>& runs) {
  plot::Figure f;
  f.rows = 4;
  f.cols = 5;
  f.title = "huygens compare: " + plot::literal(std::filesystem::path(setup.scenario_file).filename().string()) +
            ", every controller on the same reference";
  f.panels.push_back(overlay_panel(setup, runs, {0, 0, 2, 2}, false));
  f.panels.push_back(overlay_panel(setup, runs, {2, 0, 1, 2}, true));
  f.panels.push_back(notes_panel(runs, {3, 0, 1, 2}));
  struct Quantity {
    const char* title;
    const char* y_label;
    SampleField field;
    double scale;
  };
  const Quantity quantities[] = {
      {"lateral error e#dy#u", "e#dy#u [mm]", [](const TrackingSample& s) { return s.errors.e_y_m; }, kMm},
      {"heading error e#dθ#u", "e#dθ#u [°]", [](const TrackingSample& s) { return s.errors.e_theta_rad; }, kDeg},
      {"along-track error e#dx#u", "e#dx#u [mm]", [](const TrackingSample& s) { return s.errors.e_x_m; }, kMm},
      {"linear speed v", "v [m/s]", [](const TrackingSample& s) { return s.v_mps; }, 1.0}};
  for (int row = 0; row < 4; ++row) {
    const Quantity& q = quantities[row];
    f.panels.push_back(quantity_panel(runs, row, q.title, q.y_label, q.field, q.scale, run_end_time(setup)));
  }
  f.panels[3].legend = plot::LegendPlace::kTopRight;  // on the e_y panel
  const double v_max = setup.scenario.limits.v_max_mps;
  f.panels.back().hlines = plot::limit_lines(v_max, "v#dmax#u", "m/s");
  f.panels.back().y_range = plot::Range{-kLimitHeadroom * v_max, kLimitHeadroom * v_max};
  if (!runs.empty()) {  // the reference is the same in every run: under the robots' lines
    auto& series = f.panels.back().series;
    series.insert(series.begin(), reference_velocity_series(runs.front().result.samples, false));
  }
  return f;
}

}  // namespace huygens
