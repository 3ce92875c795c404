// corridor_push: one executable, one subcommand per job (docs/cli.md).
#include <spdlog/spdlog.h>

#include <iostream>

#include "command_registry.hpp"
#include "core/errors.hpp"

namespace cp::app {
std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace cp::app

int main(int argc, char** argv) {
  CLI::App app{"corridor_push: deliver an object by pushing it along a corridor"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "corridor_push 0.1.0");
  // Every option's help shows the value it defaults to, taken from the
  // variable it binds, so no help text repeats a default by hand.
  app.option_defaults()->always_capture_default();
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
    const int rc = app.exit(e);
    return rc == 0 ? 0 : cp::kExitBadInput;
  }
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
