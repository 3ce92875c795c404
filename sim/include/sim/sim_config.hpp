#pragma once
// Reading the simulator's parameters from a YAML mapping (the `sim.world`,
// `sim.noise` and `sim.render` sections of a scene). Each key is declared
// once (key, range, unit, description in sim_config.cpp; the default is the
// struct's member): every key is optional (the default stays), an unknown
// key is an error naming the nearest declared one (a typo must not silently
// fall back to a default), every error names the file and the full key, and
// the tables in docs/formats.md are generated from the same declarations.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

namespace cp::sim {

const std::vector<ParamDecl<WorldParams>>& worldParamDecls();
const std::vector<ParamDecl<NoiseParams>>& noiseParamDecls();
const std::vector<ParamDecl<RenderParams>>& renderParamDecls();
/// The Markdown tables of docs/formats.md (sim.world, sim.noise, sim.render).
std::string worldParamsMarkdownTable();
std::string noiseParamsMarkdownTable();
std::string renderParamsMarkdownTable();

/// `defaults`: the values an absent key keeps (a scene's own robot radius).
WorldParams readWorldParams(const YamlReader& r, const WorldParams& defaults = {});
NoiseParams readNoiseParams(const YamlReader& r, const NoiseParams& defaults = {});
RenderParams readRenderParams(const YamlReader& r, const RenderParams& defaults = {});

}  // namespace cp::sim
