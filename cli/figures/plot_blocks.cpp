#include "figures/plot_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "huygens/model/format_number.hpp"

namespace huygens::plot {

Panel path_panel(const Cell& cell) {
  Panel p;
  p.cell = cell;
  p.title = "path (to scale)";
  p.x_label = "x [m]";
  p.y_label = "y [m]";
  p.equal_aspect = true;
  p.legend = LegendPlace::kBelow;
  return p;
}

Panel time_panel(const Cell& cell, const std::string& title, const std::string& y_label, double t_end_s, bool bottom) {
  Panel p;
  p.cell = cell;
  p.title = title;
  p.y_label = y_label;
  p.x_label = "time t [s]";
  p.x_tick_labels = bottom;
  p.legend = LegendPlace::kNone;
  p.x_range = Range{0.0, t_end_s > 0.0 ? t_end_s : 1.0};
  return p;
}

std::vector<HLine> limit_lines(double limit, const std::string& name, const std::string& unit) {
  const std::string label = "±" + name + " = " + format_number(limit, 4) + " " + unit;
  return {{limit, colour::kVermillion, label}, {-limit, colour::kVermillion, ""}};
}

Series path_series(const CompositePath& path, double step_m, const Rgb& colour, const std::string& label) {
  Series s{{}, {}, colour, label, LineStyle::kSolid, 2.0};
  const int n = std::max(1, static_cast<int>(std::ceil(path.length() / step_m)));
  for (int k = 0; k <= n; ++k) {
    const Pose2 pose = path.eval(path.length() * k / n).pose;
    s.x.push_back(pose.x_m);
    s.y.push_back(pose.y_m);
  }
  return s;
}

Status stage_figure(OutputDir& dir, const Figure& figure, const std::string& stem) {
  for (const auto& [extension, format] : {std::pair{".png", Format::kPng}, std::pair{".svg", Format::kSvg}}) {
    const std::string name = stem + extension;
    const Format f = format;
    const Status status = dir.stage_with(name, [&](const std::string& tmp) { return render(figure, f, tmp, name); });
    if (!status.ok()) return status;
  }
  return Status::Ok();
}

}  // namespace huygens::plot
