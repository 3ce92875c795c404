#include "common_options.hpp"

#include <chrono>
#include <ctime>

#include "core/errors.hpp"
#include "core/logging.hpp"

namespace cp::app {

void addCommonOptions(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--config", o.config, "scene YAML");
  cmd.add_option("--out", o.out, "output directory (default out/<subcommand>-<timestamp>)");
  cmd.add_option("--log-level", o.log_level, "trace|debug|info|warn|error");
  cmd.add_flag("--headless", o.headless, "no window even where a display exists");
}

std::filesystem::path prepareOutput(const CommonOptions& o, const std::string& subcommand) {
  setupLogging(o.log_level);
  std::filesystem::path dir = o.out;
  if (dir.empty()) {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    dir = std::filesystem::path("out") / (subcommand + "-" + stamp);
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out: cannot create " + dir.string() + ": " + ec.message());
  return dir;
}

}  // namespace cp::app
