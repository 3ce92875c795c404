#include "pipeline/tidy_clear_way.hpp"

#include <spdlog/spdlog.h>

#include <limits>

#include "pipeline/tidy_obstacles.hpp"
#include "pipeline/tidy_push.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

bool clearWay(TidyContext& c, int i, const Vec2& at, const Vec2& goal, const std::vector<MovingObstacle>& others) {
  const double r_i = c.world.objectRadius(i);
  Path way;
  try {
    planning::Planner planner(c.room.map, c.scene.planner);
    way = planner.plan(at, goal, r_i).path;
  } catch (const std::exception&) {
    return false;
  }
  auto nearest = [&way](const Vec2& p, std::size_t& index) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t n = 0; n < way.size(); ++n)
      if (const double d = (way[n] - p).norm(); d < best) best = d, index = n;
    return best;
  };
  const MovingObstacle* blocker = nullptr;
  std::size_t at_index = way.size();
  for (const MovingObstacle& o : others) {
    std::size_t n = 0;
    if (nearest(o.position, n) < o.radius + r_i + c.opts.obstacle_margin && n < at_index) blocker = &o, at_index = n;
  }
  if (blocker == nullptr || way.size() < 2) return false;
  const std::size_t a = std::min(at_index, way.size() - 2);
  const Vec2 t = (way[a + 1] - way[a]).normalized();
  const Vec2 normal(-t.y(), t.x());
  const double keep = blocker->radius + r_i + 0.1;
  std::vector<MovingObstacle> rest;  // the room as the blocker's plan sees it: i included
  for (const MovingObstacle& o : others)
    if (o.id != blocker->id) rest.push_back(o);
  MovingObstacle self;
  self.id = i;
  self.position = at;
  self.radius = r_i;
  rest.push_back(self);
  const OccupancyGrid map = mapWithObjects(c.room.map, rest, blocker->position, blocker->radius,
                                           c.opts.obstacle_margin, 2.0 * c.scene.planner.collision_margin);
  planning::Planner planner(map, c.scene.planner);
  for (int step = 0; step < 5; ++step)
    for (const double side : {1.0, -1.0}) {
      const Vec2 spot = way[a] + side * (blocker->radius + r_i + 0.35 + 0.25 * step) * normal;
      std::size_t n = 0;
      if (nearest(spot, n) < keep) continue;
      try {
        planner.plan(blocker->position, spot, blocker->radius);
      } catch (const std::exception&) {
        continue;
      }
      spdlog::info("tidy: {} stands in the way of {}: pushed aside to ({:.2f}, {:.2f})",
                   c.room.objects[static_cast<std::size_t>(blocker->id)].name,
                   c.room.objects[static_cast<std::size_t>(i)].name, spot.x(), spot.y());
      pushObject(c, blocker->id, spot);
      ++c.book.result().ways_cleared;
      return true;
    }
  return false;
}

}  // namespace cp::pipeline
