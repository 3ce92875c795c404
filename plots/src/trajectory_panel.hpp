#pragma once
// One top view of a push in a cell of the page (trajectory figures, Fig. 9).
#include <plplot/plstream.h>

#include "panel.hpp"
#include "plots/trajectory_figure.hpp"

namespace cp::plots::detail {

/// Margins of a top view: the legend goes right of the axes.
inline const Margins kWorldMargins{4.5, 10.5, 3.6, 2.4};

void drawTrajectoryPanel(plstream& pls, const Cell& cell, const TrajectoryPanel& panel);

/// Height over width of the panel's view, clamped to [0.25, 1.6].
double trajectoryAspect(const TrajectoryPanel& panel);

}  // namespace cp::plots::detail
