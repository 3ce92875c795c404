// corridor_push eval: the paper's protocol in simulation, for every
// controller, with trials.csv, summary.md and figures (docs/cli.md, docs/formats.md).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "control/controller_factory.hpp"
#include "control/params.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "eval/batch.hpp"
#include "eval/class_tally.hpp"
#include "eval/figures.hpp"
#include "eval/object_choice.hpp"
#include "eval/report.hpp"
#include "eval/vision_rig.hpp"
#include "eval/world_config.hpp"
#include "sim/object_set.hpp"

namespace cp::app {
namespace {

// Declared upper bounds of the count options (the lower bound is 1).
constexpr double kMaxTrials = 1e9;  // per (path, width, object); a sweep streams, so only time limits it
constexpr double kMaxJobs = 256;    // worker threads

struct EvalOptions {
  CommonOptions common;
  std::vector<std::string> controllers{"ours", "paper", "dipole", "lookahead"};
  std::vector<std::string> paths{"straight", "sine"};
  std::vector<double> widths{1.8, 1.6, 1.4, 1.0};
  std::string objects = "all";
  std::string objects_file;
  std::uint64_t object_seed = 1;  // --objects random:N only
  std::string protocol = "ours";
  int trials = 5;
  std::uint64_t seed = 1;
  int jobs = 0;  // 0: all cores
  std::string shard = "1/1";
  std::string sensing = "noisy";
  std::string camera = "overhead";  // --sensing vision: overhead | onboard | both
  double time_limit = 0;      // 0: not given, from config / default (a given value is >= 1)
  double goal_tolerance = 0;  // 0: not given, from config / default (a given value is >= 0.01)
  bool figures = true;
};

/// The names of a comma-separated list, each without surrounding blanks; empty entries dropped.
std::vector<std::string> splitNames(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    const std::size_t b = s.find_first_not_of(" \t", start);
    if (b < comma) out.push_back(s.substr(b, s.find_last_not_of(" \t", comma - 1) + 1 - b));
    start = comma + 1;
  }
  return out;
}

Registration reg{"eval", [](CLI::App& parent) -> Runner {
  auto o = std::make_shared<EvalOptions>();
  auto* cmd = parent.add_subcommand("eval", "batch evaluation in simulation (the paper's Table I protocol)");
  addCommonOptions(*cmd, o->common);
  cmd->add_option("--controllers", o->controllers, "controllers to compare")->delimiter(',');
  cmd->add_option("--paths", o->paths, "straight,sine")->delimiter(',');
  cmd->add_option("--widths", o->widths, "corridor widths in metres")->delimiter(',');
  cmd->add_option("--objects", o->objects, "all | name,name,... | random:N (N objects drawn, sim/README.md)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return splitNames(text).empty() ? "must be all, random:N or name,name,... (got '" + text + "')"
                                            : std::string();
          },
          "all | NAME,... | random:N"));
  cmd->add_option("--objects-file", o->objects_file, "object set YAML (default data/objects.yaml)");
  CLI::Option* object_seed_opt =
      cmd->add_option("--object-seed", o->object_seed, "seed of --objects random:N (default 1)");
  cmd->add_option("--protocol", o->protocol, "ours (side starts, objects.yaml) | paper (behind starts, 5 trials, objects_paper.yaml)")
      ->check(CLI::IsMember({"ours", "paper"}));
  CLI::Option* trials_opt =
      cmd->add_option("--trials", o->trials, "trials per (path, width, object) (default: the protocol's, 5)")
          ->check(finiteInRange(1, kMaxTrials));
  cmd->add_option("--seed", o->seed, "base seed");
  cmd->add_option("--jobs", o->jobs, "parallel trials (default: all cores)")->check(finiteInRange(1, kMaxJobs));
  cmd->add_option("--shard", o->shard, "run only shard K of N (K/N)");
  cmd->add_option("--sensing", o->sensing, "perfect | noisy | vision (the rendered camera and the real perception)")
      ->check(CLI::IsMember({"perfect", "noisy", "vision"}));
  CLI::Option* camera_opt = cmd->add_option(
      "--camera", o->camera,
      "--sensing vision: overhead (default) | onboard (the camera on the robot, data/scene_onboard.yaml's) | both");
  cmd->add_option("--time-limit", o->time_limit, "seconds of simulated time per trial (default: the config's, 240)")
      ->check(finiteInRange(eval::kTimeLimitRange.lo, eval::kTimeLimitRange.hi));
  cmd->add_option("--goal-tolerance", o->goal_tolerance, "metres (default: the config's, 0.1)")
      ->check(finiteInRange(eval::kGoalToleranceRange.lo, eval::kGoalToleranceRange.hi));
  cmd->add_flag("!--no-figures", o->figures, "skip the figures");
  return [o, trials_opt, camera_opt, object_seed_opt]() -> int {
    const auto out = prepareOutput(o->common, "eval");
    eval::ProtocolOptions proto;
    proto.controllers = o->controllers;
    proto.paths = o->paths;
    proto.widths = o->widths;
    const eval::ProtocolPreset preset = eval::protocolPreset(o->protocol);
    proto.trials = trials_opt->count() > 0 ? o->trials : preset.trials;
    proto.seed = o->seed;
    eval::parseShard(o->shard, proto.shard_index, proto.shard_count);
    for (const auto& c : proto.controllers) control::makeController(c, control::SkillParams{});  // validates names

    eval::TrialConfig cfg;
    eval::ObjectOverrides object_overrides;
    if (!o->common.config.empty()) {
      const YamlReader scene = YamlReader::fromFile(o->common.config);
      cfg.skill = control::loadSkillParams(scene.childOrEmpty("controller"));
      // The trial's limits and the world's properties (friction, contact,
      // acceleration limits, sensing noise and latency), docs/formats.md.
      eval::readEvalSection(scene.childOrEmpty("eval"), cfg, object_overrides);
    }
    cfg.sensing = o->sensing;
    if (camera_opt->count() > 0 && cfg.sensing != "vision")
      throw InputError("--camera: only with --sensing vision (got --sensing " + cfg.sensing + ")");
    // The embedded scenes' tags, perception settings and cameras on every
    // trial (a bad --camera is refused here, exit 2).
    if (cfg.sensing == "vision") cfg.vision = eval::embeddedVisionSetup(o->camera);
    cfg.beside_fraction = preset.beside_fraction;
    if (o->time_limit > 0) cfg.time_limit = o->time_limit;
    if (o->goal_tolerance > 0) cfg.goal_tolerance = o->goal_tolerance;
    cfg.skill.goal_tolerance = std::min(cfg.skill.goal_tolerance, eval::kSkillStopFraction * cfg.goal_tolerance);
    requirePositive(cfg.time_limit, "time_limit");
    requirePositive(cfg.goal_tolerance, "goal_tolerance");
    requirePositive(cfg.control_dt, "control_dt");

    // The protocol's object file, --objects-file, or a set drawn in this
    // sweep's world (its feasibility rule: the robot's drive force).
    eval::ObjectChoice choice;
    choice.objects = o->objects;
    choice.objects_file = o->objects_file;
    if (object_seed_opt->count() > 0) choice.object_seed = o->object_seed;
    const eval::SweepObjects chosen = eval::chooseSweepObjects(choice, dataDir() / preset.objects_file, cfg.world);
    proto.objects = chosen.swept;
    std::vector<sim::ObjectSpec> objects = chosen.set;
    eval::applyObjectOverrides(objects, object_overrides);
    std::vector<std::string> names;
    for (const auto& ob : objects) names.push_back(ob.name);
    eval::requireWidthsHoldRobot(proto.widths, cfg.world.robot_radius);
    // Computed trial by trial: a sweep's memory does not grow with --trials.
    const eval::TrialPlan plan(proto, names);
    // The drawn set as drawn (before the config's object overrides, which a
    // rerun with the same --config applies again), once the options passed.
    eval::writeDrawnObjects(chosen, out);
    if (chosen.drawn)
      spdlog::info("eval: drew {} objects (object seed {}), wrote {}", chosen.count, chosen.seed,
                   (out / "objects.yaml").string());

    const int jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    spdlog::info("eval: {} trials ({} controllers), protocol {}, {} jobs, sensing {}{}, shard {}", plan.size(),
                 proto.controllers.size(), preset.name, jobs, cfg.sensing,
                 cfg.sensing == "vision" ? " (camera " + cfg.vision.camera + ")" : std::string(), o->shard);
    const auto t0 = std::chrono::steady_clock::now();
    // Every trial's safety layer says why it stopped: not worth a line each.
    const auto level = spdlog::get_level();
    if (level < spdlog::level::warn) spdlog::set_level(spdlog::level::warn);
    // Each trial goes to trials.csv (flushed) and the tally as it finishes.
    eval::TrialsCsvWriter csv(out / "trials.csv");
    eval::EvalTally tally;
    eval::ClassTally class_tally(objects);
    eval::streamBatch(
        plan, objects, cfg, jobs,
        [&](const eval::TrialResult& r) {
          csv.append(r);
          tally.add(r);
          class_tally.add(r);
        },
        eval::stderrProgressBar());
    spdlog::set_level(level);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double sim_time = tally.simulatedSeconds();
    spdlog::info("eval: {:.1f} s wall for {:.0f} s simulated ({:.0f}x real time over {} jobs)", wall, sim_time,
                 wall > 0 ? sim_time / wall : 0.0, jobs);
    const eval::SummaryOptions summary{preset.name, cfg.skill.v_max, class_tally.markdown()};
    eval::writeSummary(tally, out / "summary.md", summary);
    if (o->figures) eval::writeEvalFigures(plan, tally, objects, cfg, out);
    std::printf("%s", eval::summaryMarkdown(tally, summary).c_str());
    spdlog::info("eval: wrote {}", out.string());
    return kExitOk;
  };
}};

}  // namespace
}  // namespace cp::app
