#include "pipeline/map_plan.hpp"

#include <spdlog/spdlog.h>

#include <utility>

namespace cp::pipeline {

PlanFn planOnMap(const OccupancyGrid& map, planning::Planner& planner, double robot_radius,
                 const planning::CorridorOptions& corridor) {
  return [&map, &planner, robot_radius, corridor](const Vec2& object, const Vec2& goal, double object_radius) {
    PlanInfo info =
        planInfoOnMap(map, planner.plan(object, goal, object_radius), goal, robot_radius, object_radius, corridor);
    spdlog::info("planned {:.2f} m with {} in {:.0f} ms; corridor width {:.2f} m, zeta {:.2f}",
                 info.plan->path.length(), info.plan->algorithm, info.plan->planning_time_s * 1e3,
                 info.corridor.width(), info.corridor.zeta());
    return info;
  };
}

PlanInfo planInfoOnMap(const OccupancyGrid& map, planning::PlanResult plan, const Vec2& goal, double robot_radius,
                       double object_radius, const planning::CorridorOptions& corridor) {
  PlanInfo info;
  info.map = &map;
  info.plan = std::move(plan);
  info.corridor = planning::buildCorridor(*info.plan, robot_radius, object_radius, corridor);
  info.goal = goal;
  info.robot_radius = robot_radius;
  info.object_radius = object_radius;
  return info;
}

PlanFn fixedCorridor(const Corridor& corridor, double robot_radius) {
  return [corridor, robot_radius](const Vec2&, const Vec2& goal, double object_radius) {
    PlanInfo info;
    info.corridor = corridor;
    info.goal = goal;
    info.robot_radius = robot_radius;
    info.object_radius = object_radius;
    return info;
  };
}

}  // namespace cp::pipeline
