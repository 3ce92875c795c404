// The console after the push ended, on the real app: `sim --ui 0 --speed 0
// --ui-linger 300` on the embedded scene (whose corridor is narrower than
// 4 (r_R + r_O): the planner warns) stays up after the push; headless
// Chromium (tests/ui/browser/console_end_check.mjs) finds the end message
// stating what summary.json says, the corridor warning in the log panel and
// the robot link, and takes the screenshot (build/tests/ui/out/console_end.png);
// then Ctrl-C (SIGINT) ends the review and the app exits with the push's
// code. Skipped with the reason where Chromium, node or playwright-core is
// missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "../apps/process.hpp"
#include "browser/browser_check.hpp"

using namespace cp::test;
namespace fs = std::filesystem;

namespace {
fs::path endCheckScript() { return fs::path(CP_SOURCE_DIR) / "tests/ui/browser/console_end_check.mjs"; }
}  // namespace

TEST(ConsoleEnd, AfterThePushTheConsoleStaysUpWithTheSummaryAndTheWarningsUntilCtrlC) {
  if (const auto why = browserMissing()) GTEST_SKIP() << *why;

  const std::string dir = tempDir("ui_console_end");
  // --speed 0: the simulated push runs as fast as the machine goes (no
  // wall-clock pacing in a test); the linger is long enough never to end on
  // its own here: only the SIGINT below ends it.
  const pid_t app = spawn({"sim", "--ui", "0", "--headless", "--no-video", "--speed", "0", "--ui-linger", "300",
                           "--out", dir + "/sim"},
                          dir + "/sim.log");
  const std::string url = waitForConsoleUrl(dir + "/sim.log");
  if (url.empty()) {
    kill(app, SIGKILL);
    waitFor(app);
    FAIL() << "no 'ui: URL' line: " << readFile(dir + "/sim.log");
  }

  const fs::path out = fs::path(CP_BINARY_DIR) / "tests/ui/out";
  fs::create_directories(out);
  const fs::path shot = out / "console_end.png";
  fs::remove(shot);
  std::string output;
  const int script = runEchoed("node " + endCheckScript().string() + " --url " + url + " --chromium " +
                                   chromiumPath() + " --screenshot " + shot.string() +
                                   " --expect-log 'corridor: width' --timeout 240",
                               output);
  // The review is still up after the page saw the end: the process has not exited.
  int status = 0;
  EXPECT_EQ(waitpid(app, &status, WNOHANG), 0) << "the app exited before Ctrl-C: " << readFile(dir + "/sim.log");
  kill(app, SIGINT);
  const int code = waitFor(app);
  const std::string log = readFile(dir + "/sim.log");

  EXPECT_EQ(script, 0) << output;
  EXPECT_NE(log.find("the console stays up"), std::string::npos) << log;
  const auto summary = readJson(dir + "/sim/summary.json");
  EXPECT_EQ(code, summary["delivered"].get<bool>() ? 0 : 1) << log;
  // The page's end message holds summary.json's own numbers.
  char error[32], time[32];
  std::snprintf(error, sizeof error, "final error %.3f m", summary["final_error_m"].get<double>());
  std::snprintf(time, sizeof time, "push time %.1f s", summary["time_s"].get<double>());
  EXPECT_NE(output.find(error), std::string::npos) << output;
  EXPECT_NE(output.find(time), std::string::npos) << output;
  EXPECT_NE(output.find(summary["delivered"].get<bool>() ? "Run ended: Delivered" : "Run ended: Not delivered"),
            std::string::npos)
      << output;
  ASSERT_TRUE(fs::exists(shot)) << shot;
  EXPECT_GT(fs::file_size(shot), 20000u);
}
