#include "planning/planner_config.hpp"

#include <set>

namespace cp::planning {

namespace {
void rejectUnknownKeys(const cp::YamlReader& yaml, const std::set<std::string>& known) {
  if (!yaml.node().IsMap()) {
    if (yaml.node().IsNull() || !yaml.node().IsDefined()) return;
    yaml.fail("", "must be a mapping");
  }
  for (const auto& kv : yaml.node()) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) yaml.fail(key, "unknown key");
  }
}

/// An optional key into `field`, which keeps its default when the key is absent.
template <typename T>
void read(const cp::YamlReader& yaml, const std::string& key, T& field) {
  field = yaml.get<T>(key, field);
}
}  // namespace

PlannerParams plannerParamsFromYaml(const cp::YamlReader& y) {
  rejectUnknownKeys(y, {"algorithm", "time_limit", "seed", "clearance_weight", "clearance_falloff",
                        "resample_spacing", "max_width", "length_slack", "collision_margin", "max_iterations", "smoothing_steps", "lattice_fallback",
                        "replan_time_limit", "max_escape_distance", "clearance_tolerance", "grid_search_cells", "tighten_spacing", "tighten_passes"});
  PlannerParams p;
  read(y, "algorithm", p.algorithm);
  read(y, "time_limit", p.time_limit);
  read(y, "seed", p.seed);
  read(y, "clearance_weight", p.clearance_weight);
  read(y, "clearance_falloff", p.clearance_falloff);
  read(y, "resample_spacing", p.resample_spacing);
  read(y, "max_width", p.max_width);
  read(y, "length_slack", p.length_slack);
  read(y, "collision_margin", p.collision_margin);
  read(y, "max_iterations", p.max_iterations);
  read(y, "smoothing_steps", p.smoothing_steps);
  read(y, "lattice_fallback", p.lattice_fallback);
  read(y, "replan_time_limit", p.replan_time_limit);
  read(y, "max_escape_distance", p.max_escape_distance);
  read(y, "clearance_tolerance", p.clearance_tolerance);
  read(y, "grid_search_cells", p.grid_search_cells);
  read(y, "tighten_spacing", p.tighten_spacing);
  read(y, "tighten_passes", p.tighten_passes);
  try {
    p.validate();
  } catch (const cp::InputError& e) {
    throw cp::InputError(y.file() + ": " + e.what());
  }
  return p;
}

CorridorOptions corridorOptionsFromYaml(const cp::YamlReader& y) {
  rejectUnknownKeys(y, {"mode", "max_width"});
  CorridorOptions o;
  if (y.has("mode")) o.mode = parseWidthMode(y.get<std::string>("mode"), y.where("mode"));
  // m; 0 = uncapped. 100 m is no corridor a room or a building holds.
  o.max_width = y.number("max_width", o.max_width, 0.0, 100.0);
  return o;
}

}  // namespace cp::planning
