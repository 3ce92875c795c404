#pragma once
// corridor_push eval merge OUT SHARD_DIR...: the shards of one sweep put
// together as the whole sweep run at once (eval/merge.hpp, docs/cli.md).
#include <CLI/CLI.hpp>

#include "command_registry.hpp"

namespace cp::app {

/// Adds `merge` under the eval subcommand; `run` is set to its runner. The
/// eval runner hands over to it when `merge` was given.
CLI::App* addEvalMergeCommand(CLI::App& eval_cmd, Runner& run);

}  // namespace cp::app
