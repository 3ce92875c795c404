#pragma once
// The layers of a top view in world coordinates (metres): obstacles of the
// map, the corridor band with its edges and path, trajectories, discs, target
// points and the goal. The caller sets an equal-aspect window first.
#include <plplot/plstream.h>

#include <span>
#include <vector>

#include "core/corridor.hpp"
#include "core/occupancy_grid.hpp"
#include "panel.hpp"

namespace cp::plots::detail {

/// The map's extent in the world (its corners, the origin's yaw applied).
void addMapExtent(RangeBuilder& x, RangeBuilder& y, const OccupancyGrid& map);
/// The corridor band's extent: every waypoint widened by half its width.
void addCorridorExtent(RangeBuilder& x, RangeBuilder& y, const Corridor& corridor);

/// Occupied cells dark, unknown ones grey (free space stays background), as
/// one filled rectangle per run of equal cells along a row.
void drawOccupancy(plstream& pls, const OccupancyGrid& map);

/// The band (the union of discs of half the local width along the path),
/// its two edges and the path.
void drawCorridor(plstream& pls, const Corridor& corridor);

/// A circle of radius r (m) at c; `fill` paints it.
void drawDisc(plstream& pls, const Vec2& c, double r, PLINT ink, double line_width, bool fill = false);

/// Symbols at the given points (PLplot symbol text, e.g. "#(728)").
void drawSymbols(plstream& pls, std::span<const double> x, std::span<const double> y, PLINT ink, double scale,
                 const char* symbol);

}  // namespace cp::plots::detail
