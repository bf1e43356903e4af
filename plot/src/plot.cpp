// PLplot back end of the plotting facade: the figure, its grid and the panel frames. What goes inside a
// panel (series, limit lines, markers, arrows, legend) is in plot_panel.cpp.
#include "huygens/plot/plot.hpp"

#include "huygens/config.hpp"
#if HUYGENS_HAS_PLOTS  // else render says "figures not built" (docs/architecture.md)
#include <plplot/plstream.h>
#endif

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "plot_detail.hpp"

namespace huygens::plot {
#if HUYGENS_HAS_PLOTS
namespace {

/// PLplot reports recoverable errors through this handler instead of printing them (plsabort).
std::string g_plplot_error;
void capture_abort(const char* message) {
  if (g_plplot_error.empty()) g_plplot_error = message ? message : "unknown PLplot error";
}

/// Whether PLplot has the file device `name` (plinit would ask on the terminal for an unknown one).
bool have_device(const char* name) {
  constexpr int kMaxDevices = 128;
  const char* menus[kMaxDevices];
  const char* names[kMaxDevices];
  const char** menu_ptr = menus;
  const char** name_ptr = names;
  int n = kMaxDevices;
  plgFileDevs(&menu_ptr, &name_ptr, &n);
  for (int i = 0; i < n; ++i) {
    if (std::string(name_ptr[i]) == name) return true;
  }
  return false;
}

constexpr double kLeftMarginChars = 6.2;  // tick labels and the y label, in text heights

/// Page geometry of one render: size in mm and the text height, from which every margin follows.
struct Page {
  double width_mm = 1.0, height_mm = 1.0, text_mm = 1.0;
  double title_band() const { return 2.6 * kFigureTitleScale * text_mm / height_mm; }  // page fraction
  double x_chars(double n) const { return n * text_mm / width_mm; }  // n text heights, as a page fraction
  double y_chars(double n) const { return n * text_mm / height_mm; }
};

/// Normalised page coordinates of a panel's cell.
Range2 cell_box(const Figure& f, const Page& page, const Cell& c) {
  const double top = f.title.empty() ? 1.0 : 1.0 - page.title_band();
  const double w = 1.0 / f.cols, h = top / f.rows;
  return {{c.col * w, (c.col + c.col_span) * w}, {top - (c.row + c.row_span) * h, top - c.row * h}};
}

void draw_frame(plstream& pls, Palette& palette, const Panel& p) {
  pls.col0(palette.index(kGridColour));
  pls.width(0.5);
  pls.lsty(1);
  pls.box("g", 0.0, 0, "g", 0.0, 0);
  pls.col0(palette.index(kAxisColour));
  pls.width(1.0);
  pls.box("bc", 0.0, 0, "bc", 0.0, 0);  // the frame; ticks outward on the bottom and left edges only
  pls.box(p.x_tick_labels ? "binst" : "bist", 0.0, 0, "bintv", 0.0, 0);
  pls.schr(0.0, kLabelScale);
  if (!p.x_label.empty() && p.x_tick_labels) pls.mtex("b", 3.2, 0.5, 0.5, p.x_label.c_str());
  if (!p.y_label.empty()) pls.mtex("l", 4.6, 0.5, 0.5, p.y_label.c_str());
  pls.schr(0.0, kTitleScale);
  if (!p.title.empty()) pls.mtex("t", 0.6, 0.0, 0.0, p.title.c_str());
  pls.schr(0.0, 1.0);
}

void draw_text_panel(plstream& pls, Palette& palette, const Range2& cell, const Page& page, const Panel& p) {
  pls.vpor(cell.x.lo + page.x_chars(kLeftMarginChars), cell.x.hi, cell.y.lo, cell.y.hi - page.y_chars(0.5));
  pls.wind(0.0, 1.0, 0.0, 1.0);
  pls.col0(palette.index(kAxisColour));
  double line = 1.0;
  if (!p.title.empty()) {
    pls.schr(0.0, kTitleScale);
    pls.mtex("t", -line, 0.0, 0.0, p.title.c_str());
    line += 2.0;
  }
  pls.schr(0.0, kNoteScale);
  for (const std::string& text : p.text_lines) {
    pls.mtex("t", -line, 0.0, 0.0, text.c_str());
    line += 1.8;
  }
  pls.schr(0.0, 1.0);
}

/// Sets the viewport in `area` (normalised page coordinates) and the window to `world`. Equal aspect:
/// the largest box of the world's aspect in the area, against the area's top.
void fit_viewport(plstream& pls, const Range2& area, const Range2& world, bool equal_aspect) {
  if (equal_aspect) {
    pls.vpas(area.x.lo, area.x.hi, area.y.lo, area.y.hi, (world.y.hi - world.y.lo) / (world.x.hi - world.x.lo));
    PLFLT vx0, vx1, vy0, vy1;
    pls.gvpd(vx0, vx1, vy0, vy1);
    pls.vpor(vx0, vx1, area.y.hi - (vy1 - vy0), area.y.hi);
  } else {
    pls.vpor(area.x.lo, area.x.hi, area.y.lo, area.y.hi);
  }
  pls.wind(world.x.lo, world.x.hi, world.y.lo, world.y.hi);
}

void draw_panel(plstream& pls, Palette& palette, const Figure& f, const Page& page, const Panel& p) {
  const Range2 cell = cell_box(f, page, p.cell);
  if (!p.text_lines.empty()) return draw_text_panel(pls, palette, cell, page, p);
  const Range2 world = panel_extent(p);
  // Margins, in text heights: tick labels and the axis label on the left and below, the title above.
  const double below = p.x_tick_labels ? (p.x_label.empty() ? 2.2 : 4.6) : 0.6;
  const double legend = p.legend == LegendPlace::kBelow ? legend_height_chars(p) + 0.8 : 0.0;
  const Range region{cell.y.lo + page.y_chars(below + legend), cell.y.hi - page.y_chars(p.title.empty() ? 0.6 : 2.0)};
  const double x0 = cell.x.lo + page.x_chars(kLeftMarginChars), x1 = cell.x.hi - page.x_chars(1.2);
  const Range2 area{{x0, x1}, region};
  fit_viewport(pls, area, world, p.equal_aspect);
  if (!p.arrows.empty() && !p.x_range && !p.y_range) {  // grow the box to hold the arrows, then fit again
    fit_viewport(pls, area, with_arrow_tips(pls, p, world), p.equal_aspect);
  }
  draw_frame(pls, palette, p);
  draw_contents(pls, palette, p);
  if (p.legend == LegendPlace::kBelow) {
    PLFLT vx0, vx1, vy0, vy1;
    pls.gvpd(vx0, vx1, vy0, vy1);
    draw_legend_at(pls, palette, p, vx0, vy0 - page.y_chars(below + 0.4));
  }
}

void draw_figure(plstream& pls, const Figure& f) {
  Palette palette(pls);
  pls.adv(0);
  Page page;
  PLFLT sx0, sx1, sy0, sy1;
  pls.gspa(sx0, sx1, sy0, sy1);
  page.width_mm = sx1 - sx0;
  page.height_mm = sy1 - sy0;
  page.text_mm = kTextHeight * page.height_mm;
  pls.schr(page.text_mm, 1.0);
  for (const Panel& p : f.panels) draw_panel(pls, palette, f, page, p);
  if (!f.title.empty()) {
    pls.vpor(0.0, 1.0, 1.0 - page.title_band(), 1.0);
    pls.wind(0.0, 1.0, 0.0, 1.0);
    pls.col0(palette.index(kAxisColour));
    pls.schr(0.0, kFigureTitleScale);
    pls.ptex(0.5, 0.35, 1.0, 0.0, 0.5, f.title.c_str());
    pls.schr(0.0, 1.0);
  }
}

}  // namespace
#endif  // HUYGENS_HAS_PLOTS

std::string literal(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '#' ? std::string("##") : std::string(1, c);
  return out;
}

Status render(const Figure& figure, Format format, const std::string& file, const std::string& name) {
  const auto cannot = [&](const std::string& why) { return Status::BadInput(name + ": cannot plot: " + why); };
  if (figure.rows < 1 || figure.cols < 1 || figure.width_px < 1 || figure.height_px < 1) {
    return cannot("empty figure grid or page");
  }
#if !HUYGENS_HAS_PLOTS
  static_cast<void>(format);
  static_cast<void>(file);
  return cannot("figures not built (HUYGENS_WITH_PLOTS=OFF)");
#else
  const char* device = format == Format::kPng ? "pngcairo" : "svgcairo";
  if (!have_device(device))
    return cannot(std::string("PLplot has no '") + device + "' device (install plplot-driver-cairo)");
  g_plplot_error.clear();
  plsabort(capture_abort);
  {
    plstream pls;  // its destructor ends the stream and closes the file
    pls.sdev(device);
    pls.sfnam(file.c_str());
    pls.spage(0.0, 0.0, figure.width_px, figure.height_px, 0, 0);
    pls.scolbg(255, 255, 255);
    pls.scmap0n(kPaletteSize);
    pls.init();
    pls.sfont(PL_FCI_SANS, -1, -1);
    draw_figure(pls, figure);
  }
  plsabort(nullptr);
  if (!g_plplot_error.empty()) return cannot(g_plplot_error);
  std::error_code ec;
  if (std::filesystem::file_size(file, ec) == 0 || ec) return cannot("PLplot wrote no file");
  return Status::Ok();
#endif  // HUYGENS_HAS_PLOTS
}

}  // namespace huygens::plot
