#pragma once
// The plan of one push of a tidy run: every other object still in the room
// where it is seen now, the map with them drawn in (tidy_obstacles.hpp),
// and the corridor on it to the goal, or to the end of the push's first leg
// when its path turns sharply (push_legs.hpp).
#include <memory>
#include <vector>

#include "core/moving_obstacles.hpp"
#include "core/occupancy_grid.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/tidy_context.hpp"

namespace cp::pipeline {

/// Every object but `i` still in the room, where it is sensed now (in the
/// world's order), with its radius.
std::vector<MovingObstacle> otherObjects(TidyContext& c, int i);

/// The room's map with `others` drawn in around object i lying at `at`.
std::shared_ptr<OccupancyGrid> mapAmongOthers(const TidyContext& c, const std::vector<MovingObstacle>& others, int i,
                                              const Vec2& at);

struct TidyPushPlan {
  PlanInfo plan;
  Vec2 target = Vec2::Zero();  ///< the goal, or the end of the push's first leg
};

/// The corridor of object i from `at` to `goal` on `blocked`; in legs
/// unless `whole` (or the object has had its most legs). Throws
/// planning::Unreachable or InputError as the planner does.
TidyPushPlan planPush(const TidyContext& c, const OccupancyGrid& blocked, int i, const Vec2& at, const Vec2& goal,
                      bool whole);

}  // namespace cp::pipeline
