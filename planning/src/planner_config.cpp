#include "planning/planner_config.hpp"

#include "ompl_setup.hpp"

namespace cp::planning {

namespace {

using P = PlannerParams;

std::vector<PlannerParamDecl> declare() {
  // The upper bounds are far beyond any use (a planning call of 10 minutes,
  // a 100 m corridor, the map of a building) and keep a typo such as 1e308
  // from planning forever.
  constexpr double kMaxSeed = 18446744073709551615.0;  // 2^64 - 1
  static const std::vector<std::string> algorithms = detail::algorithmNames();
  return {
      {"algorithm", &P::algorithm, 0, 0, "", "OMPL planner (rrtconnect stops at its first solution; the others optimise over the whole time_limit)", &algorithms},
      {"time_limit", &P::time_limit, 0, 600, "s", "wall-clock budget of a plan (OMPL gets what stage 1 leaves, at least 5 %)", nullptr, true},
      {"seed", &P::seed, 0, kMaxSeed, "", "OMPL's random numbers: the same seed, map and query give the same path (the scene's default: sim.seed)"},
      {"clearance_weight", &P::clearance_weight, 0, 1e3, "", "weight of clearance against length in the optimising planners' cost (0: shortest valid path)"},
      {"clearance_falloff", &P::clearance_falloff, 0, 100, "m", "clearance beyond c_plan by more than this costs nothing", nullptr, true},
      {"resample_spacing", &P::resample_spacing, 0, 10, "m", "spacing of the output path's points", nullptr, true},
      {"max_width", &P::max_width, 0, 100, "m", "cap on the corridor width sought (0: uncapped)"},
      {"length_slack", &P::length_slack, 0, 100, "", "a path may be this much longer than the shortest to gain clearance (0.09: 9 %)"},
      {"collision_margin", &P::collision_margin, 0, 10, "m", "kept between the object's disc and obstacles"},
      {"max_iterations", &P::max_iterations, 0, kMaxSeed, "", "iteration cap of the OMPL solve (0: none; with it the optimising planners are deterministic)"},
      {"smoothing_steps", &P::smoothing_steps, 0, 1000, "", "rounds of B-spline smoothing after shortcutting, each kept only where the clearance stays"},
      {"lattice_fallback", &P::lattice_fallback, 0, 1, "", "keep stage 1's taut lattice path when it is shorter than OMPL's or OMPL finds none"},
      {"replan_time_limit", &P::replan_time_limit, 0, 600, "s", "budget of a replan during a push", nullptr, true},
      {"max_escape_distance", &P::max_escape_distance, 0, 100, "m", "a replan's start too close to an obstacle is moved out up to this far"},
      {"clearance_tolerance", &P::clearance_tolerance, 0, 10, "m", "precision of stage 1's search for c_plan", nullptr, true},
      {"grid_search_cells", &P::grid_search_cells, 1, 1e8, "", "stage 1 searches a lattice of at most about this many blocks (bounded time on large maps)"},
      {"tighten_spacing", &P::tighten_spacing, 0, 10, "m", "the simplified path is pulled taut with points this far apart", nullptr, true},
      {"tighten_passes", &P::tighten_passes, 0, 1000, "", "times it is pulled taut (0: off)"},
  };
}

}  // namespace

const std::vector<PlannerParamDecl>& plannerParamDecls() {
  static const std::vector<PlannerParamDecl> decls = declare();
  return decls;
}

std::string plannerParamsMarkdownTable() { return declaredMarkdownTable(plannerParamDecls()); }

PlannerParams plannerParamsFromYaml(const cp::YamlReader& y) { return readDeclared(y, plannerParamDecls()); }

CorridorOptions corridorOptionsFromYaml(const cp::YamlReader& y) {
  const YAML::Node& n = y.node();
  if (n && n.IsMap())
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (key == "mode" || key == "max_width") continue;
      const std::string hint = nearestName(key, {"mode", "max_width"});
      y.fail(key, "unknown key" + (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)"));
    }
  CorridorOptions o;
  if (y.has("mode")) o.mode = parseWidthMode(y.get<std::string>("mode"), y.where("mode"));
  // m; 0 = uncapped. 100 m is no corridor a room or a building holds.
  o.max_width = y.number("max_width", o.max_width, 0.0, 100.0);
  return o;
}

}  // namespace cp::planning
