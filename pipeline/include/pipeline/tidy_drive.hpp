#pragma once
// The robot's drive to the next object of a tidy run, before its push: a
// robot the last push left wedged backs out first (robot_backout.hpp), then
// one not already at a staging point (within 0.3 m of one) drives to a
// staging point 0.15 m behind it (robot_travel.hpp), however near the
// object it stands (a robot beside the box on its far side, by the
// divider's corner, was held by the range stop on the skill's approach
// round it until the push's timeout) on a path planned for its disc (with 5 cm
// of room where there is) around the walls and every object. A box near a
// wall or a column has its staging point in it: then closer behind it
// (0.08, 0.03 m) or off its line by up to 0.6 rad, the first the robot can
// reach (without them the skill's own approach drove straight at a box
// beside the wall and was held in front of a column until its timeout:
// box-delivery small_columns seed 7). A travel that ran into something
// (bumper) backs out and goes again, once. No way at all: the push's
// approach starts from wherever the robot is.
#include <vector>

#include "core/occupancy_grid.hpp"
#include "core/path.hpp"
#include "pipeline/tick_state.hpp"
#include "pipeline/tidy_context.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline {

/// Drives the robot towards object i lying at `at`, whose push follows
/// `object_path`, at `speed` m/s; `blocked` is the map with the other
/// objects drawn in. An operator's stop stays latched on `safety` (the
/// session then ends at once as stopped); any other stop is cleared.
/// Where the robot may stand to push an object lying at `at` towards
/// `ahead`, best first: behind it, 0.15, 0.08 or 0.03 m clear of its disc
/// (radius `r_o`, the robot's `r_r`), straight behind or turned by 0.3 or
/// 0.6 rad either way.
std::vector<Vec2> stagingPoints(const Vec2& at, const Vec2& ahead, double r_o, double r_r);

void driveToObject(TidyContext& c, StateSource& source, robot_io::Driver& driver, robot_io::SafetyLayer& safety,
                   const OccupancyGrid& blocked, int i, const Vec2& at, const Path& object_path, double speed);

}  // namespace cp::pipeline
