// corridor_push eval: the paper's protocol in simulation, for every
// controller, with trials.csv, summary.md and figures (docs/cli.md,
// docs/formats.md); `eval merge` puts the outputs of its shards together.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <thread>

#include "cmd_eval_merge.hpp"
#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/errors.hpp"
#include "eval/protocol.hpp"
#include "eval/sweep.hpp"
#include "eval/sweep_run.hpp"
#include "eval/world_config.hpp"

namespace cp::app {
namespace {

// Declared upper bounds of the count options (the lower bound is 1).
constexpr double kMaxTrials = 1e9;  // per (path, width, object); a sweep streams, so only time limits it
constexpr double kMaxJobs = 256;    // worker threads

struct EvalOptions {
  CommonOptions common;
  eval::SweepOptions sweep;
  std::uint64_t object_seed = 1;  // --objects random:N only
  int trials = 5;
  int jobs = 0;  // 0: all cores
  std::string shard = "1/1";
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
  eval::SweepOptions& s = o->sweep;
  auto* cmd = parent.add_subcommand("eval", "batch evaluation in simulation (the paper's Table I protocol)");
  addCommonOptions(*cmd, o->common, kConfigOption | kOutOption);  // no window to suppress
  cmd->add_option("--controllers", s.controllers, "controllers to compare")->delimiter(',');
  cmd->add_option("--paths", s.paths, "straight,sine")->delimiter(',');
  cmd->add_option("--widths", s.widths, "corridor widths in metres")->delimiter(',');
  cmd->add_option("--objects", s.objects, "all | name,name,... | random:N (N objects drawn, sim/README.md)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return splitNames(text).empty() ? "must be all, random:N or name,name,... (got '" + text + "')"
                                            : std::string();
          },
          "all | NAME,... | random:N"));
  cmd->add_option("--objects-file", s.objects_file, "object set YAML (default data/objects.yaml)");
  CLI::Option* object_seed_opt =
      cmd->add_option("--object-seed", o->object_seed, "seed of --objects random:N (default 1)");
  cmd->add_option("--protocol", s.protocol, "ours (side starts, objects.yaml) | paper (behind starts, 5 trials, objects_paper.yaml)")
      ->check(CLI::IsMember({"ours", "paper"}));
  CLI::Option* trials_opt =
      cmd->add_option("--trials", o->trials, "trials per (path, width, object) (default: the protocol's, 5)")
          ->check(finiteInRange(1, kMaxTrials));
  cmd->add_option("--seed", s.seed, "base seed");
  cmd->add_option("--jobs", o->jobs, "parallel trials (default: all cores)")->check(finiteInRange(1, kMaxJobs));
  cmd->add_option("--shard", o->shard, "run only shard K of N (K/N)");
  cmd->add_option("--sensing", s.sensing, "perfect | noisy | vision (the rendered camera and the real perception)")
      ->check(CLI::IsMember({"perfect", "noisy", "vision"}));
  cmd->add_option("--movers", s.movers,
                  "people walking through each trial: crossing | oncoming | standing | beside | mixed (one of the "
                  "four drawn per trial); default none")
      ->check(CLI::IsMember({"crossing", "oncoming", "standing", "beside", "mixed"}));
  CLI::Option* camera_opt = cmd->add_option(
      "--camera", o->camera,
      "--sensing vision: overhead (default) | onboard (the camera on the robot, data/scene_onboard.yaml's) | both");
  cmd->add_option("--time-limit", o->time_limit, "seconds of simulated time per trial (default: the config's, 240)")
      ->check(finiteInRange(eval::kTimeLimitRange.lo, eval::kTimeLimitRange.hi));
  cmd->add_option("--goal-tolerance", o->goal_tolerance, "metres (default: the config's, 0.1)")
      ->check(finiteInRange(eval::kGoalToleranceRange.lo, eval::kGoalToleranceRange.hi));
  cmd->add_flag("!--no-figures", o->figures, "skip the figures");
  auto merge_run = std::make_shared<Runner>();
  CLI::App* merge_cmd = addEvalMergeCommand(*cmd, *merge_run);
  return [o, cmd, trials_opt, camera_opt, object_seed_opt, merge_cmd, merge_run]() -> int {
    if (merge_cmd->parsed()) {
      // The merged sweep is the shards' (their sweep.yaml): an eval option would be ignored.
      for (const CLI::Option* opt : cmd->get_options())
        if (opt->count() > 0)
          throw InputError("eval merge: " + opt->get_name() + " is an option of eval, not of merge (the sweep is "
                           "the shards' sweep.yaml)");
      return (*merge_run)();
    }
    const auto out = prepareOutput(o->common, "eval");
    eval::SweepOptions sweep = o->sweep;
    sweep.config = o->common.config;
    if (trials_opt->count() > 0) sweep.trials = o->trials;
    if (object_seed_opt->count() > 0) sweep.object_seed = o->object_seed;
    if (camera_opt->count() > 0) sweep.camera = o->camera;
    if (o->time_limit > 0) sweep.time_limit = o->time_limit;
    if (o->goal_tolerance > 0) sweep.goal_tolerance = o->goal_tolerance;
    eval::parseShard(o->shard, sweep.shard_index, sweep.shard_count);
    const eval::Sweep built = eval::prepareSweep(sweep);
    eval::SweepRunOptions run;
    run.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    run.figures = o->figures;
    std::printf("%s", eval::runSweep(built, out, run).c_str());
    return kExitOk;
  };
}};

}  // namespace
}  // namespace cp::app
