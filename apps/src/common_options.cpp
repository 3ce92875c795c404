#include "common_options.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/logging.hpp"

namespace cp::app {

void addCommonOptions(CLI::App& cmd, CommonOptions& o, unsigned which) {
  if (which & kConfigOption) cmd.add_option("--config", o.config, "scene YAML");
  if (which & kOutOption) cmd.add_option("--out", o.out, "output directory (default out/<subcommand>-<timestamp>)");
  cmd.add_option("--log-level", o.log_level, "trace|debug|info|warn|error");
  if (which & kHeadlessOption) cmd.add_flag("--headless", o.headless, "no window even where a display exists");
}

void addConsoleOptions(CLI::App& cmd, pipeline::ConsoleSetup& c) {
  cmd.add_option("--ui", c.address,
                 "serve the operator's console at [HOST:]PORT (HOST 127.0.0.1 unless given; 0 = any free port)");
  cmd.add_option("--ui-token", c.token, "token every console request must carry (required for a non-loopback HOST)");
  cmd.add_flag("--hold", c.hold, "with --ui: wait for Start on the console (a goal may be clicked first)");
  cmd.add_option("--ui-linger", c.linger_s,
                 "with --ui: seconds the console stays up after the push ended, for review (Ctrl-C ends it; "
                 "default 60 at a terminal, else 0)")
      ->check(finiteInRange(0.0, 86400.0));
}

namespace {
std::vector<std::filesystem::path>& createdOutputs() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}

std::string rangeText(double lo, double hi) {
  std::ostringstream os;
  os << "[" << lo << ", " << hi << "]";
  return os.str();
}
}  // namespace

CLI::Validator finiteInRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < lo || v > hi)
          return "must be a number in " + rangeText(lo, hi) + " (got " + text + ")";
        return {};
      },
      "NUMBER in " + rangeText(lo, hi));
}

void requireOptionInRange(double v, double lo, double hi, const std::string& option) {
  if (std::isfinite(v) && v >= lo && v <= hi) return;
  std::ostringstream msg;
  msg << option << ": must lie in " << rangeText(lo, hi) << " (got " << v << ")";
  throw InputError(msg.str());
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
  // Every level this call creates, so a failed command can take them back.
  std::vector<std::filesystem::path> fresh;
  for (auto p = dir; !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) fresh.push_back(p);
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out: cannot create " + dir.string() + ": " + ec.message());
  auto& created = createdOutputs();
  created.insert(created.end(), fresh.begin(), fresh.end());
  return dir;
}

void removeEmptyCreatedOutputs() {
  for (const auto& p : createdOutputs()) {  // innermost first
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec) && std::filesystem::is_empty(p, ec)) std::filesystem::remove(p, ec);
  }
  createdOutputs().clear();
}

}  // namespace cp::app
