#pragma once
// Turning an occupancy map into few static rectangles: occupied cells are
// run-length encoded per row, then runs with the same extent in consecutive
// rows are merged into one rectangle. A 40 x 40 m room at 5 cm has a few
// hundred rectangles instead of tens of thousands of cells, which keeps the
// Box2D broad phase (and World construction) cheap.
#include <vector>

#include "core/occupancy_grid.hpp"

namespace cp::sim {

/// Cells [x0, x1) x [y0, y1) of a grid, all blocked.
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int cellCount() const { return (x1 - x0) * (y1 - y0); }
};

/// Rectangles that cover exactly the blocked cells (occupied or unknown) of
/// the grid, without overlap.
std::vector<CellRect> mergeBlockedCells(const OccupancyGrid& grid);

}  // namespace cp::sim
