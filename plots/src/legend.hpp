#pragma once
// A legend beside the viewport (PLplot's pllegend), with line, symbol and
// colour-box entries.
#include <plplot/plstream.h>

#include <string>
#include <vector>

namespace cp::plots::detail {

struct LegendEntry {
  enum class Kind { Line, Symbol, Box };
  std::string text;
  Kind kind = Kind::Line;
  PLINT ink = 1;
  PLINT line_style = 1;  ///< PLplot line style (1 solid, 2.. dashed)
  double line_width = 2.0;
  std::string symbol = "#[0x25cf]";  ///< a filled circle (PLplot unicode escape)
};

enum class LegendPlace {
  OutsideRight,  ///< right of the viewport, centred on it (reserve Margins::right)
  InsideTopRight,
};

void drawLegend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPlace place = LegendPlace::OutsideRight);

/// Width of that legend in character heights, for the margin right of the
/// axes (PLplot measures a legend only while drawing it).
double legendWidthChars(const std::vector<LegendEntry>& entries);

/// Characters of PLplot text as printed: "#gm#d#gg#u" (mu_gamma) is 2.
std::size_t visibleLength(const std::string& plplot_text);

}  // namespace cp::plots::detail
