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
#include "planning/planner.hpp"

namespace cp::pipeline {

/// Every object but `i` still in the room, where it is sensed now (in the
/// world's order), with its radius.
std::vector<MovingObstacle> otherObjects(TidyContext& c, int i);

/// The room's map with `others` drawn in around object i lying at `at`.
std::shared_ptr<OccupancyGrid> mapAmongOthers(const TidyContext& c, const std::vector<MovingObstacle>& others, int i,
                                              const Vec2& at);

/// How far a push's path keeps off walls and static obstacles beyond the
/// object's own disc where the room has that room. The path is pulled taut
/// at the clearance of its narrowest place (often a neighbour beside the
/// way), so round the divider's end (a U) it passed the end at the bare
/// disc's clearance (0.33 m from the corner for the 0.311 m disc), and the
/// box, pushed through the turn, drifted 0.1 m into the inside of the U:
/// its disc into the end (box-delivery divider, 43 of 44 static contacts)
/// or left against it where no push can start. Other objects are not kept
/// off further: they may be nudged, and a way between two of them is often
/// the only one.
struct KeepOff {
  double extra = 0.3;        ///< m beyond the object's radius (the divider's 2 m way round its end keeps 2 x 0.62 m)
  double most_longer = 1.3;  ///< the wider path is taken when at most this many times the bare disc's length
  double min_stretch = 0.5;  ///< m: a shorter stretch with the wider room is not replanned
};

/// The path of a disc of `radius` from `at` to `goal`: the bare disc's path
/// on `planner`'s map, whose stretch from its first to its last waypoint
/// with room on `wider`'s map (the same with the static obstacles grown by
/// `keep.extra`: withStaticGrown) is planned again there, when that fits
/// and the whole is at most `keep.most_longer` times as long. The object
/// leaves and arrives as the bare path does (it may lie close to a wall).
/// Clearances are `planner`'s. Throws as the planner does for the bare path.
planning::PlanResult planKeepingOff(planning::Planner& planner, planning::Planner& wider, const Vec2& at,
                                    const Vec2& goal, double radius, const KeepOff& keep);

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
