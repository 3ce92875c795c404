#pragma once
// The collision monitor's parameters, each declared once (key, default,
// range, unit, description in collision_monitor_params.cpp): the defaults
// of CollisionMonitorParams, the scene's `collision_monitor:` section with
// its ranges, and the table in docs/formats.md all come from it.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"
#include "robot_io/collision_monitor.hpp"

namespace cp::robot_io {

using MonitorParamDecl = ParamDecl<CollisionMonitorParams>;

/// Every declaration, in the order of docs/formats.md's table.
const std::vector<MonitorParamDecl>& monitorParamDecls();

/// Reads `collision_monitor:` (an empty reader: the defaults). Throws
/// cp::InputError naming the file, the key and the value when a number lies
/// outside its declared range. `deceleration` is not a key: the caller sets
/// it from the safety layer's max_linear_accel.
CollisionMonitorParams loadCollisionMonitorParams(const YamlReader& section);

/// The Markdown table of every declaration (docs/formats.md, scene.yaml).
std::string monitorParamsMarkdownTable();

}  // namespace cp::robot_io
