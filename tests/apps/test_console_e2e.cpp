// The operator's console on the real app: `sim --ui 0 --hold --headless` on
// the embedded scene, driven in headless Chromium by
// tests/ui/browser/console_check.mjs (playwright-core on the system
// Chromium): the page loads without console errors and shows the map, a goal
// in a wall is refused, a click on the map sets the goal, Start begins the
// push, robot and object move on the page, Stop ends the run (exit 1,
// stopped_by_operator), five viewers at once. Skipped with a message where
// Chromium, node or playwright-core is missing (scripts/setup.sh installs
// them).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <iostream>
#include <regex>

#include "../ui/browser/browser_check.hpp"
#include "process.hpp"

using namespace cp::test;
namespace fs = std::filesystem;


TEST(ConsoleEndToEnd, SimWithUiHoldIsDrivenFromTheBrowserAndStopsOnStop) {
  if (const auto why = browserMissing()) GTEST_SKIP() << *why;

  const std::string dir = tempDir("e2e_console");
  const pid_t app = spawn({"sim", "--ui", "0", "--hold", "--headless", "--no-video", "--out", dir + "/sim"},
                          dir + "/sim.log");
  const std::string url = waitForConsoleUrl(dir + "/sim.log");
  if (url.empty()) {
    kill(app, SIGKILL);
    waitFor(app);
    FAIL() << "no 'ui: URL' line: " << readFile(dir + "/sim.log");
  }
  // (0.02, 2.5) lies in the room's west wall: the app must refuse it.
  const std::string shot = dir + "/console.png";
  std::string output;
  const int script = runEchoed("node " + consoleCheckScript().string() + " --url " + url + " --refused-goal 0.02,2.5 --chromium " +
                               chromiumPath() + " --screenshot " + shot + " --timeout 120 --viewers 5",
                           output);
  if (script != 0) kill(app, SIGINT);  // the page never pressed Stop: end the run
  const int code = waitFor(app);
  EXPECT_EQ(script, 0) << output;
  EXPECT_EQ(code, 1) << readFile(dir + "/sim.log");
  const auto summary = readJson(dir + "/sim/summary.json");
  EXPECT_TRUE(summary["stopped_by_operator"].get<bool>());
  EXPECT_TRUE(fs::exists(shot)) << shot;
  // The last telemetry row is the session's stop: zeros, state "stopped"
  // (the tick before it may still show motion: a Stop can land between a
  // tick's send and the next tick).
  std::istringstream in(readFile(dir + "/sim/telemetry.csv"));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  const std::vector<std::string> c = csvCells(last);
  ASSERT_GT(c.size(), 17u) << last;
  EXPECT_EQ(std::stod(c[15]), 0.0);
  EXPECT_EQ(std::stod(c[16]), 0.0);
  EXPECT_EQ(std::stod(c[17]), 0.0);
  EXPECT_EQ(c[18], "stopped") << last;
  std::printf("[measured] console: script exit %d, app exit %d, push %.1f s simulated, ticks %ld\n", script, code,
              summary["time_s"].get<double>(), summary["ticks"].get<long>());
}
