#include "pipeline/tidy_obstacles.hpp"

#include <algorithm>

#include "pipeline/mover_replan.hpp"
#include "planning/clearance_field.hpp"

namespace cp::pipeline {

OccupancyGrid mapWithObjects(const OccupancyGrid& map, const std::vector<MovingObstacle>& others, const Vec2& pushed,
                             double pushed_radius, double margin, double clearance) {
  OccupancyGrid out = map;
  for (const MovingObstacle& o : others) {
    // Most the disc may reach: drawn in cells, a disc reaches up to a cell
    // further than its radius as the clearance field measures it (a box
    // shoved against the pushed one left its start 1-2 cm short of the
    // planner's clearance: "start too close", box-delivery divider seed 1).
    const double room = (o.position - pushed).norm() - pushed_radius - clearance - map.resolution;
    MovingObstacle disc = o;
    disc.radius = std::max(0.0, std::min(o.radius + margin, room));
    if (disc.radius > 0.0) out = withMoverDiscs(out, {disc}, 0.0);
  }
  return out;
}

OccupancyGrid withStaticGrown(const OccupancyGrid& blocked, const OccupancyGrid& statics, double by) {
  if (blocked.width != statics.width || blocked.height != statics.height || blocked.cells.size() != statics.cells.size())
    return blocked;
  const planning::ClearanceField field(statics);
  OccupancyGrid out = blocked;
  for (int cy = 0; cy < out.height; ++cy)
    for (int cx = 0; cx < out.width; ++cx)
      if (field.cellClearance(cx, cy) < by) out.cells[static_cast<std::size_t>(cy) * out.width + cx] = 1;
  return out;
}

}  // namespace cp::pipeline
