#pragma once
// The map one object of a room is planned on: the static map with every
// other object drawn in as an obstacle (its disc grown by a margin, drawn
// as the mover replan draws movers: withMoverDiscs), so the corridor of
// the push keeps clear of them.
#include <vector>

#include "core/moving_obstacles.hpp"
#include "core/occupancy_grid.hpp"

namespace cp::pipeline {

/// `map` with each of `others` (centre and radius) drawn as a disc of its
/// radius plus `margin`; a margin that would reach the pushed object's own
/// disc (a push nudged a neighbour against it) shrinks to what leaves it
/// free by `clearance` (and one cell of `map`, the disc's drawing), so the plan can start where the object lies.
OccupancyGrid mapWithObjects(const OccupancyGrid& map, const std::vector<MovingObstacle>& others, const Vec2& pushed,
                             double pushed_radius, double margin, double clearance);

/// `blocked` (the room's map with its objects drawn in) with every cell
/// closer than `by` to an obstacle of `statics` (the walls, columns and
/// divider alone; the same grid) blocked too: static obstacles grown, the
/// objects not. `blocked` unchanged when the grids differ.
OccupancyGrid withStaticGrown(const OccupancyGrid& blocked, const OccupancyGrid& statics, double by);

}  // namespace cp::pipeline
