// The figure of `huygens identify`: on the held-out part of the log (not fitted), each wheel's measured speed
// (filtered from the angles) against the speed simulated with the estimate, the residuals below, and the
// estimates with their standard deviations, the NRMSE and the solver summary as text.
#include <cmath>

#include "figures/plot_blocks.hpp"
#include "huygens/model/format_number.hpp"
#include "run/identify_run.hpp"

namespace huygens {
namespace {

// The grid: speeds over rows 0-1, residuals in row 2, the numbers in row 3.
constexpr int kResidualRow = 2;
constexpr double kMilli = 1000.0;  // residuals in mrad/s

plot::Panel time_axis_panel(const HeldOutFit& h, const plot::Cell& cell, const std::string& title,
                            const std::string& y_label) {
  const double t0 = h.t_s.empty() ? 0.0 : h.t_s.front(), t1 = h.t_s.empty() ? 1.0 : h.t_s.back();
  plot::Panel p = plot::time_panel(cell, title, y_label, t1, cell.row == kResidualRow);
  p.x_range = plot::Range{t0, t1 > t0 ? t1 : t0 + 1.0};
  return p;
}

plot::Panel speed_panel(const HeldOutFit& h, bool right) {
  const std::string wheel = right ? "right" : "left";
  plot::Panel p =
      time_axis_panel(h, {0, right ? 1 : 0, 2, 1}, wheel + " wheel speed on the held-out part", "wheel speed [rad/s]");
  p.series.push_back({h.t_s, right ? h.speed_measured_right : h.speed_measured_left, plot::colour::kGrey,
                      "measured (filtered angles)", plot::LineStyle::kSolid, 4.0});
  p.series.push_back({h.t_s, right ? h.speed_simulated_right : h.speed_simulated_left, plot::colour::kBlue,
                      "simulated with the estimate", plot::LineStyle::kSolid, 1.5});
  p.legend = plot::LegendPlace::kTopRight;
  return p;
}

plot::Panel residual_panel(const HeldOutFit& h, bool right) {
  plot::Panel p = time_axis_panel(h, {kResidualRow, right ? 1 : 0},
                                  std::string("residual, ") + (right ? "right" : "left"), "sim. − meas. [mrad/s]");
  const std::vector<double>& sim = right ? h.speed_simulated_right : h.speed_simulated_left;
  const std::vector<double>& meas = right ? h.speed_measured_right : h.speed_measured_left;
  plot::Series s{h.t_s, {}, plot::colour::kVermillion, "", plot::LineStyle::kSolid, 1.0};
  for (std::size_t k = 0; k < sim.size() && k < meas.size(); ++k) s.y.push_back(kMilli * (sim[k] - meas[k]));
  s.x.resize(s.y.size());
  p.series.push_back(std::move(s));
  p.hlines = {{0.0, plot::colour::kGrey, "", plot::LineStyle::kSolid, 1.0}};
  return p;
}

plot::Panel notes_panel(const IdentifyRun& run) {
  const IdentifyReport& r = run.report;
  const HeldOutFit& h = r.held_out;
  plot::Panel p;
  p.cell = {kResidualRow + 1, 0, 1, 2};
  p.title = "estimate (" + std::string(to_string(model_of(r.estimate))) + ")";
  std::string line;
  for (const ParameterEstimate& e : r.parameters) {
    const std::string value = format_number(e.value, 5) + (std::isfinite(e.std) ? " ± " + format_number(e.std, 2) : "");
    line += (line.empty() ? "" : ";  ") + plot::literal(e.key) + " = " + value + " " + e.unit +
            (e.identifiable ? "" : " (not identifiable)");
    if (line.size() > 150) p.text_lines.push_back(line), line.clear();
  }
  if (!line.empty()) p.text_lines.push_back(line);
  p.text_lines.push_back("held-out NRMSE (last " + format_number(100.0 * run.options.held_out_fraction, 6) +
                         " %): angles " + format_number(h.nrmse_angle_left, 3) + " / " +
                         format_number(h.nrmse_angle_right, 3) + ", speeds " + format_number(h.nrmse_speed_left, 3) +
                         " / " + format_number(h.nrmse_speed_right, 3) + " (left / right)");
  p.text_lines.push_back("solver: " + r.solver.detail + ", " + std::to_string(r.solver.iterations) + " iterations, " +
                         format_number(r.solver.time_s, 3) + " s, " + std::to_string(r.solver.num_segments) +
                         " segments; log " + plot::literal(run.command.log_csv) + ", " +
                         std::to_string(run.log.size()) + " rows");
  return p;
}

}  // namespace

plot::Figure identify_figure(const IdentifyRun& run) {
  const HeldOutFit& h = run.report.held_out;
  plot::Figure f;
  f.title = "huygens identify: measured vs simulated wheel speeds on the held-out part";
  f.rows = 4;
  f.cols = 2;
  f.panels = {speed_panel(h, false), speed_panel(h, true), residual_panel(h, false), residual_panel(h, true),
              notes_panel(run)};
  return f;
}

}  // namespace huygens
