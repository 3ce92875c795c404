#pragma once
// The scene file's `robot:` section (docs/formats.md) as driver and safety
// parameters. Every key is optional; errors name the file and the full key.
// Each key is declared once (range, unit, description in robot_config.cpp;
// the default is its struct's member): the reading and the tables of
// docs/formats.md ("robot", "robot.rest", "robot.safety") come from it.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"
#include "robot_io/robotino_rest.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::robot_io {

struct RobotConfig {
  std::string driver = "robotino_rest";  ///< robotino_rest | sim | none
  RestParams rest;                       ///< rest.url from robot.url
  SafetyParams safety;                   ///< safety.max_speed from robot.max_speed
};

/// Reads `robot.driver`, `robot.url`, `robot.max_speed`, and the optional
/// `robot.rest:` and `robot.safety:` mappings. Every number is checked
/// against its declared bounds (RestBounds, SafetyBounds: the Robotino's
/// physical limits are hard caps); a value outside, or an undeclared key of
/// rest or safety, throws cp::InputError naming the file and the full key.
/// `robot` is the reader of the `robot` mapping (may be empty).
RobotConfig loadRobotConfig(const YamlReader& robot);

const std::vector<ParamDecl<RestParams>>& restParamDecls();
const std::vector<ParamDecl<SafetyParams>>& safetyParamDecls();
/// The Markdown table of "robot" (driver, max_speed), "rest" or "safety";
/// throws cp::InputError for another name.
std::string robotParamsMarkdownTable(const std::string& section);

}  // namespace cp::robot_io
