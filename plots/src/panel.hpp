#pragma once
// Placing a panel on the page and drawing its frame: ranges from the finite
// data, viewports whose margins are given in character heights (so tick
// labels and axis titles always fit inside the page), grid, ticks (PLplot's
// own 1-2-5 steps), axis titles with units and the panel title.
#include <plplot/plstream.h>

#include <span>
#include <string>
#include <vector>

namespace cp::plots::detail {

struct Range {
  double lo = 0.0, hi = 1.0;
};

/// Collects finite values; NaN and infinities are ignored.
class RangeBuilder {
 public:
  void add(double v);
  void add(std::span<const double> values);
  bool empty() const { return !(lo_ <= hi_); }
  /// The values' range widened by `pad` of its span on each side; `fallback`
  /// when there were none, a unit-wide range around a single value.
  Range padded(double pad, Range fallback = {0.0, 1.0}) const;

 private:
  double lo_ = 1.0, hi_ = 0.0;
};

/// A rectangle of the page in normalised coordinates (0..1, y up).
struct Cell {
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
};

/// `rows` x `cols` equal cells, row-major, top row first.
std::vector<Cell> gridCells(int rows, int cols, const Cell& area = {});

/// Space around the axes, in character heights.
struct Margins {
  double left = 6.5, right = 1.5, bottom = 4.4, top = 2.4;
};

/// Sets the viewport inside `cell` and the world window. With `equal_aspect`
/// one metre has the same length on both axes (the viewport shrinks).
void placePanel(plstream& pls, const Cell& cell, const Margins& margins, Range x, Range y, bool equal_aspect = false);

struct AxisText {
  std::string title, x, y;  ///< PLplot text: #ga for alpha, #d..#u for subscripts
};

struct FrameStyle {
  bool grid = true;             ///< light grid lines at the major ticks
  bool custom_x_labels = false; ///< x labels from the function set with slabelfunc
  double x_tick = 0.0;          ///< major tick step on x; 0 = PLplot's 1-2-5 choice
  int x_subticks = 0;           ///< minor ticks per major one; 0 = PLplot's choice
  double y_title_offset = 4.6;  ///< character heights left of the axis: past labels like "-0.05"
};

/// Box with ticks and numeric labels, axis titles and the title (and the
/// grid, drawn first).
void drawFrame(plstream& pls, const AxisText& text, const FrameStyle& style = {});

/// A note in the middle of the viewport ("no samples"), for empty input.
void noteInPanel(plstream& pls, const std::string& text);

/// Character heights the figure's title takes at the top of the page.
inline constexpr double kPageTitleChars = 2.4;

/// Width of PLplot text as printed, in character heights (DejaVu Sans
/// letters average 0.78 of PLplot's character height; escapes count as the
/// glyphs they print).
double textWidthChars(const std::string& plplot_text, double relative = 1.0);

/// A page width of at least `min_px` in which `title` fits with a character
/// of margin on each side: a figure's title is never cut, however few cells.
int pageWidthFor(int min_px, const std::string& title);

/// The page below the title band (the area for gridCells), on a page
/// `height_px` tall.
Cell belowPageTitle(int height_px);

/// The figure's title, at the top left of the page, inside the canvas
/// whatever the panels below (a panel's own title is centred on its axes
/// and runs off a narrow page).
void drawPageTitle(plstream& pls, const std::string& title);

}  // namespace cp::plots::detail
