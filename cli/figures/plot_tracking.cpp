#include "figures/plot_tracking.hpp"

#include <cmath>

#include "huygens/model/format_number.hpp"

namespace huygens {
namespace {

constexpr double kPathStepM = 0.01;      // polyline step along the reference path [m]
constexpr double kZoomHalfWidthM = 0.5;  // the zoom shows 2 of these along x and 1 along y
constexpr double kReferenceWidth = 4.0;  // reference lines are wide and grey, under the others

}  // namespace

plot::Rgb controller_colour(const std::string& controller) {
  const ControllerRow* row = find_controller(controller);
  if (!row) return plot::colour::kPurple;
  return {row->colour_rgb[0], row->colour_rgb[1], row->colour_rgb[2]};
}

plot::Series time_series(const std::vector<TrackingSample>& samples, SampleField field, double scale,
                         const plot::Rgb& colour, const std::string& label, plot::LineStyle style) {
  plot::Series s{{}, {}, colour, label, style, 2.0};
  s.x.reserve(samples.size());
  s.y.reserve(samples.size());
  for (const TrackingSample& sample : samples) {
    s.x.push_back(sample.t_s);
    s.y.push_back(scale * field(sample));
  }
  return s;
}

plot::Series run_path_series(const std::vector<TrackingSample>& samples, bool estimate, const plot::Rgb& colour,
                             const std::string& label, plot::LineStyle style) {
  plot::Series s{{}, {}, colour, label, style, estimate ? 1.5 : 2.0};
  for (const TrackingSample& sample : samples) {
    const Pose2& p = estimate ? sample.estimate : sample.truth;
    s.x.push_back(p.x_m);
    s.y.push_back(p.y_m);
  }
  return s;
}

void add_run_path(plot::Panel& panel, const ControllerRun& run) {
  const std::vector<TrackingSample>& samples = run.result.samples;
  panel.series.push_back(run_path_series(samples, false, controller_colour(run.controller), run.controller));
  if (!run.diverged() || samples.empty()) return;
  const Pose2& last = samples.back().truth;
  panel.markers.push_back(
      {{last.x_m}, {last.y_m}, plot::colour::kVermillion, "diverged", plot::MarkerShape::kCross, 1.6});
}

plot::Panel reference_path_panel(const TrackSetup& setup, const plot::Cell& cell) {
  const CompositePath& path = setup.built.path;
  plot::Panel p = plot::path_panel(cell);
  plot::Series reference = plot::path_series(path, kPathStepM, plot::colour::kGrey, "reference");
  reference.width = kReferenceWidth;
  p.series.push_back(std::move(reference));
  const Pose2& a = path.start_pose();
  const Pose2& b = path.end_pose();
  p.arrows = {{a.x_m, a.y_m, a.theta_rad, plot::colour::kBlack, "reference start, end"},
              {b.x_m, b.y_m, b.theta_rad, plot::colour::kBlack, "reference start, end"}};
  return p;
}

plot::Panel start_zoom_panel(const TrackSetup& setup, const plot::Cell& cell) {
  const double half_width_m = kZoomHalfWidthM;
  plot::Panel p = reference_path_panel(setup, cell);
  p.title = "near the start (to scale)";
  p.legend = plot::LegendPlace::kNone;
  p.arrows.resize(1);
  const Pose2 ahead = setup.built.path.eval(half_width_m).pose;  // the box holds the start and what follows it
  const Pose2& start = setup.built.path.start_pose();
  const double cx = 0.5 * (start.x_m + ahead.x_m), cy = 0.5 * (start.y_m + ahead.y_m);
  p.x_range = plot::Range{cx - half_width_m, cx + half_width_m};
  p.y_range = plot::Range{cy - 0.5 * half_width_m, cy + 0.5 * half_width_m};
  return p;
}

plot::Series reference_velocity_series(const std::vector<TrackingSample>& samples, bool angular) {
  plot::Series s = angular ? time_series(
                                 samples, [](const TrackingSample& x) { return x.target.omega_radps; }, 1.0,
                                 plot::colour::kGrey, "reference")
                           : time_series(
                                 samples, [](const TrackingSample& x) { return x.target.v_mps; }, 1.0,
                                 plot::colour::kGrey, "reference");
  s.width = kReferenceWidth;
  return s;
}

double run_end_time(const TrackSetup& setup) {
  return setup.reference_duration() + setup.scenario.tracking.simulation.settle_time_s;
}

std::string value_text(int decimals, double x) { return std::isfinite(x) ? format_fixed(x, decimals) : "—"; }

}  // namespace huygens
