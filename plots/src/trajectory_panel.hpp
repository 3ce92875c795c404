#pragma once
// One top view of a push in a cell of the page (trajectory figures, Fig. 9).
#include <plplot/plstream.h>

#include "panel.hpp"
#include "plots/trajectory_figure.hpp"

namespace cp::plots::detail {

/// Margins of a top view: the legend goes right of the axes.
inline const Margins kWorldMargins{6.5, 12.0, 4.4, 2.4};

/// kWorldMargins, widened on the right for the panel's legend.
Margins trajectoryMargins(const TrajectoryPanel& panel);

void drawTrajectoryPanel(plstream& pls, const Cell& cell, const TrajectoryPanel& panel);

/// Height over width of the panel's view, clamped to [0.25, 1.6].
double trajectoryAspect(const TrajectoryPanel& panel);

}  // namespace cp::plots::detail
