#pragma once
// Building blocks shared by the figures of the commands (plan, track, compare) on top of the plotting
// facade: number text, a panel of a stacked column of time panels, +-limit lines, a polyline of a path,
// and a figure staged in an output directory as PNG and SVG.
#include <string>
#include <vector>

#include "huygens/cli/output.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/plot/plot.hpp"

namespace huygens::plot {

/// An empty panel for a path to scale: "path (to scale)", x [m], y [m], equal aspect, legend below.
Panel path_panel(const Cell& cell);

/// An empty panel for one quantity against time over [0, t_end_s] in a column of stacked panels:
/// x tick labels and the axis label "time t [s]" only on the `bottom` one, no legend.
Panel time_panel(const Cell& cell, const std::string& title, const std::string& y_label, double t_end_s, bool bottom);

/// The dashed lines at +-limit, the upper one labelled "±NAME = LIMIT UNIT" (NAME may use PLplot escapes).
std::vector<HLine> limit_lines(double limit, const std::string& name, const std::string& unit);

/// The path as a polyline, a point every `step_m` of arc length and at both ends.
Series path_series(const CompositePath& path, double step_m, const Rgb& colour, const std::string& label);

/// Stages STEM.png and STEM.svg of `figure` in `dir` (rendered to the temporaries OutputDir gives).
Status stage_figure(OutputDir& dir, const Figure& figure, const std::string& stem);

}  // namespace huygens::plot
