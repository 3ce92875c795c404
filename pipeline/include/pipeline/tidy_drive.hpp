#pragma once
// The robot's drive to the next object of a tidy run, before its push: a
// robot the last push left wedged backs out first (robot_backout.hpp), then
// one farther than 0.5 m from the object drives to a staging point 0.15 m
// behind it (robot_travel.hpp) on a path planned for its disc around the
// walls and every object. No such way: the push's approach starts from
// wherever the robot is.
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
void driveToObject(TidyContext& c, StateSource& source, robot_io::Driver& driver, robot_io::SafetyLayer& safety,
                   const OccupancyGrid& blocked, int i, const Vec2& at, const Path& object_path, double speed);

}  // namespace cp::pipeline
