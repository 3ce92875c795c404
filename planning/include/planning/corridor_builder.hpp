#pragma once
// The pushing corridor C(Q, w) of the paper (Sec. IV) from a planned path.
#include "core/corridor.hpp"
#include "planning/planner.hpp"

namespace cp::planning {

enum class WidthMode {
  Fixed,        ///< the paper: w = 2 x the smallest clearance along the path
  PerWaypoint,  ///< ours: w_i = 2 x the clearance at waypoint i
};

struct CorridorOptions {
  WidthMode mode = WidthMode::Fixed;
  /// Cap on the width, metres (0 = uncapped): a corridor wider than the robot
  /// needs only invites long shortcuts.
  double max_width = 0.0;
};

/// Builds the corridor. Logs a warning (spdlog) when the width is below
/// 4 (r_R + r_O), where the robot cannot fit beside the object (zeta < 1);
/// throws cp::InputError when the corridor cannot hold the object at all
/// (w <= 2 r_O anywhere), when the plan has no path or a clearance profile of
/// another size, or when a radius is not > 0.
cp::Corridor buildCorridor(const PlanResult& plan, double robot_radius, double object_radius,
                           const CorridorOptions& options = {});

/// "fixed" | "per_waypoint" -> WidthMode; throws cp::InputError naming `where`.
WidthMode parseWidthMode(const std::string& text, const std::string& where);

}  // namespace cp::planning
