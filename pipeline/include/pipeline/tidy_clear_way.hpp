#pragma once
// Clearing the way in a tidy run: when object i has no corridor among the
// others but has one on the static map, the first other object (along that
// way) whose disc stands in it is pushed to a free spot beside the way, as
// far off it as both radii and 0.35 m (further in steps of 0.25 m), on the
// side where a corridor to it exists.
#include <vector>

#include "core/moving_obstacles.hpp"
#include "pipeline/tidy_context.hpp"

namespace cp::pipeline {

/// Pushes the blocker aside (tidy_push.hpp) and returns true; false when
/// the way is blocked by walls, no object stands in it, or no spot was found.
bool clearWay(TidyContext& c, int i, const Vec2& at, const Vec2& goal, const std::vector<MovingObstacle>& others);

}  // namespace cp::pipeline
