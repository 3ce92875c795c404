#include "panel.hpp"

#include <algorithm>
#include <cmath>

#include "figure_stream.hpp"
#include "legend.hpp"

namespace cp::plots::detail {

void RangeBuilder::add(double v) {
  if (!std::isfinite(v)) return;
  if (empty()) {
    lo_ = hi_ = v;
  } else {
    lo_ = std::min(lo_, v);
    hi_ = std::max(hi_, v);
  }
}

void RangeBuilder::add(std::span<const double> values) {
  for (double v : values) add(v);
}

Range RangeBuilder::padded(double pad, Range fallback) const {
  if (empty()) return fallback;
  if (hi_ - lo_ < 1e-12) return {lo_ - 0.5, hi_ + 0.5};
  const double d = pad * (hi_ - lo_);
  return {lo_ - d, hi_ + d};
}

std::vector<Cell> gridCells(int rows, int cols, const Cell& area) {
  std::vector<Cell> cells;
  rows = std::max(1, rows);
  cols = std::max(1, cols);
  const double w = (area.x1 - area.x0) / cols, h = (area.y1 - area.y0) / rows;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      cells.push_back({area.x0 + c * w, area.x0 + (c + 1) * w, area.y1 - (r + 1) * h, area.y1 - r * h});
  return cells;
}

void placePanel(plstream& pls, const Cell& cell, const Margins& m, Range x, Range y, bool equal_aspect) {
  // Character height and page size in mm turn the margins into page fractions.
  PLFLT def_mm = 0, char_mm = 0;
  pls.gchr(def_mm, char_mm);
  PLFLT px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  pls.gspa(px0, px1, py0, py1);
  const double cx = char_mm / std::max(1e-9, px1 - px0), cy = char_mm / std::max(1e-9, py1 - py0);
  const double x0 = cell.x0 + m.left * cx, x1 = std::max(x0 + 0.01, cell.x1 - m.right * cx);
  const double y0 = cell.y0 + m.bottom * cy, y1 = std::max(y0 + 0.01, cell.y1 - m.top * cy);
  if (equal_aspect)
    pls.vpas(x0, x1, y0, y1, (y.hi - y.lo) / std::max(1e-12, x.hi - x.lo));
  else
    pls.vpor(x0, x1, y0, y1);
  pls.wind(x.lo, x.hi, y.lo, y.hi);
}

void drawFrame(plstream& pls, const AxisText& text, const FrameStyle& style) {
  pls.width(1.0);
  pls.lsty(1);
  if (style.grid) {
    pls.col0(kGridGrey);
    pls.box("g", style.x_tick, style.x_subticks, "g", 0.0, 0);
  }
  pls.col0(kBlack);
  // y tick labels upright ("v"), so they never run into each other.
  pls.box(style.custom_x_labels ? "bcnsto" : "bcnst", style.x_tick, style.x_subticks, "bcnstv", 0.0, 0);
  pls.mtex("b", 3.0, 0.5, 0.5, text.x.c_str());
  pls.mtex("l", style.y_title_offset, 0.5, 0.5, text.y.c_str());
  if (!text.title.empty()) pls.mtex("t", 1.0, 0.5, 0.5, text.title.c_str());
}

void noteInPanel(plstream& pls, const std::string& text) {
  pls.col0(kBlack);
  pls.mtex("t", -3.0, 0.5, 0.5, text.c_str());
}

double textWidthChars(const std::string& plplot_text, double relative) {
  constexpr double kLetterWidth = 0.78;
  return relative * kLetterWidth * static_cast<double>(visibleLength(plplot_text));
}

int pageWidthFor(int min_px, const std::string& title) {
  const double need = (textWidthChars(title) + 2.0) * kCharPx;
  return std::max(min_px, static_cast<int>(std::ceil(need)));
}

Cell belowPageTitle(int height_px) {
  return {0.0, 1.0, 0.0, 1.0 - kPageTitleChars * kCharPx / std::max(1, height_px)};
}

void drawPageTitle(plstream& pls, const std::string& title) {
  if (title.empty()) return;
  pls.vpor(0.0, 1.0, 0.0, 1.0);
  pls.wind(0.0, 1.0, 0.0, 1.0);
  pls.col0(kBlack);
  // One character from the left edge, left-justified: it starts inside the page.
  pls.mtex("t", -1.5, 0.0, 0.0, (" " + title).c_str());
}

}  // namespace cp::plots::detail
