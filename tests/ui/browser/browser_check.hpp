#pragma once
// What both browser tests need to drive tests/ui/browser/console_check.mjs:
// where Chromium, node and playwright-core are, why a test must skip, and a
// runner that echoes the script's output and returns its exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace cp::test {

inline const std::filesystem::path& consoleCheckScript() {
  static const std::filesystem::path p = std::filesystem::path(CP_SOURCE_DIR) / "tests/ui/browser/console_check.mjs";
  return p;
}

inline std::string chromiumPath() {
  const char* env = std::getenv("CP_CHROMIUM");
  return env ? env : "/usr/bin/chromium";
}

/// Why the browser tests cannot run here, or nullopt when they can.
inline std::optional<std::string> browserMissing() {
  const auto playwright = std::filesystem::path(CP_SOURCE_DIR) / "tests/ui/browser/node_modules/playwright-core";
  if (!std::filesystem::exists(chromiumPath()))
    return "no Chromium at " + chromiumPath() + " (scripts/setup.sh installs chromium)";
  if (std::system("node --version > /dev/null 2>&1") != 0) return "no node on PATH (scripts/setup.sh installs nodejs)";
  if (!std::filesystem::exists(playwright))
    return "no " + playwright.string() + " (scripts/setup.sh runs npm ci in tests/ui/browser)";
  return std::nullopt;
}

/// Runs a shell command, echoes its output, returns its exit code.
inline int runEchoed(const std::string& command, std::string& output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) {
    output += buf.data();
    std::cout << buf.data() << std::flush;
  }
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace cp::test
