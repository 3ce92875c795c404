#pragma once
// Reading the planner's and the corridor's parameters from a scene file's
// `planner:` and `corridor:` mappings (every key optional):
//   planner: {algorithm, time_limit, seed, clearance_weight, clearance_falloff,
//             resample_spacing, max_width, length_slack, collision_margin,
//             max_iterations, smoothing_steps, lattice_fallback, replan_time_limit, max_escape_distance,
//             clearance_tolerance, grid_search_cells,
//             tighten_spacing, tighten_passes}
//   corridor: {mode: fixed | per_waypoint, max_width}
#include "core/config.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/planner.hpp"

namespace cp::planning {

/// Defaults for absent keys; an unknown key or a bad value throws
/// cp::InputError naming the file and the key.
PlannerParams plannerParamsFromYaml(const cp::YamlReader& planner);
CorridorOptions corridorOptionsFromYaml(const cp::YamlReader& corridor);

}  // namespace cp::planning
