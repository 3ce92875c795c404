#pragma once
// Reading the simulator's parameters from a YAML mapping (e.g. the `sim:`
// section of a scene or eval config). Keys are the field names of
// WorldParams / NoiseParams / RenderParams; every key is optional (the
// default stays), an unknown key is an error (a typo must not silently fall
// back to a default), and every error names the file and the full key.
#include "core/config.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

namespace cp::sim {

WorldParams readWorldParams(const YamlReader& r, const WorldParams& defaults = {});
NoiseParams readNoiseParams(const YamlReader& r, const NoiseParams& defaults = {});
RenderParams readRenderParams(const YamlReader& r, const RenderParams& defaults = {});

}  // namespace cp::sim
