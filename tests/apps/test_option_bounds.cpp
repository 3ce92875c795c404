// Numbers on the command line of eval and run: each finite and within its
// declared range, refused otherwise with exit 2 and a message naming the
// option and the value, before any trial or robot command.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

namespace {

using cp::test::RunResult;
using cp::test::tempDir;

bool mentions(const RunResult& r, const std::string& what) { return r.output.find(what) != std::string::npos; }

/// Runs the app, killing it after `limit_s` (a refusal is immediate; an
/// accepted bad value would run a sweep or wait for a robot).
RunResult runBounded(const std::vector<std::string>& args, const std::string& log, double limit_s = 60.0) {
  const pid_t pid = cp::test::spawn(args, log);
  RunResult r;
  int status = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limit_s) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.code = -1;  // still running: the value was accepted
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.output = cp::test::readFile(log);
  return r;
}

/// A one-trial sweep (perfect sensing, 1 s per trial) with `option value`
/// in place of its own, so an accepted bad value ends quickly too.
std::vector<std::string> cheapEval(const std::string& dir, const std::string& option, const std::string& value) {
  std::map<std::string, std::string> o = {{"--trials", "1"},         {"--sensing", "perfect"}, {"--controllers", "paper"},
                                          {"--paths", "straight"},   {"--widths", "1.8"},      {"--objects", "small_cylinder"},
                                          {"--time-limit", "1"},     {"--jobs", "1"}};
  o[option] = value;
  std::vector<std::string> args = {"eval", "--no-figures", "--out", dir + "/out"};
  for (const auto& [k, v] : o) args.insert(args.end(), {k, v});
  return args;
}

}  // namespace

TEST(OptionBounds, EvalRefusesCountsAndLimitsOutsideTheirRanges) {
  const std::string dir = tempDir("bounds_eval_options");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--time-limit", "0"},      {"--time-limit", "nan"}, {"--time-limit", "1e308"}, {"--jobs", "0"},
      {"--jobs", "-3"},           {"--jobs", "100000"},    {"--trials", "0"},         {"--trials", "-2"},
      {"--goal-tolerance", "0"},  {"--goal-tolerance", "inf"}};
  for (const auto& [option, value] : cases) {
    SCOPED_TRACE(option + " " + value);
    const auto r = runBounded(cheapEval(dir, option, value), dir + "/log.txt");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(mentions(r, option)) << r.output;
    EXPECT_TRUE(mentions(r, value)) << r.output;
  }
  // The edges of the ranges run.
  EXPECT_EQ(runBounded(cheapEval(dir, "--time-limit", "1"), dir + "/edge.txt").code, 0);
}

TEST(OptionBounds, EvalRefusesAnEmptyObjectList) {
  const std::string dir = tempDir("bounds_eval_objects");
  for (const std::string value : {"", ",", " , "}) {
    SCOPED_TRACE("'" + value + "'");
    const auto r = runBounded(cheapEval(dir, "--objects", value), dir + "/log.txt");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(mentions(r, "--objects")) << r.output;
  }
}

TEST(OptionBounds, EvalRefusesCorridorsNarrowerThanTheRobot) {
  const std::string dir = tempDir("bounds_eval_widths");
  // The robot's disc is 0.46 m across (radius 0.23 m): in a 0.1 m corridor
  // it is past the edge from the first tick, whatever the controller does.
  for (const std::string value : {"0.1", "1.8,0.3", "0.459"}) {
    SCOPED_TRACE(value);
    const auto r = runBounded(cheapEval(dir, "--widths", value), dir + "/log.txt");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(mentions(r, "--widths")) << r.output;
    EXPECT_TRUE(mentions(r, "diameter 0.46")) << r.output;
  }
  const auto wide = runBounded(cheapEval(dir, "--widths", "1e9"), dir + "/wide.txt");
  EXPECT_EQ(wide.code, 2) << wide.output;
  EXPECT_TRUE(mentions(wide, "--widths")) << wide.output;
  // Exactly the diameter is a corridor the disc fits in.
  EXPECT_EQ(runBounded(cheapEval(dir, "--widths", "0.46"), dir + "/edge.txt").code, 0);
}

TEST(OptionBounds, RunRefusesANanWait) {
  const std::string dir = tempDir("bounds_run_wait");
  // No robot and no camera are ever reached: the option is refused while
  // the command line is read (the camera path does not exist either).
  for (const std::string value : {"nan", "inf", "-1", "0"}) {
    SCOPED_TRACE(value);
    const auto r = runBounded({"run", "--config", cp::test::scene("short_scene.yaml"), "--wait", value, "--camera",
                               dir + "/no_such_camera.mkv", "--headless", "--no-record", "--out", dir + "/out"},
                              dir + "/log.txt", 20.0);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(mentions(r, "--wait")) << r.output;
    EXPECT_TRUE(mentions(r, value)) << r.output;
  }
}

TEST(OptionBounds, AGoalOffTheMapNamesTheOptionOrTheSceneKey) {
  const std::string dir = tempDir("bounds_goal_off_map");
  // --goal beyond the room (6 x 5 m): refused naming the option and the map
  // before the simulation starts.
  const auto r = runBounded({"sim", "--config", cp::test::scene("short_scene.yaml"), "--sensing", "perfect", "--goal",
                             "50", "3", "--headless", "--out", dir + "/out"},
                            dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "--goal: (50.000, 3.000) is outside the map")) << r.output;
  EXPECT_TRUE(mentions(r, "room.yaml")) << r.output;
  // The scene's own goal off the map names the scene file and its key.
  std::string text = cp::test::readFile(cp::test::scene("short_scene.yaml"));
  const std::string src = std::string(CP_SOURCE_DIR) + "/data/";
  for (std::size_t at; (at = text.find("../../../data/")) != std::string::npos;) text.replace(at, 14, src);
  text.replace(text.find("goal: [2.2, 1.5]"), 16, "goal: [2.2, -7.5]");
  const std::string file = dir + "/off_map.yaml";
  std::ofstream(file) << text;
  const auto s = runBounded({"sim", "--config", file, "--sensing", "perfect", "--headless", "--out", dir + "/out2"},
                            dir + "/log2.txt");
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_TRUE(mentions(s, "off_map.yaml: goal: (2.200, -7.500) is outside the map")) << s.output;
}
