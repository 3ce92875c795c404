#pragma once
// Options every subcommand shares (docs/cli.md): --config, --out,
// --log-level, --headless.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include "pipeline/console.hpp"
#include "pipeline/scene.hpp"

namespace cp::app {

struct CommonOptions {
  std::string config;
  std::string out;
  std::string log_level = "info";
  bool headless = false;
};

/// Adds the shared options to a subcommand.
void addCommonOptions(CLI::App& cmd, CommonOptions& opts);

/// --ui [HOST:]PORT, --ui-token, --hold: the operator's web console.
void addConsoleOptions(CLI::App& cmd, pipeline::ConsoleSetup& console);

/// Applies --log-level and returns the output directory (created): --out, or
/// out/<subcommand>-<YYYYmmdd-HHMMSS>.
std::filesystem::path prepareOutput(const CommonOptions& opts, const std::string& subcommand);

using pipeline::dataDir;
using pipeline::defaultScenePath;

}  // namespace cp::app
