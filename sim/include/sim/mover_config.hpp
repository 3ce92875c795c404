#pragma once
// Reading the movers of a sim section (`movers:`, docs/formats.md): a list
// of people and robots, each with its kind, radius, start, start delay,
// loop and route of {x, y, speed, pause}. Every value's range is declared
// where it is read; an error names the file and the full key
// ("scene.yaml: sim.movers[1].route[0].speed: must be in [0.05, 3] (got 9)").
#include <vector>

#include "core/config.hpp"
#include "sim/mover.hpp"

namespace cp::sim {

/// The list under `key` of `section` (empty when absent).
std::vector<MoverSpec> readMovers(const YamlReader& section, const std::string& key = "movers");

}  // namespace cp::sim
