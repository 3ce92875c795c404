#include "legend.hpp"

#include <algorithm>

#include "figure_stream.hpp"

namespace cp::plots::detail {

namespace {
constexpr double kTextSize = 0.85;     // of the figures' text
constexpr double kSampleChars = 2.5;   // the line or symbol sample
constexpr double kTextOffsetChars = 0.8;
// DejaVu Sans letters average about 0.78 of PLplot's character height.
constexpr double kLetterWidth = 0.78;
}  // namespace

std::size_t visibleLength(const std::string& t) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '#' && i + 1 < t.size()) {
      const char c = t[i + 1];
      if (c == 'd' || c == 'u') {  // sub/superscript switch: prints nothing
        ++i;
        continue;
      }
      if (c == 'g' && i + 2 < t.size()) {  // a Greek letter
        i += 2;
        ++n;
        continue;
      }
      if (c == '[') {  // a unicode escape: one glyph
        i = std::min(t.size() - 1, t.find(']', i));
        ++n;
        continue;
      }
    }
    if ((static_cast<unsigned char>(t[i]) & 0xC0) != 0x80) ++n;  // UTF-8 lead bytes only
  }
  return n;
}

double legendWidthChars(const std::vector<LegendEntry>& entries) {
  std::size_t longest = 0;
  for (const auto& e : entries) longest = std::max(longest, visibleLength(e.text));
  // Measured on our figures: the sample, its padding and the text offset
  // take about 7.5 character heights before the text starts.
  constexpr double kBeforeText = 7.5, kAfterText = 1.5;
  return kBeforeText + kTextSize * kLetterWidth * static_cast<double>(longest) + kAfterText;
}

void drawLegend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPlace place) {
  if (entries.empty()) return;
  const std::size_t n = entries.size();
  std::vector<PLINT> opts(n), text_ink(n, kBlack), box_ink(n), box_pattern(n, 0), line_ink(n), line_style(n),
      symbol_ink(n), symbol_count(n, 1);
  std::vector<PLFLT> box_scale(n, 0.8), box_line_width(n, 1.0), line_width(n), symbol_scale(n, textScale(1.0));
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
                             ? (PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT)
                             : (PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE | PL_POSITION_VIEWPORT);
  // The sample's length is given as a fraction of the viewport's width.
  PLFLT default_mm = 0, char_mm = 0, vx0 = 0, vx1 = 0, vy0 = 0, vy1 = 0, px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  pls.gchr(default_mm, char_mm);
  pls.gvpd(vx0, vx1, vy0, vy1);
  pls.gspa(px0, px1, py0, py1);
  const double viewport_mm = std::max(1e-9, (vx1 - vx0) * (px1 - px0));
  const double sample = kSampleChars * char_mm / viewport_mm;
  PLFLT width = 0, height = 0;
  pls.lsty(1);
  pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, 0.01, 0.0,
             /*plot_width=*/sample, kBackground, kGridGrey, 1, /*nrow=*/0, /*ncolumn=*/0, static_cast<PLINT>(n),
             opts.data(), /*text_offset=*/kTextOffsetChars, /*text_scale=*/textScale(kTextSize), /*text_spacing=*/2.0,
             /*text_justification=*/0.0, text_ink.data(), text.data(), box_ink.data(), box_pattern.data(),
             box_scale.data(), box_line_width.data(), line_ink.data(), line_style.data(), line_width.data(),
             symbol_ink.data(), symbol_scale.data(), symbol_count.data(), symbols.data());
}

}  // namespace cp::plots::detail
