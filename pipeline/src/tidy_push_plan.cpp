#include "pipeline/tidy_push_plan.hpp"

#include "pipeline/push_legs.hpp"
#include "pipeline/tidy_obstacles.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

namespace {
// Legs per object: a way round the divider has two or three turns; more
// means the object goes round in circles.
constexpr int kMostLegs = 8;
}  // namespace

std::vector<MovingObstacle> otherObjects(TidyContext& c, int i) {
  std::vector<MovingObstacle> others;
  for (int j = 0; j < c.world.objectCount(); ++j)
    if (j != i && !c.world.objectRemoved(j)) {
      MovingObstacle m;
      m.id = j;
      m.position = c.sensing.sensed(j);
      m.radius = c.world.objectRadius(j);
      others.push_back(m);
    }
  return others;
}

std::shared_ptr<OccupancyGrid> mapAmongOthers(const TidyContext& c, const std::vector<MovingObstacle>& others, int i,
                                              const Vec2& at) {
  const double clearance = 2.0 * c.scene.planner.collision_margin;
  return std::make_shared<OccupancyGrid>(mapWithObjects(c.room.map, others, at,
                                                        c.room.objects[static_cast<std::size_t>(i)].radius(),
                                                        c.opts.obstacle_margin, clearance));
}

TidyPushPlan planPush(const TidyContext& c, const OccupancyGrid& blocked, int i, const Vec2& at, const Vec2& goal,
                      bool whole) {
  const double radius = c.room.objects[static_cast<std::size_t>(i)].radius();
  TidyPushPlan p;
  p.target = goal;
  planning::Planner planner(blocked, c.scene.planner);
  planning::PlanResult path = planner.plan(at, goal, radius);
  const std::optional<std::size_t> leg =
      whole || c.book.legs(i) >= kMostLegs ? std::nullopt : firstLegEnd(path.path, LegParams{});
  if (leg) {
    p.target = path.path[*leg];
    path = planUpTo(path, *leg);
  }
  p.plan = planInfoOnMap(blocked, std::move(path), p.target, c.scene.robot_radius, radius, c.scene.corridor);
  return p;
}

}  // namespace cp::pipeline
