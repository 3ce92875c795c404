#pragma once
// Replanning around movers that block the push: the map with each mover's
// disc (grown by a margin) drawn in as an obstacle, planned from where the
// object is now to the goal with the scene's planner settings, and the
// corridor built as for the first plan. nullopt when that map leaves no
// way (the robot then waits for the mover).
#include <functional>
#include <optional>
#include <vector>

#include "core/moving_obstacles.hpp"
#include "core/occupancy_grid.hpp"
#include "pipeline/session_observer.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

/// The session's replan: object, goal, object radius and the movers to go
/// around (their discs as obstacles).
using ReplanFn = std::function<std::optional<PlanInfo>(const Vec2& object, const Vec2& goal, double object_radius,
                                                       const std::vector<MovingObstacle>& movers)>;

/// `map` with every cell whose centre lies within a mover's radius plus
/// `inflation` marked occupied.
OccupancyGrid withMoverDiscs(const OccupancyGrid& map, const std::vector<MovingObstacle>& movers, double inflation);

/// The ReplanFn of a push on a map (`map` must outlive it): a planner of
/// its own per replan, on withMoverDiscs(map, movers, inflation), from the
/// object (moved out along the clearance gradient when it is too close to
/// the mover already) to the goal.
ReplanFn replanOnMap(const OccupancyGrid& map, const planning::PlannerParams& planner, double robot_radius,
                     const planning::CorridorOptions& corridor, double inflation);

}  // namespace cp::pipeline
