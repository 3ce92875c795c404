#include "legend.hpp"

#include "figure_stream.hpp"

namespace cp::plots::detail {

void drawLegend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPlace place) {
  if (entries.empty()) return;
  const std::size_t n = entries.size();
  std::vector<PLINT> opts(n), text_ink(n, kBlack), box_ink(n), box_pattern(n, 0), line_ink(n), line_style(n),
      symbol_ink(n), symbol_count(n, 1);
  std::vector<PLFLT> box_scale(n, 0.8), box_line_width(n, 1.0), line_width(n), symbol_scale(n, 1.0);
  std::vector<const char*> text(n), symbols(n);
  for (std::size_t i = 0; i < n; ++i) {
    const LegendEntry& e = entries[i];
    switch (e.kind) {
      case LegendEntry::Kind::Line: opts[i] = PL_LEGEND_LINE; break;
      case LegendEntry::Kind::Symbol: opts[i] = PL_LEGEND_SYMBOL; break;
      case LegendEntry::Kind::Box: opts[i] = PL_LEGEND_COLOR_BOX; break;
    }
    text[i] = e.text.c_str();
    symbols[i] = e.symbol.c_str();
    box_ink[i] = line_ink[i] = symbol_ink[i] = e.ink;
    line_style[i] = e.line_style;
    line_width[i] = e.line_width;
  }
  const PLINT position = place == LegendPlace::OutsideRight
                             ? (PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT)
                             : (PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE | PL_POSITION_VIEWPORT);
  PLFLT width = 0, height = 0;
  pls.lsty(1);
  pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, 0.01, 0.0,
             /*plot_width=*/0.06, kBackground, kGridGrey, 1, /*nrow=*/0, /*ncolumn=*/0, static_cast<PLINT>(n),
             opts.data(), /*text_offset=*/0.8, /*text_scale=*/0.85, /*text_spacing=*/2.0,
             /*text_justification=*/0.0, text_ink.data(), text.data(), box_ink.data(), box_pattern.data(),
             box_scale.data(), box_line_width.data(), line_ink.data(), line_style.data(), line_width.data(),
             symbol_ink.data(), symbol_scale.data(), symbol_count.data(), symbols.data());
}

}  // namespace cp::plots::detail
