#pragma once
// Lines of data: polylines that break where a sample is not finite, and a
// panel of time series (shared by signals.png and Fig. 9).
#include <plplot/plstream.h>

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "legend.hpp"
#include "panel.hpp"

namespace cp::plots::detail {

/// A polyline through (x[i], y[i]); a NaN or infinite sample breaks it.
void drawBrokenLine(plstream& pls, std::span<const double> x, std::span<const double> y);

struct Series {
  std::string label;
  std::vector<double> x, y;
  PLINT ink = 2;
  PLINT line_style = 1;
  double line_width = 2.0;
};

/// A shaded span of x behind a panel's lines (the skill's phases).
struct Band {
  double x0 = 0.0, x1 = 0.0;
  PLINT ink = 0;
};

struct SeriesPanel {
  AxisText text;
  std::vector<Series> series;
  std::optional<Range> y_range;  ///< from the data when empty
  std::optional<Range> x_range;
  FrameStyle frame;
  bool include_zero = false;  ///< y from the data and 0 (speeds)
};

/// `margins` with the right side wide enough for every panel's legend, so
/// that panels stacked in one figure keep their axes aligned.
Margins withLegendRoom(Margins margins, std::initializer_list<const SeriesPanel*> panels);

/// Frame, lines and a legend (right of the axes) in `cell`; a "no samples"
/// note when no series has a finite point. The right margin grows when the
/// legend needs it.
/// `bands` are shaded behind the lines; `extra_legend` follows the series'
/// entries (the bands' names; the margins must have room for it).
void drawSeriesPanel(plstream& pls, const Cell& cell, const Margins& margins, const SeriesPanel& panel,
                     std::span<const Band> bands = {}, const std::vector<LegendEntry>& extra_legend = {});

}  // namespace cp::plots::detail
