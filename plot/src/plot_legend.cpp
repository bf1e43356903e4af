// The legend of a panel (pllegend): one entry per distinct label of its series, markers and arrows.
#include <plplot/plstream.h>

#include <algorithm>
#include <string>
#include <vector>

#include "plot_detail.hpp"

namespace huygens::plot {
namespace {

struct Entry {
  std::string label;
  bool is_line = true;  ///< line sample, else a symbol
  int colour = 1;
  int style = 1;
  double width = 1.0;
  const char* symbol = "";
  double symbol_scale = 1.0;
};

/// Adds `e` unless an entry with its label is there (series split into pieces share one entry).
/// Elements without points have no entry.
void add(std::vector<Entry>& entries, Entry e) {
  if (e.label.empty()) return;
  for (const Entry& x : entries) {
    if (x.label == e.label) return;
  }
  entries.push_back(std::move(e));
}

PLINT position(LegendPlace place) {
  switch (place) {
    case LegendPlace::kTopLeft:
      return PL_POSITION_TOP | PL_POSITION_LEFT;
    case LegendPlace::kBottomRight:
      return PL_POSITION_BOTTOM | PL_POSITION_RIGHT;
    case LegendPlace::kBottomLeft:
      return PL_POSITION_BOTTOM | PL_POSITION_LEFT;
    case LegendPlace::kTopRight:
    case LegendPlace::kBelow:
    case LegendPlace::kNone:
      break;
  }
  return PL_POSITION_TOP | PL_POSITION_RIGHT;
}

}  // namespace

namespace {

constexpr int kBelowColumns = 2;
constexpr double kTextScale = 0.85, kTextSpacing = 1.8;  // legend text, relative to the base height

std::vector<Entry> entries_of(Palette& palette, const Panel& p) {
  std::vector<Entry> entries;
  for (const Series& s : p.series) {
    if (!s.x.empty()) add(entries, {s.label, true, palette.index(s.colour), line_style(s.style), s.width});
  }
  for (const Markers& m : p.markers) {
    if (!m.x.empty()) add(entries, {m.label, false, palette.index(m.colour), 1, 1.0, glyph(m.shape), m.scale});
  }
  for (const Arrow& a : p.arrows) add(entries, {a.label, false, palette.index(a.colour), 1, 1.0, "→", 1.6});
  return entries;
}

/// pllegend with the entries of `p`: `position` and the offsets (x, y) as pllegend takes them.
void legend(plstream& pls, Palette& palette, const Panel& p, PLINT position, double x, double y, int columns) {
  const std::vector<Entry> entries = entries_of(palette, p);
  if (entries.empty()) return;
  const std::size_t n = entries.size();
  std::vector<PLINT> opts(n), colours(n), styles(n), text_colours(n, palette.index(kAxisColour)), zeros(n, 0);
  std::vector<PLINT> symbol_numbers(n, 1);
  std::vector<PLFLT> widths(n), symbol_scales(n), zero_scales(n, 0.0);
  std::vector<const char*> texts(n), symbols(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Entry& e = entries[i];
    opts[i] = e.is_line ? PL_LEGEND_LINE : PL_LEGEND_SYMBOL;
    colours[i] = e.colour;
    styles[i] = e.style;
    widths[i] = e.width;
    symbol_scales[i] = e.symbol_scale;
    texts[i] = e.label.c_str();
    symbols[i] = e.symbol;
  }
  const PLINT rows = static_cast<PLINT>((n + columns - 1) / columns);
  PLFLT width = 0.0, height = 0.0;
  pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | PL_LEGEND_ROW_MAJOR, position, x, y, 0.04,
             palette.index({255, 255, 255}), palette.index(kGridColour), 1, rows, columns, static_cast<PLINT>(n),
             opts.data(), 1.0, kTextScale, kTextSpacing, 0.0, text_colours.data(), texts.data(), zeros.data(),
             zeros.data(), zero_scales.data(), zero_scales.data(), colours.data(), styles.data(), widths.data(),
             colours.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
}

}  // namespace

void draw_legend(plstream& pls, Palette& palette, const Panel& p) {
  if (p.legend == LegendPlace::kNone || p.legend == LegendPlace::kBelow) return;
  legend(pls, palette, p, position(p.legend) | PL_POSITION_INSIDE | PL_POSITION_VIEWPORT, 0.02, 0.03, 1);
}

void draw_legend_at(plstream& pls, Palette& palette, const Panel& p, double x, double y) {
  const PLINT corner = PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE | PL_POSITION_SUBPAGE;
  legend(pls, palette, p, corner, x, 1.0 - y, kBelowColumns);
}

double legend_height_chars(const Panel& p) {
  std::vector<std::string> labels;  // distinct labels, as entries_of() counts them
  const auto count = [&](const std::string& label) {
    if (!label.empty() && std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
  };
  for (const Series& s : p.series) count(s.x.empty() ? "" : s.label);
  for (const Markers& m : p.markers) count(m.x.empty() ? "" : m.label);
  for (const Arrow& a : p.arrows) count(a.label);
  const std::size_t rows = (labels.size() + kBelowColumns - 1) / kBelowColumns;
  return static_cast<double>(rows) * kTextSpacing * kTextScale + 1.0;
}

}  // namespace huygens::plot
