#include "eval/sweep.hpp"

#include "eval/mover_scenarios.hpp"

#include <algorithm>
#include <optional>

#include "control/controller_factory.hpp"
#include "control/params.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "eval/oracle_controller.hpp"
#include "eval/sweep_cost.hpp"
#include "eval/sweep_scene.hpp"
#include "eval/vision_rig.hpp"
#include "eval/world_config.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"

namespace cp::eval {

Sweep prepareSweep(const SweepOptions& o) {
  Sweep s;
  s.options = o;
  s.preset = protocolPreset(o.protocol);
  ProtocolOptions& proto = s.protocol;
  proto.controllers = o.controllers;
  proto.paths = o.paths;
  proto.widths = o.widths;
  proto.trials = o.trials ? *o.trials : s.preset.trials;
  proto.seed = o.seed;
  proto.shard_index = o.shard_index;
  proto.shard_count = o.shard_count;
  for (const auto& c : proto.controllers) requireEvalController(c);  // validates names (and knows the oracle)

  TrialConfig& cfg = s.trial;
  ObjectOverrides object_overrides;
  // The --config scene, checked whole as every command checks one; without
  // it the embedded scenes' defaults.
  std::optional<SweepScene> scene;
  if (!o.config.empty()) scene = loadSweepScene(o.config, cfg, object_overrides);
  cfg.sensing = o.sensing;
  if (!o.movers.empty()) validateMoverScenario(o.movers);
  cfg.movers = o.movers;
  if (o.camera && cfg.sensing != "vision")
    throw InputError("--camera: only with --sensing vision (got --sensing " + cfg.sensing + ")");
  // The embedded scenes' tags, perception settings and cameras on every
  // trial (a bad --camera is refused here, exit 2).
  if (cfg.sensing == "vision") {
    const std::string camera = o.camera ? *o.camera : "overhead";
    cfg.vision = scene ? sceneVisionSetup(*scene, camera) : embeddedVisionSetup(camera);
  }
  cfg.beside_fraction = s.preset.beside_fraction;
  if (o.time_limit) cfg.time_limit = *o.time_limit;
  if (o.goal_tolerance) cfg.scene.goal_tolerance = *o.goal_tolerance;
  // The skill's scene defaults for the sweep's judge and speed, as every
  // push gets them (pipeline::sessionSetup derives them again per trial; here
  // for the reports' V_max; the onboard camera's window: runTrial).
  pipeline::applySceneSkillDefaults(cfg.scene.skill, cfg.scene.goal_tolerance, cfg.scene.max_speed);
  requirePositive(cfg.time_limit, "time_limit");
  requirePositive(cfg.scene.goal_tolerance, "goal_tolerance");
  requirePositive(cfg.control_dt, "control_dt");

  // The protocol's object file, --objects-file, or a set drawn in this
  // sweep's world (its feasibility rule: the robot's drive force).
  ObjectChoice choice;
  choice.objects = o.objects;
  choice.objects_file = o.objects_file;
  choice.object_seed = o.object_seed;
  s.chosen = chooseSweepObjects(choice, pipeline::dataDir() / s.preset.objects_file, cfg.world);
  proto.objects = s.chosen.swept;
  s.objects = s.chosen.set;
  applyObjectOverrides(s.objects, object_overrides);
  for (const auto& ob : s.objects) s.names.push_back(ob.name);
  requireWidthsHoldRobot(proto.widths, cfg.world.robot_radius);
  s.plan();  // its checks: trials, widths, paths, shard
  return s;
}

SummaryOptions sweepSummaryOptions(const Sweep& sweep, const ClassTally& classes, std::uint64_t trials) {
  const std::string cameras = sweep.trial.sensing == "vision"
                                  ? visionSetupMarkdown(sweep.trial.vision, pipeline::cameraTiming(sweep.trial.scene))
                                  : "";
  return SummaryOptions{sweep.preset.name, sweep.trial.scene.skill.v_max,
                        cameras + classes.markdown() + costEstimateMarkdown(trials, sweep.trial)};
}

}  // namespace cp::eval
