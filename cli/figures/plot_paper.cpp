// paper_figures.png / .svg of `huygens track --paper-figures`: the quantities the planned-trajectories paper
// (Nitulescu) plots for Methods A and B, each against the reference: the path y(x) to scale, then x(t),
// y(t), v(t), omega(t) and the heading phi(t) (the paper's phi; theta elsewhere in huygens).
#include <filesystem>
#include <string>

#include "figures/plot_tracking.hpp"

namespace huygens {
namespace {

constexpr double kReferenceWidth = 4.0;  // as in the other figures: reference wide and grey, under the robot
constexpr int kWidthPx = 1200, kHeightPx = 800;

plot::Series reference_series(const std::vector<TrackingSample>& samples, SampleField field, double scale) {
  plot::Series s = time_series(samples, field, scale, plot::colour::kGrey, "reference");
  s.width = kReferenceWidth;
  return s;
}

/// One quantity against time: the reference's (grey, wide) and the robot's.
plot::Panel quantity_panel(const ControllerRun& run, const plot::Cell& cell, const std::string& title,
                           const std::string& y_label, double t_end, SampleField robot, SampleField reference,
                           double scale = 1.0) {
  plot::Panel p = plot::time_panel(cell, title, y_label, t_end, true);
  const auto& samples = run.result.samples;
  p.series.push_back(reference_series(samples, reference, scale));
  p.series.push_back(time_series(samples, robot, scale, controller_colour(run.controller), run.controller));
  return p;
}

}  // namespace

plot::Figure paper_figure(const TrackSetup& setup, const ControllerRun& run) {
  plot::Figure f;
  f.rows = 2;
  f.cols = 3;
  f.width_px = kWidthPx;
  f.height_px = kHeightPx;
  f.title = "huygens track --paper-figures: " +
            plot::literal(std::filesystem::path(setup.scenario_file).filename().string()) + ", " + run.controller +
            " — " + run.status_name();
  plot::Panel path = reference_path_panel(setup, {0, 0, 1, 1});
  path.title = "path y(x) (to scale)";
  add_run_path(path, run);
  f.panels.push_back(std::move(path));
  const double t = run_end_time(setup);
  using S = const TrackingSample&;
  f.panels.push_back(quantity_panel(
      run, {0, 1, 1, 1}, "x(t)", "x [m]", t, [](S s) { return s.truth.x_m; }, [](S s) { return s.target.pose.x_m; }));
  f.panels.push_back(quantity_panel(
      run, {0, 2, 1, 1}, "y(t)", "y [m]", t, [](S s) { return s.truth.y_m; }, [](S s) { return s.target.pose.y_m; }));
  plot::Panel v = quantity_panel(
      run, {1, 0, 1, 1}, "linear speed v(t)", "v [m/s]", t, [](S s) { return s.v_mps; },
      [](S s) { return s.target.v_mps; });
  v.legend = plot::LegendPlace::kBottomRight;
  f.panels.push_back(std::move(v));
  f.panels.push_back(quantity_panel(
      run, {1, 1, 1, 1}, "angular velocity ω(t)", "ω [rad/s]", t, [](S s) { return s.omega_radps; },
      [](S s) { return s.target.omega_radps; }));
  f.panels.push_back(quantity_panel(
      run, {1, 2, 1, 1}, "heading φ(t)", "φ [°]", t, [](S s) { return s.truth.theta_rad; },
      [](S s) { return s.target.pose.theta_rad; }, kDeg));
  return f;
}

}  // namespace huygens
