#pragma once
// The files `corridor_push plan` writes (docs/formats.md, "Outputs of `plan`").
#include <filesystem>

#include "core/corridor.hpp"
#include "planning/planner.hpp"

namespace cp::planning {

/// path.csv: header `x,y,clearance`, one row per resampled waypoint.
void writePathCsv(const std::filesystem::path& file, const PlanResult& plan);

/// corridor.json: {"width": w, "widths": [...], "zeta": z, "length_m": L}
/// (`widths` empty for a fixed-width corridor), plus "robot_radius",
/// "object_radius", "algorithm", "planning_time_s" for the record.
void writeCorridorJson(const std::filesystem::path& file, const cp::Corridor& corridor, const PlanResult& plan);

}  // namespace cp::planning
