#pragma once
// A box shoved within a robot's width of a wall, a column or the divider's
// end: the robot cannot stand behind it for the push its path begins with
// (every staging point, tidy_drive.hpp, lies in the obstacle), or it lies
// closer to the obstacle than the planner lets a path start ("start too
// close to an obstacle"). Both were lost for good (box-delivery divider
// seeds 1-20: 15 boxes left against the divider's end, "start too close";
// 5 pushes that timed out 6-9 m from the goal, the robot never behind the
// box). A staging leg first pushes the box straight, along the obstacle
// and out from it, in the direction nearest the path's own from which the
// robot fits behind it, to where it has room (0.8 m, or up to 2.4 m for a
// box flush along a face: the robot fits behind it only a few degrees off
// the face, so the room comes slowly; divider seed 5 lost a box 0.28 m
// below the divider's face for want of it); the push is then planned
// from there as every leg's next one is.
#include <optional>

#include "core/path.hpp"
#include "planning/clearance_field.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

struct StagingLegParams {
  double length = 0.8;       ///< m: the leg's shortest straight push
  double most = 2.4;         ///< m: its longest (a shallow leg off a face gains its room slowly)
  double step = 0.0436;      ///< rad between the directions tried (2.5 degrees), nearest the path's first
  double least_lean = 0.035; ///< rad (2 degrees) at least the leg turns away from the nearest obstacle's face
  double robot_room = 0.01;  ///< m the robot's disc keeps from everything at its staging point
  double gained = 0.05;      ///< m the leg's end must have beyond what the bare object needs
};

/// True when the robot (radius `r_r`) fits at one of the staging points
/// behind an object (radius `r_o`) lying at `at` for a push towards
/// `ahead` (stagingPoints), on `field` with `room` to spare.
bool robotFitsBehind(const planning::ClearanceField& field, const Vec2& at, const Vec2& ahead, double r_o,
                     double r_r, double room);

/// The staging leg of an object lying at `at` whose push should head
/// towards `ahead`: the straight path `at` -> `at + l * d` for the
/// direction d nearest (ahead - at) from which the robot fits behind it,
/// leaning at least `least_lean` away from the nearest obstacle, along
/// which the object's disc never comes closer to anything than it
/// is at `at`, ending at the first l from `length` to `most` where it has
/// `need + gained` of room (`need`: the planner's, radius plus margin). Its clearances are `field`'s, at least
/// `need` (a corridor holds the disc). nullopt
/// when no direction has that.
std::optional<planning::PlanResult> stagingLeg(const planning::ClearanceField& field, const Vec2& at,
                                               const Vec2& ahead, double r_o, double r_r, double need,
                                               const StagingLegParams& params);

}  // namespace cp::pipeline
