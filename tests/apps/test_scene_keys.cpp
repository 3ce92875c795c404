// Every subcommand that reads a scene validates all of it the same way: a
// misspelt key anywhere (here `robot.max_sped`) is bad input (exit 2) whose
// message names the scene file, the key and the nearest known key, whether
// the command pushes (sim, run, eval) or only takes a part of the scene
// (plan, tags, detect, robot status / jog, calibrate floor / on-robot). None of these
// commands reaches a network: the scene names no robot URL, and the scene is
// refused before any frame or robot is asked for.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "process.hpp"

using namespace cp::test;

namespace {

/// The short test scene with its paths made absolute, `from` replaced by
/// `to`, and no robot URL; written to dir/scene.yaml.
std::string sceneWith(const std::string& dir, const std::string& from, const std::string& to) {
  std::string text = readFile(scene("short_scene.yaml"));
  const std::string rel = "../../../data/", abs = std::string(CP_SOURCE_DIR) + "/data/";
  for (std::size_t pos; (pos = text.find(rel)) != std::string::npos;) text.replace(pos, rel.size(), abs);
  for (const std::string url : {"  url: http://127.0.0.1:1\n"}) text.erase(text.find(url), url.size());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string file = dir + "/scene.yaml";
  std::ofstream(file) << text;
  return file;
}

/// A 64 x 64 grey image without tags (binary PGM, which OpenCV reads).
std::string blankImage(const std::string& dir) {
  const std::string file = dir + "/blank.pgm";
  std::ofstream out(file, std::ios::binary);
  out << "P5\n64 64\n255\n" << std::string(64 * 64, '\x80');
  return file;
}

struct Case {
  std::string name;
  std::vector<std::string> args;  ///< after the app; {scene} and {image} and {out} are filled in
};

std::vector<std::string> fill(std::vector<std::string> args, const std::string& scene_file, const std::string& image,
                              const std::string& out) {
  for (auto& a : args) {
    if (a == "{scene}") a = scene_file;
    if (a == "{image}") a = image;
    if (a == "{out}") a = out;
    if (a == "{view}") a = image + ":1.0,1.0,0.0";
  }
  return args;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"sim", {"sim", "--config", "{scene}", "--sensing", "perfect", "--headless", "--out", "{out}"}},
      {"plan", {"plan", "--config", "{scene}", "--start", "1.1", "1.0", "--out", "{out}"}},
      {"tags", {"tags", "--config", "{scene}", "--dpi", "72", "--out", "{out}"}},
      {"detect", {"detect", "--config", "{scene}", "{image}"}},
      {"robot_status", {"robot", "status", "--config", "{scene}"}},
      {"robot_jog", {"robot", "jog", "--config", "{scene}", "--vx", "0.05", "--for", "0.2"}},
      {"calibrate_floor", {"calibrate", "floor", "--config", "{scene}", "--image", "{image}", "--headless", "--out", "{out}"}},
      {"calibrate_on_robot", {"calibrate", "on-robot", "--config", "{scene}", "--view", "{view}", "--out", "{out}"}},
      // The scene is refused before the robot's link or a camera is opened.
      {"run", {"run", "--config", "{scene}", "--headless", "--out", "{out}"}},
      // One trial of one simulated second, should the scene be accepted.
      {"eval", {"eval", "--config", "{scene}", "--controllers", "ours", "--paths", "straight", "--widths", "1.4",
                "--objects", "large_box", "--trials", "1", "--sensing", "perfect", "--time-limit", "1", "--jobs", "1",
                "--no-figures", "--out", "{out}"}},
  };
  return all;
}

class SceneKeys : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(SceneKeys, AMisspeltKeyExits2NamingTheFileTheKeyAndTheSuggestion) {
  const Case& c = GetParam();
  const std::string dir = tempDir("scene_keys_" + c.name);
  const std::string file = sceneWith(dir, "  max_speed: 0.15\n", "  max_speed: 0.15\n  max_sped: 0.2\n");
  const auto r = run(fill(c.args, file, blankImage(dir), dir + "/out"), dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file + ": robot.max_sped: unknown key (did you mean 'max_speed'?)"), std::string::npos)
      << r.output;
}

TEST_P(SceneKeys, AnUnknownTagFamilyExits2NamingTheKey) {
  const Case& c = GetParam();
  const std::string dir = tempDir("scene_family_" + c.name);
  const std::string file = sceneWith(dir, "family: tag36h11", "family: tag36h12");
  const auto r = run(fill(c.args, file, blankImage(dir), dir + "/out"), dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("tags.family"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tag36h12"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(EveryCommand, SceneKeys, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });
