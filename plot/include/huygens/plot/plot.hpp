#pragma once
// A small plotting facade over PLplot (C++ binding, cairo drivers) for the figures of the CLI commands
// (plan, and later track, compare, fleet): a figure is a grid of panels; a panel holds line series,
// horizontal limit lines, markers, pose arrows and text labels, with a title, axis labels (units in brackets) and a
// legend. A panel may be equal-aspect (paths drawn to scale). The same Figure renders to PNG or SVG.
// Nothing of PLplot shows outside plot.cpp, and PLplot prints nothing on success.
#include <optional>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens::plot {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

/// Okabe-Ito colours (distinguishable with colour-vision deficiencies), plus greys.
namespace colour {
inline constexpr Rgb kBlue{0, 114, 178};
inline constexpr Rgb kOrange{230, 159, 0};
inline constexpr Rgb kGreen{0, 158, 115};
inline constexpr Rgb kVermillion{213, 94, 0};
inline constexpr Rgb kPurple{204, 121, 167};
inline constexpr Rgb kSky{86, 180, 233};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kGrey{110, 110, 110};
}  // namespace colour

enum class LineStyle { kSolid, kDashed, kDotted };
enum class MarkerShape { kCircle, kSquare, kDiamond, kTriangle, kCross };

/// A polyline; series sharing a label get one legend entry.
struct Series {
  std::vector<double> x, y;
  Rgb colour = colour::kBlue;
  std::string label;  ///< legend text; empty: no entry
  LineStyle style = LineStyle::kSolid;
  double width = 2.0;  ///< line width (PLplot's units: 1 is the thinnest line)
};

/// A horizontal line across the panel, e.g. a limit; its label is written in place at the right end
/// (above the line when y >= 0, below it otherwise), not in the legend.
struct HLine {
  double y = 0.0;
  Rgb colour = colour::kVermillion;
  std::string label;
  LineStyle style = LineStyle::kDashed;
  double width = 1.5;
};

/// Markers of one kind at a set of points.
struct Markers {
  std::vector<double> x, y;
  Rgb colour = colour::kBlack;
  std::string label;
  MarkerShape shape = MarkerShape::kCircle;
  double scale = 1.0;  ///< relative to the default marker size
};

/// An arrow from (x, y) along heading_rad, of a fixed length on the page: a pose.
struct Arrow {
  double x = 0.0, y = 0.0, heading_rad = 0.0;
  Rgb colour = colour::kBlack;
  std::string label;
  double length_mm = 12.0;
};

/// Text centred at (x, y) moved by offset_mm on the page in direction offset_rad (e.g. beside a path).
struct Label {
  double x = 0.0, y = 0.0;
  std::string text;
  Rgb colour = colour::kGrey;
  double offset_mm = 0.0, offset_rad = 0.0;
  double scale = 0.9;  ///< relative to the base text height
};

struct Range {
  double lo = 0.0, hi = 1.0;
};

/// Inside the panel at a corner, or below it in the panel's cell (kLegendColumns columns).
enum class LegendPlace { kNone, kTopRight, kTopLeft, kBottomRight, kBottomLeft, kBelow };

/// The cells of the figure's grid that a panel covers.
struct Cell {
  int row = 0, col = 0, row_span = 1, col_span = 1;
};

struct Panel {
  Cell cell;
  std::string title;
  std::string x_label, y_label;           ///< with units, e.g. "t [s]"
  bool equal_aspect = false;              ///< one unit in x is as long on the page as one unit in y
  bool x_tick_labels = true;              ///< false for stacked panels that share the x axis of the one below
  std::optional<Range> x_range, y_range;  ///< default: the extent of everything drawn, padded 5 %
  std::vector<Series> series;
  std::vector<HLine> hlines;
  std::vector<Markers> markers;
  std::vector<Arrow> arrows;
  std::vector<Label> labels;
  /// A text panel: when not empty, the panel is these lines at the top left of its cell, nothing else.
  std::vector<std::string> text_lines;
  LegendPlace legend = LegendPlace::kTopRight;
};

struct Figure {
  std::string title;  ///< above the grid; empty: none
  int rows = 1, cols = 1;
  int width_px = 1600, height_px = 1000;  ///< PNG pixels; SVG points
  std::vector<Panel> panels;
};

enum class Format { kPng, kSvg };

/// `text` with PLplot's escape character doubled, so that it is drawn as written (file names, user text).
/// Every other text of a figure may use PLplot's escapes: "#u" / "#d" raise / lower (super-, subscripts).
std::string literal(const std::string& text);

/// Renders `figure` to `file` (created or replaced; write to a temporary name and rename for atomicity).
/// kBadInput "NAME: cannot plot: REASON" on failure, `name` standing for the file in messages.
Status render(const Figure& figure, Format format, const std::string& file, const std::string& name);

}  // namespace huygens::plot
