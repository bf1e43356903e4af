// What goes inside a panel: series, limit lines (labelled in place), markers, pose arrows, the legend.
#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot_detail.hpp"

namespace huygens::plot {
namespace {

constexpr double kPad = 0.05;  // extent padding, fraction of the range
constexpr double kArrowHeadFraction = 0.35;
constexpr double kArrowHeadHalfAngle = 0.45;  // rad
constexpr double kHLineLabelScale = 0.85;

/// Grows `r` to include `v` (finite values only).
void include(Range& r, double v) {
  if (!std::isfinite(v)) return;
  r.lo = std::min(r.lo, v);
  r.hi = std::max(r.hi, v);
}

Range padded(Range r) {
  if (!(r.lo <= r.hi)) return {0.0, 1.0};  // nothing drawn
  const double span = r.hi - r.lo > 0.0 ? r.hi - r.lo : std::max(1.0, std::abs(r.lo));
  return {r.lo - kPad * span, r.hi + kPad * span};
}

/// Page millimetres per world unit in x and y of the current viewport and window.
void mm_per_unit(plstream& pls, double* mx, double* my) {
  PLFLT vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1, sx0, sx1, sy0, sy1;
  pls.gvpd(vx0, vx1, vy0, vy1);
  pls.gvpw(wx0, wx1, wy0, wy1);
  pls.gspa(sx0, sx1, sy0, sy1);
  *mx = (vx1 - vx0) * (sx1 - sx0) / (wx1 - wx0);
  *my = (vy1 - vy0) * (sy1 - sy0) / (wy1 - wy0);
}

/// The tip of an arrow at mx, my page millimetres per world unit.
void arrow_tip(const Arrow& a, double mx, double my, double* x, double* y) {
  *x = a.x + a.length_mm * std::cos(a.heading_rad) / mx;
  *y = a.y + a.length_mm * std::sin(a.heading_rad) / my;
}

void draw_arrow(plstream& pls, const Arrow& a) {
  double mx = 1.0, my = 1.0;
  mm_per_unit(pls, &mx, &my);
  double tip_x = 0.0, tip_y = 0.0;
  arrow_tip(a, mx, my, &tip_x, &tip_y);
  pls.join(a.x, a.y, tip_x, tip_y);
  const double head = kArrowHeadFraction * a.length_mm;
  PLFLT hx[3] = {tip_x, 0, 0}, hy[3] = {tip_y, 0, 0};
  for (int side = 0; side < 2; ++side) {
    const double angle = a.heading_rad + M_PI + (side == 0 ? kArrowHeadHalfAngle : -kArrowHeadHalfAngle);
    hx[side + 1] = tip_x + head * std::cos(angle) / mx;
    hy[side + 1] = tip_y + head * std::sin(angle) / my;
  }
  pls.fill(3, hx, hy);
}

void draw_label(plstream& pls, const Label& l) {
  double mx = 1.0, my = 1.0;
  mm_per_unit(pls, &mx, &my);
  pls.schr(0.0, l.scale);
  const double x = l.x + l.offset_mm * std::cos(l.offset_rad) / mx, y = l.y + l.offset_mm * std::sin(l.offset_rad) / my;
  pls.ptex(x, y, 1.0, 0.0, 0.5, l.text.c_str());
  pls.schr(0.0, 1.0);
}

/// A limit line across the window, its label in place at the right end (above it when y >= 0).
void draw_hline(plstream& pls, const HLine& h, const Range2& w) {
  pls.lsty(line_style(h.style));
  pls.width(h.width);
  pls.join(w.x.lo, h.y, w.x.hi, h.y);
  pls.lsty(1);
  if (h.label.empty()) return;
  double mx = 1.0, my = 1.0;  // text baseline 1 mm above the line, or its top 1 mm below it
  mm_per_unit(pls, &mx, &my);
  PLFLT def = 0.0, ht = 0.0;
  pls.gchr(def, ht);
  // ptex centres the text on its reference point; a subscript reaches about 1.1 heights below that.
  const double dy = (h.y >= 0.0 ? 1.15 : -0.6) * kHLineLabelScale * ht / my + (h.y >= 0.0 ? 0.8 : -0.8) / my;
  pls.schr(0.0, kHLineLabelScale);
  pls.ptex(w.x.hi - 0.006 * (w.x.hi - w.x.lo), h.y + dy, 1.0, 0.0, 1.0, h.label.c_str());
  pls.schr(0.0, 1.0);
}

}  // namespace

int line_style(LineStyle s) { return s == LineStyle::kSolid ? 1 : s == LineStyle::kDashed ? 3 : 2; }

const char* glyph(MarkerShape s) {
  switch (s) {
    case MarkerShape::kCircle:
      return "●";
    case MarkerShape::kSquare:
      return "■";
    case MarkerShape::kDiamond:
      return "◆";
    case MarkerShape::kTriangle:
      return "▲";
    case MarkerShape::kCross:
      return "✕";
  }
  return "●";
}

int Palette::index(const Rgb& c) {
  for (std::size_t i = 0; i < colours_.size(); ++i) {
    if (colours_[i].r == c.r && colours_[i].g == c.g && colours_[i].b == c.b) return static_cast<int>(i) + 1;
  }
  if (static_cast<int>(colours_.size()) + 1 >= kPaletteSize) return kPaletteSize - 1;  // reuse the last
  colours_.push_back(c);
  const int i = static_cast<int>(colours_.size());
  pls_.scol0(i, c.r, c.g, c.b);
  return i;
}

Range2 panel_extent(const Panel& p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Range x{kInf, -kInf}, y{kInf, -kInf};
  for (const Series& s : p.series) {
    for (double v : s.x) include(x, v);
    for (double v : s.y) include(y, v);
  }
  for (const Markers& m : p.markers) {
    for (double v : m.x) include(x, v);
    for (double v : m.y) include(y, v);
  }
  for (const Arrow& a : p.arrows) include(x, a.x), include(y, a.y);
  for (const HLine& h : p.hlines) include(y, h.y);
  Range2 box{p.x_range ? *p.x_range : padded(x), p.y_range ? *p.y_range : padded(y)};
  if (p.equal_aspect && !p.x_range && !p.y_range) {  // a straight path: keep each span >= 1/4 of the other
    const double span = std::max(box.x.hi - box.x.lo, box.y.hi - box.y.lo) * 0.25;
    for (Range* r : {&box.x, &box.y}) {
      const double mid = 0.5 * (r->lo + r->hi), half = std::max(0.5 * (r->hi - r->lo), span * 0.5);
      *r = {mid - half, mid + half};
    }
  }
  return box;
}

Range2 with_arrow_tips(plstream& pls, const Panel& p, Range2 world) {
  constexpr double kScaleMargin = 1.3;  // growing the box shrinks the scale; the tips move out this much
  double mx = 1.0, my = 1.0;
  mm_per_unit(pls, &mx, &my);
  for (const Arrow& a : p.arrows) {
    Arrow longer = a;
    longer.length_mm *= kScaleMargin;
    double x = 0.0, y = 0.0;
    arrow_tip(longer, mx, my, &x, &y);
    include(world.x, x);
    include(world.y, y);
  }
  return world;
}

void draw_contents(plstream& pls, Palette& palette, const Panel& p) {
  PLFLT wx0, wx1, wy0, wy1;
  pls.gvpw(wx0, wx1, wy0, wy1);
  const Range2 window{{wx0, wx1}, {wy0, wy1}};
  for (const HLine& h : p.hlines) {
    pls.col0(palette.index(h.colour));
    draw_hline(pls, h, window);
  }
  for (const Series& s : p.series) {
    pls.col0(palette.index(s.colour));
    pls.lsty(line_style(s.style));
    pls.width(s.width);
    pls.line(static_cast<PLINT>(std::min(s.x.size(), s.y.size())), s.x.data(), s.y.data());
  }
  pls.lsty(1);
  pls.width(1.0);
  for (const Markers& m : p.markers) {
    pls.col0(palette.index(m.colour));
    pls.schr(0.0, m.scale);
    pls.string(static_cast<PLINT>(std::min(m.x.size(), m.y.size())), m.x.data(), m.y.data(), glyph(m.shape));
  }
  pls.schr(0.0, 1.0);
  pls.width(2.0);
  for (const Arrow& a : p.arrows) {
    pls.col0(palette.index(a.colour));
    draw_arrow(pls, a);
  }
  pls.width(1.0);
  for (const Label& l : p.labels) {
    pls.col0(palette.index(l.colour));
    draw_label(pls, l);
  }
  draw_legend(pls, palette, p);
}

}  // namespace huygens::plot
