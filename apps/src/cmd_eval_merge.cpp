// corridor_push eval merge: the shards' folders checked and put together
// (eval/merge.hpp); the options only.
#include "cmd_eval_merge.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/errors.hpp"
#include "core/logging.hpp"
#include "eval/merge.hpp"

namespace cp::app {

namespace {
struct MergeCliOptions {
  std::string out;
  std::vector<std::string> shards;
  std::string log_level = "info";
  bool figures = true;
};
}  // namespace

CLI::App* addEvalMergeCommand(CLI::App& eval_cmd, Runner& run) {
  auto o = std::make_shared<MergeCliOptions>();
  auto* cmd = eval_cmd.add_subcommand(
      "merge", "put the outputs of eval --shard K/N (one folder each) together as the whole sweep's");
  cmd->add_option("out", o->out, "output folder of the merged sweep")->required();
  cmd->add_option("shards", o->shards, "the shards' output folders (every K of N once, any order)")->required();
  cmd->add_option("--log-level", o->log_level, "trace|debug|info|warn|error");
  cmd->add_flag("!--no-figures", o->figures, "skip the figures");
  run = [o]() -> int {
    setupLogging(o->log_level);
    eval::MergeOptions m;
    m.out = o->out;
    m.figures = o->figures;
    for (const auto& s : o->shards) m.shards.emplace_back(s);
    const eval::MergeOutcome r = eval::mergeShards(m);
    spdlog::info("eval merge: {} trials of {} shards into {} (the shards' trials: {:.1f} CPU-s, {:.3g} per trial)",
                 r.trials, r.shards, o->out, r.cpu_seconds, r.trials ? r.cpu_seconds / r.trials : 0.0);
    std::ifstream summary(std::filesystem::path(o->out) / "summary.md");
    std::ostringstream text;
    text << summary.rdbuf();
    std::printf("%s", text.str().c_str());
    return kExitOk;
  };
  return cmd;
}

}  // namespace cp::app
