// corridor_push: one executable, one subcommand per job (docs/cli.md).
#include <spdlog/spdlog.h>

#include <iostream>

#include "cli_suggestions.hpp"
#include "command_registry.hpp"
#include "common_options.hpp"
#include "help_formatter.hpp"
#include "core/errors.hpp"

namespace cp::app {
std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace cp::app

namespace {
/// Runs the chosen subcommand, its exceptions turned into exit codes.
int runChosen(const std::vector<std::pair<CLI::App*, cp::app::Runner>>& runners) {
  try {
    for (auto& [cmd, run] : runners)
      if (cmd->parsed()) return run();
  } catch (const cp::InputError& e) {
    spdlog::error("{}", e.what());
    return cp::kExitBadInput;
  } catch (const cp::RuntimeFault& e) {
    spdlog::error("runtime fault: {}", e.what());
    return cp::kExitRuntimeFault;
  } catch (const std::exception& e) {
    spdlog::error("unexpected error: {}", e.what());
    return cp::kExitRuntimeFault;
  }
  return cp::kExitBadInput;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corridor_push: deliver an object by pushing it along a corridor"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "corridor_push 0.1.0");
  // Every option's help shows the value it defaults to, taken from the
  // variable it binds, so no help text repeats a default by hand.
  app.option_defaults()->always_capture_default();
  // Help in words, not parser notation; copied into every subcommand.
  app.formatter(std::make_shared<cp::app::PlainHelpFormatter>());
  std::vector<std::pair<CLI::App*, cp::app::Runner>> runners;
  for (auto& entry : cp::app::commandRegistry()) {
    const std::size_t before = app.get_subcommands({}).size();
    cp::app::Runner run = entry.setup(app);
    const auto subs = app.get_subcommands({});
    if (subs.size() > before) runners.emplace_back(subs.back(), std::move(run));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // A mistyped command or option: name it with the nearest known one.
    if (e.get_exit_code() != 0) {
      const std::string why = cp::app::explainRefusal(app, std::vector<std::string>(argv + 1, argv + argc));
      if (!why.empty()) {
        std::cerr << why << "\n";
        return cp::kExitBadInput;
      }
    }
    const int rc = app.exit(e);
    return rc == 0 ? 0 : cp::kExitBadInput;
  }
  const int rc = runChosen(runners);
  // A command that failed leaves no empty --out folder behind.
  if (rc != cp::kExitOk) cp::app::removeEmptyCreatedOutputs();
  return rc;
}
