// Bad input to the executable: a clear message naming the file or key, exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "process.hpp"

using namespace cp::test;

namespace {
std::string writeScene(const std::string& dir, const std::string& text) {
  const std::string file = dir + "/scene.yaml";
  std::ofstream(file) << text;
  return file;
}
std::string baseScene() { return readFile(scene("short_scene.yaml")); }
std::string absolutise(std::string text) {
  // The copies live elsewhere: make the scene's relative paths absolute.
  const std::string src = std::string(CP_SOURCE_DIR);
  for (const std::string key : {"../../../data/"}) {
    std::size_t pos;
    while ((pos = text.find(key)) != std::string::npos) text.replace(pos, key.size(), src + "/data/");
  }
  return text;
}
}  // namespace

TEST(BadInput, MissingSceneKeyIsNamed) {
  const std::string dir = tempDir("bad_missing_key");
  std::string text = absolutise(baseScene());
  text.replace(text.find("map:"), 4, "mapp:");
  const auto r = run({"sim", "--config", writeScene(dir, text), "--out", dir + "/out"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("scene.yaml: map: missing"), std::string::npos) << r.output;
}

TEST(BadInput, GoalInsideAnObstacleIsRefused) {
  const std::string dir = tempDir("bad_goal");
  // (3.2, 1.0) lies inside the bookshelf of the room.
  const auto r = run({"sim", "--config", scene("short_scene.yaml"), "--sensing", "perfect", "--goal", "3.2", "1.0",
                      "--out", dir + "/out"},
                     dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("goal"), std::string::npos) << r.output;
}

TEST(BadInput, MissingVideoIsNamed) {
  const std::string dir = tempDir("bad_video");
  const auto r = run({"replay", "--config", scene("short_scene.yaml"), "--video", dir + "/nope.mkv", "--out",
                      dir + "/out"},
                     dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("nope.mkv"), std::string::npos) << r.output;
}

TEST(BadInput, EvalRejectsUnknownObjectAndBadWidth) {
  const std::string dir = tempDir("bad_eval");
  auto r = run({"eval", "--objects", "teapot", "--out", dir + "/a"}, dir + "/log1.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("teapot"), std::string::npos) << r.output;
  r = run({"eval", "--widths", "1.6,-1", "--out", dir + "/b"}, dir + "/log2.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("width"), std::string::npos) << r.output;
  r = run({"eval", "--controllers", "magic", "--out", dir + "/c"}, dir + "/log3.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("magic"), std::string::npos) << r.output;
}

TEST(BadInput, EvalRejectsRandomObjectsMisuse) {
  const std::string dir = tempDir("bad_eval_random");
  auto r = run({"eval", "--objects", "random:0", "--out", dir + "/a"}, dir + "/log1.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("random:0"), std::string::npos) << r.output;
  r = run({"eval", "--objects", "random:3", "--objects-file", dir + "/objects.yaml", "--out", dir + "/b"},
          dir + "/log2.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--objects-file"), std::string::npos) << r.output;
  r = run({"eval", "--object-seed", "3", "--out", dir + "/c"}, dir + "/log3.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--object-seed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/b/objects.yaml"));
}

TEST(BadInput, MalformedObjectsFileIsNamed) {
  const std::string dir = tempDir("bad_objects");
  std::ofstream(dir + "/objects.yaml") << "objects:\n  - name: x\n    mass: [1\n";
  const auto r = run({"eval", "--objects-file", dir + "/objects.yaml", "--out", dir + "/out"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("objects.yaml"), std::string::npos) << r.output;
}

// A run into a reused --out that fails must not leave the last run's
// summary.json saying "delivered": the outputs are cleared first.
TEST(BadInput, AFailedRunIntoAReusedOutLeavesNoStaleSummary) {
  const std::string dir = tempDir("reused_out");
  std::filesystem::create_directories(dir + "/out");
  std::ofstream(dir + "/out/summary.json") << "{\"delivered\": true}\n";
  std::ofstream(dir + "/out/telemetry.csv") << "old\n";
  // A goal inside the room's west wall: planning refuses it (bad input).
  const auto r = run({"sim", "--config", scene("short_scene.yaml"), "--sensing", "perfect", "--goal", "0.02", "2.5",
                      "--headless", "--out", dir + "/out"},
                     dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/summary.json")) << "a stale summary claims success";
  EXPECT_NE(readFile(dir + "/out/telemetry.csv"), "old\n");
}
