// corridor_push plan: a path and its corridor on a map (docs/cli.md).
// Writes path.csv, corridor.json, plan.png and plan.svg; exit 1 when the goal
// cannot be reached, 2 on bad input.
#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "plan_options.hpp"
#include "core/errors.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/map_io.hpp"
#include "planning/plan_io.hpp"
#include "planning/planner.hpp"
#include "pipeline/scene.hpp"
#include "plots/trajectory_figure.hpp"

namespace {

using cp::app::PlanOptions;

/// Without a scene or an option: the object plan's own default; the robot,
/// the time limit and the seed those a scene without them gets.
constexpr double kObjectRadius = 0.12;  // m
double defaultRobotRadius() { return cp::pipeline::Scene{}.robot_radius; }

/// "(default X)", X from the declaration the command falls back to.
std::string defaultText(double v) {
  std::ostringstream os;
  os << "(default " << v << ")";
  return os.str();
}

int runPlan(const PlanOptions& o) {
  cp::app::checkPlanOptions(o);
  const std::filesystem::path out = cp::app::prepareOutput(o.common, "plan");
  cp::planning::PlannerParams params;
  cp::planning::CorridorOptions corridor_options;
  std::filesystem::path map_file = o.map;
  std::vector<double> goal = o.goal;
  double object_radius = kObjectRadius, robot_radius = defaultRobotRadius();
  if (!o.common.config.empty()) {
    // The one validating load (a misspelt key is refused as by `sim`); the
    // map and the camera files may be missing, --map and --goal override.
    const cp::pipeline::Scene scene = cp::pipeline::loadScene(o.common.config, cp::pipeline::SceneUse::Tool);
    if (map_file.empty()) map_file = scene.map;
    if (goal.empty() && scene.goal) goal = {scene.goal->x(), scene.goal->y()};
    robot_radius = scene.robot_radius;
    object_radius = scene.object_radius.value_or(object_radius);
    params = scene.planner;
    corridor_options = scene.corridor;
  }
  if (map_file.empty()) throw cp::InputError("--map: required (or `map:` in --config)");
  if (o.start.empty()) throw cp::InputError("--start: required");
  if (goal.empty()) throw cp::InputError("--goal: required (or `goal:` in --config)");
  if (cp::app::given(o.object_radius_opt)) object_radius = o.object_radius;
  if (cp::app::given(o.robot_radius_opt)) robot_radius = o.robot_radius;
  if (!o.algorithm.empty()) params.algorithm = o.algorithm;
  if (cp::app::given(o.time_limit_opt)) params.time_limit = o.time_limit;
  if (cp::app::given(o.seed_opt)) params.seed = static_cast<std::uint64_t>(o.seed);
  if (!o.width_mode.empty()) corridor_options.mode = cp::planning::parseWidthMode(o.width_mode, "--width-mode");
  if (cp::app::given(o.max_width_opt)) corridor_options.max_width = params.max_width = o.max_width;
  if (corridor_options.max_width > 0.0 && params.max_width == 0.0) params.max_width = corridor_options.max_width;
  params.validate();

  const cp::OccupancyGrid grid = cp::planning::loadMap(map_file);
  cp::planning::Planner planner(grid, params);
  const cp::Vec2 start(o.start[0], o.start[1]), goal_xy(goal[0], goal[1]);
  cp::planning::PlanResult plan;
  try {
    plan = planner.plan(start, goal_xy, object_radius);
  } catch (const cp::planning::Unreachable& e) {
    spdlog::error("plan: {}", e.what());
    return cp::kExitTaskFailed;
  }
  const cp::Corridor corridor = cp::planning::buildCorridor(plan, robot_radius, object_radius, corridor_options);
  cp::planning::writePathCsv(out / "path.csv", plan);
  cp::planning::writeCorridorJson(out / "corridor.json", corridor, plan);
  cp::plots::writePlanFigure(out / "plan", grid, corridor, start, goal_xy);
  spdlog::info("plan: {:.2f} m path, corridor width {:.3f} m (zeta {:.3f}), {} in {:.1f} ms -> {}",
               corridor.path().length(), corridor.width(), corridor.zeta(), plan.algorithm,
               1e3 * plan.planning_time_s, out.string());
  return cp::kExitOk;
}

cp::app::Registration registration{"plan", [](CLI::App& parent) -> cp::app::Runner {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd = parent.add_subcommand("plan", "plan a path and its pushing corridor on a map");
  cp::app::addCommonOptions(*cmd, opts->common, cp::app::kConfigOption | cp::app::kOutOption);
  // These options override the scene: their variables hold "not given"
  // sentinels, not defaults, so their help states the defaults taken from
  // where they are declared.
  cmd->option_defaults()->always_capture_default(false);
  cmd->add_option("--map", opts->map, "ROS map_server YAML (default: `map:` of --config)");
  cmd->add_option("--start", opts->start, "object start X Y, metres (world frame)")->expected(2);
  cmd->add_option("--goal", opts->goal, "goal X Y, metres (default: `goal:` of --config)")->expected(2);
  opts->object_radius_opt =
      cmd->add_option("--object-radius", opts->object_radius, "object radius, metres, (0, 5] " + defaultText(kObjectRadius));
  opts->robot_radius_opt = cmd->add_option("--robot-radius", opts->robot_radius, "robot radius, metres, (0, 2] " + defaultText(defaultRobotRadius()));
  cmd->add_option("--algorithm", opts->algorithm, "rrtconnect|rrtstar|informedrrtstar|prmstar|bitstar");
  opts->time_limit_opt = cmd->add_option("--time-limit", opts->time_limit, "OMPL time limit, seconds, (0, 600] " + defaultText(cp::planning::PlannerParams{}.time_limit));
  opts->seed_opt = cmd->add_option("--seed", opts->seed, "random seed, >= 0 " + defaultText(static_cast<double>(cp::planning::PlannerParams{}.seed)));
  cmd->add_option("--width-mode", opts->width_mode, "fixed (the paper) | per_waypoint");
  opts->max_width_opt =
      cmd->add_option("--max-width", opts->max_width, "cap on the corridor width, metres, [0, 100] (0 = uncapped)");
  return [opts]() { return runPlan(*opts); };
}};

}  // namespace
