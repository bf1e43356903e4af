#pragma once
// Internals shared by plot.cpp (figure, frames) and plot_panel.cpp (panel contents). Not for commands:
// they use plot.hpp only.
#include <vector>

#include "huygens/plot/plot.hpp"

class plstream;

namespace huygens::plot {

struct Range2 {
  Range x, y;
};

inline constexpr int kPaletteSize = 64;  // cmap0 entries; 0 is the background
inline constexpr Rgb kAxisColour{40, 40, 40};
inline constexpr Rgb kGridColour{225, 225, 225};
inline constexpr double kTextHeight = 0.0125;  // base text height, fraction of the page height
inline constexpr double kLabelScale = 1.0;     // axis labels, relative to the base height
inline constexpr double kTitleScale = 1.05;    // panel titles
inline constexpr double kNoteScale = 0.9;      // lines of a text panel
inline constexpr double kFigureTitleScale = 1.3;

/// Maps colours to cmap0 indices of one stream, registering each new colour once.
class Palette {
 public:
  explicit Palette(plstream& pls) : pls_(pls) {}
  int index(const Rgb& c);

 private:
  plstream& pls_;
  std::vector<Rgb> colours_;
};

/// The world box of a panel: its ranges where given, else the extent of everything drawn, padded.
/// An equal-aspect panel's box is centred on its contents and as tall (in units) as its contents need.
Range2 panel_extent(const Panel& panel);

/// `world` grown to hold the tips of the panel's arrows at the scale of the current viewport and window,
/// with a margin for the change of scale that growing it brings.
Range2 with_arrow_tips(plstream& pls, const Panel& panel, Range2 world);

/// Series, limit lines, markers, arrows and the legend, in the current viewport and window.
void draw_contents(plstream& pls, Palette& palette, const Panel& panel);

/// The legend of the panel's labelled series, markers and arrows (one entry per label), at
/// Panel::legend; limit lines are labelled in place instead.
void draw_legend(plstream& pls, Palette& palette, const Panel& panel);
/// LegendPlace::kBelow: the legend with its top-left corner at (x, y), normalised page coordinates.
void draw_legend_at(plstream& pls, Palette& palette, const Panel& panel, double x, double y);
/// Height of a kBelow legend, in text heights (the space draw_panel keeps for it).
double legend_height_chars(const Panel& panel);

/// PLplot's line style number (pllsty) and the glyph of a marker (UTF-8, drawn with plstring).
int line_style(LineStyle style);
const char* glyph(MarkerShape shape);

}  // namespace huygens::plot
