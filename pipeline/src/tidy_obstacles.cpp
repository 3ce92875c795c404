#include "pipeline/tidy_obstacles.hpp"

#include <algorithm>

#include "pipeline/mover_replan.hpp"

namespace cp::pipeline {

OccupancyGrid mapWithObjects(const OccupancyGrid& map, const std::vector<MovingObstacle>& others, const Vec2& pushed,
                             double pushed_radius, double margin, double clearance) {
  OccupancyGrid out = map;
  for (const MovingObstacle& o : others) {
    const double room = (o.position - pushed).norm() - pushed_radius - clearance;  // most the disc may reach
    MovingObstacle disc = o;
    disc.radius = std::max(0.0, std::min(o.radius + margin, room));
    if (disc.radius > 0.0) out = withMoverDiscs(out, {disc}, 0.0);
  }
  return out;
}

}  // namespace cp::pipeline
