#pragma once
// Reading the planner's and the corridor's parameters from a scene file's
// `planner:` and `corridor:` mappings (every key optional). Each planner key
// is declared once (key, range, unit, description in planner_config.cpp;
// the default is PlannerParams' member): reading `planner:`, checking a
// PlannerParams built in code (validate) and the table in docs/formats.md
// all come from it.
//   corridor: {mode: fixed | per_waypoint, max_width}
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/planner.hpp"

namespace cp::planning {

using PlannerParamDecl = ParamDecl<PlannerParams>;

/// Every planner declaration, in the order of docs/formats.md's table.
const std::vector<PlannerParamDecl>& plannerParamDecls();
/// The Markdown table of every planner declaration (docs/formats.md).
std::string plannerParamsMarkdownTable();

/// Defaults for absent keys; an unknown key or a bad value throws
/// cp::InputError naming the file and the key.
PlannerParams plannerParamsFromYaml(const cp::YamlReader& planner);
CorridorOptions corridorOptionsFromYaml(const cp::YamlReader& corridor);

}  // namespace cp::planning
