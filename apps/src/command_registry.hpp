#pragma once
// Each subcommand lives in its own apps/src/cmd_<name>.cpp and registers
// itself here at static-initialisation time:
//
//   static cp::app::Registration reg{"plan", [](CLI::App& parent) {
//     auto* cmd = parent.add_subcommand("plan", "...");
//     ...
//     return [=]() -> int { ...; return cp::kExitOk; };
//   }};
//
// The setup function declares the options; the returned runner executes the
// command when it was chosen. main() turns exceptions into exit codes.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace cp::app {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App& parent)>;

struct CommandEntry {
  std::string name;
  Setup setup;
};

std::vector<CommandEntry>& commandRegistry();

struct Registration {
  Registration(std::string name, Setup setup) {
    commandRegistry().push_back({std::move(name), std::move(setup)});
  }
};

}  // namespace cp::app
