#pragma once
// A long push that turns (round the divider's end, a U of some 12 m; round
// a column) is pushed in legs: the object's planned path is cut where it
// has turned by more than `turn` from the leg's first heading, and each leg
// is an ordinary push to that waypoint. Between legs the robot travels
// round the object to push it along the next leg's heading, instead of the
// skill dragging it through the turn, where the box slid off the robot and
// caught on the divider's end ("no progress", "timeout").
#include <cstddef>
#include <optional>

#include "core/path.hpp"
#include "planning/planner.hpp"

namespace cp::pipeline {

struct LegParams {
  double turn = 0.9;         ///< rad of turn from the leg's first heading that ends it (about 50 degrees)
  double min_leg = 1.0;      ///< m: no leg ends closer to the start than this
  double min_rest = 1.0;     ///< m: no leg ends closer to the path's end than this (that one is pushed whole)
  double heading_span = 0.4; ///< m over which a heading is measured (the path's small wiggles ignored)
};

/// The index of the waypoint where the first leg of `path` ends, or nullopt
/// when the path is pushed whole (it turns less, or is short).
std::optional<std::size_t> firstLegEnd(const Path& path, const LegParams& params);

/// `plan` cut at waypoint `end` (its path and clearances up to and with it).
planning::PlanResult planUpTo(const planning::PlanResult& plan, std::size_t end);

}  // namespace cp::pipeline
