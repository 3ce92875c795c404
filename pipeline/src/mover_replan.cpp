#include "pipeline/mover_replan.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "pipeline/map_plan.hpp"
#include "planning/errors.hpp"

namespace cp::pipeline {

OccupancyGrid withMoverDiscs(const OccupancyGrid& map, const std::vector<MovingObstacle>& movers, double inflation) {
  OccupancyGrid out = map;
  for (const MovingObstacle& m : movers) {
    const double r = m.radius + inflation;
    int cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0;
    out.worldToCell(m.position - Vec2(r, r), cx0, cy0);
    out.worldToCell(m.position + Vec2(r, r), cx1, cy1);
    // An origin turned by its yaw maps the box's corners anywhere: take both orders.
    for (int cy = std::min(cy0, cy1) - 1; cy <= std::max(cy0, cy1) + 1; ++cy)
      for (int cx = std::min(cx0, cx1) - 1; cx <= std::max(cx0, cx1) + 1; ++cx)
        if (out.inBounds(cx, cy) && (out.cellCentre(cx, cy) - m.position).norm() <= r)
          out.cells[static_cast<std::size_t>(cy) * out.width + cx] = 1;
  }
  return out;
}

ReplanFn replanOnMap(const OccupancyGrid& map, const planning::PlannerParams& planner, double robot_radius,
                     const planning::CorridorOptions& corridor, double inflation) {
  return [&map, planner, robot_radius, corridor, inflation](const Vec2& object, const Vec2& goal,
                                                          double object_radius,
                                                          const std::vector<MovingObstacle>& movers)
             -> std::optional<PlanInfo> {
    // The object stopped short of the movers: grow their discs by at most
    // what leaves the object's own disc free where it stands, or the plan
    // could not start there.
    double grow = inflation;
    for (const MovingObstacle& m : movers)
      grow = std::min(grow, (m.position - object).norm() - m.radius - object_radius - 2.0 * planner.collision_margin);
    const OccupancyGrid blocked = withMoverDiscs(map, movers, std::max(0.0, grow));
    try {
      planning::Planner p(blocked, planner);
      // A start the movers' grown discs already reach is moved out first.
      PlanInfo info =
          planInfoOnMap(map, p.replan(object, goal, object_radius), goal, robot_radius, object_radius, corridor);
      spdlog::info("replanned around {} mover(s): {:.2f} m in {:.0f} ms; corridor width {:.2f} m", movers.size(),
                   info.plan->path.length(), info.plan->planning_time_s * 1e3, info.corridor.width());
      return info;
    } catch (const planning::Unreachable& e) {
      spdlog::info("no way around the mover(s): {}", e.what());
    } catch (const InputError& e) {
      spdlog::info("no way around the mover(s): {}", e.what());
    }
    return std::nullopt;
  };
}

}  // namespace cp::pipeline
