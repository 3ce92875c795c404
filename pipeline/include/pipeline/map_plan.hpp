#pragma once
// The PlanFn of a push on a map: OMPL through planning::Planner, then the
// corridor with the scene's corridor options.
#include "core/occupancy_grid.hpp"
#include "pipeline/push_session.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

/// `map` and `planner` must outlive the returned function.
PlanFn planOnMap(const OccupancyGrid& map, planning::Planner& planner, double robot_radius,
                 const planning::CorridorOptions& corridor);

/// The PlanInfo of `plan` on `map`: its corridor with the scene's options.
PlanInfo planInfoOnMap(const OccupancyGrid& map, planning::PlanResult plan, const Vec2& goal, double robot_radius,
                       double object_radius, const planning::CorridorOptions& corridor);

/// A corridor given in advance (the evaluation's protocol paths).
PlanFn fixedCorridor(const Corridor& corridor, double robot_radius);

}  // namespace cp::pipeline
