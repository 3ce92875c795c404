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

/// Which of the shared options a subcommand takes (--log-level always):
/// each is shown only where it does something.
enum CommonOption : unsigned { kConfigOption = 1, kOutOption = 2, kHeadlessOption = 4, kAllCommonOptions = 7 };

/// Adds the shared options `which` (CommonOption bits) to a subcommand.
void addCommonOptions(CLI::App& cmd, CommonOptions& opts, unsigned which = kAllCommonOptions);

/// --ui [HOST:]PORT, --ui-token, --hold: the operator's web console.
void addConsoleOptions(CLI::App& cmd, pipeline::ConsoleSetup& console);

/// Applies --log-level and returns the output directory (created): --out, or
/// out/<subcommand>-<YYYYmmdd-HHMMSS>.
std::filesystem::path prepareOutput(const CommonOptions& opts, const std::string& subcommand);

/// Removes the folders prepareOutput created in this process that are still
/// empty (innermost first): a command that failed leaves no empty --out
/// folder behind. main() calls it when a command exits non-zero.
void removeEmptyCreatedOutputs();

/// A CLI11 check for a number option: finite and within [lo, hi]
/// (CLI::Range lets NaN through: every comparison with NaN is false).
CLI::Validator finiteInRange(double lo, double hi);

/// InputError "<option>: must lie in [lo, hi] (got v)" unless v is finite
/// and within [lo, hi], for options whose check depends on another value.
void requireOptionInRange(double v, double lo, double hi, const std::string& option);

using pipeline::dataDir;
using pipeline::defaultScenePath;

}  // namespace cp::app
