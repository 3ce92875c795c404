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

#include "browser/browser_check.hpp"
#include "fake_session.hpp"

namespace fs = std::filesystem;


TEST(ConsoleBrowser, PageShowsTheSessionTakesAGoalStartsAndStopsWithFiveViewers) {
  if (const auto why = cp::test::browserMissing()) GTEST_SKIP() << *why;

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
  const std::string command = "node " + cp::test::consoleCheckScript().string() + " --url " + server.url() +
                              " --token " + options.token + " --goal 7.5,4.5" +
                              " --refused-goal 5.0,3.1 --chromium " + cp::test::chromiumPath() +
                              " --screenshot " + shot.string() + " --timeout 60 --viewers 5 --movers 1";
  std::string output;
  const int code = cp::test::runEchoed(command, output);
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
