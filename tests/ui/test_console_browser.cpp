// The console page in a real browser: headless Chromium, driven by
// tests/ui/browser/console_check.mjs (playwright-core), against a
// ConsoleServer fed by the fake session. Skipped, with the reason, when
// Chromium, node or playwright-core is missing (scripts/setup.sh installs them).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "fake_session.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kScript = fs::path(CP_SOURCE_DIR) / "tests/ui/browser/console_check.mjs";
const fs::path kPlaywright = fs::path(CP_SOURCE_DIR) / "tests/ui/browser/node_modules/playwright-core";

std::string chromium() {
  const char* env = std::getenv("CP_CHROMIUM");
  return env ? env : "/usr/bin/chromium";
}

bool haveNode() { return std::system("node --version > /dev/null 2>&1") == 0; }

/// Runs a command, echoes its output, returns its exit code.
int run(const std::string& command, std::string& output) {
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

}  // namespace

TEST(ConsoleBrowser, PageShowsTheSessionTakesAGoalStartsAndStopsWithFiveViewers) {
  if (!fs::exists(chromium()))
    GTEST_SKIP() << "no Chromium at " << chromium() << " (scripts/setup.sh installs chromium)";
  if (!haveNode()) GTEST_SKIP() << "no node on PATH (scripts/setup.sh installs nodejs)";
  if (!fs::exists(kPlaywright))
    GTEST_SKIP() << "no " << kPlaywright << " (scripts/setup.sh runs npm ci in tests/ui/browser)";

  cp::ui::ConsoleOptions options;
  options.token = "browser-test-token";
  cp::ui::ConsoleServer server(options);
  cp::ui::testing::FakeSession session(server);
  server.start();
  session.run();

  const fs::path out = fs::path(CP_BINARY_DIR) / "tests/ui/out";
  fs::create_directories(out);
  const fs::path shot = out / "console.png";
  fs::remove(shot);
  // The goal and the refused goal are in the fake room (10 m x 6 m, one
  // obstacle at x 4.5..5.5, y 2.6..3.6).
  const std::string command = "node " + kScript.string() + " --url " + server.url() +
                              " --token " + options.token + " --goal 7.5,4.5" +
                              " --refused-goal 5.0,3.1 --chromium " + chromium() +
                              " --screenshot " + shot.string() + " --timeout 60 --viewers 5";
  std::string output;
  const int code = run(command, output);
  session.join();
  server.stop();

  EXPECT_EQ(code, 0) << output;
  EXPECT_EQ(session.starts(), 1) << "Start did not reach the app once";
  EXPECT_GE(session.stops(), 1) << "Stop did not reach the app";
  ASSERT_TRUE(session.acceptedGoal());
  EXPECT_NEAR(session.acceptedGoal()->x(), 7.5, 0.05);
  EXPECT_NEAR(session.acceptedGoal()->y(), 4.5, 0.05);
  EXPECT_GT(session.simTime(), 0.0) << "the session never ran after Start";
  EXPECT_TRUE(fs::exists(shot)) << "no screenshot at " << shot;

  // Reported, not asserted (no wall-clock assertions in tests): from the
  // page's Stop handler sending the request to the app's stop callback.
  const std::string key = "\"stop_sent_ms\":";
  const auto at = output.find(key);
  if (at != std::string::npos && session.firstStopEpochMs() > 0) {
    const long long sent = std::stoll(output.substr(at + key.size()));
    std::cout << "stop sent by the page -> onStop: " << session.firstStopEpochMs() - sent
              << " ms\n";
    RecordProperty("stop_sent_to_callback_ms", std::to_string(session.firstStopEpochMs() - sent));
  }
}
