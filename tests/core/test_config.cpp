#include <gtest/gtest.h>

#include <fstream>

#include "core/config.hpp"
#include "error_message.hpp"

using namespace cp;
using cp::test::messageOf;

namespace {
std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(Config, ErrorsNameFileAndFullKey) {
  const auto f = writeTemp("cp_cfg_a.yaml", "tags:\n  robot: {id: 0, size: big}\n");
  const YamlReader r = YamlReader::fromFile(f);
  const std::string msg = messageOf([&] { r.child("tags").child("robot").get<double>("size"); });
  EXPECT_NE(msg.find("cp_cfg_a.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tags.robot.size"), std::string::npos) << msg;
  const std::string missing = messageOf([&] { r.get<std::string>("map"); });
  EXPECT_NE(missing.find("map: missing"), std::string::npos) << missing;
}

TEST(Config, MalformedYamlAndMissingFileAreInputErrors) {
  const auto f = writeTemp("cp_cfg_b.yaml", "a: [1, 2\n");
  EXPECT_NE(messageOf([&] { loadYamlFile(f); }).find("malformed YAML"), std::string::npos);
  EXPECT_NE(messageOf([&] { loadYamlFile("/nonexistent/x.yaml"); }).find("cannot open"), std::string::npos);
}

TEST(Config, PathsResolveAgainstTheFile) {
  const auto f = writeTemp("cp_cfg_c.yaml", "map: maps/room.yaml\n");
  const YamlReader r = YamlReader::fromFile(f);
  EXPECT_EQ(r.getPath("map"), (f.parent_path() / "maps/room.yaml").lexically_normal());
}

TEST(Config, DefaultsApplyOnlyWhenAbsent) {
  const auto f = writeTemp("cp_cfg_d.yaml", "v: 2.5\nbad: x\n");
  const YamlReader r = YamlReader::fromFile(f);
  EXPECT_DOUBLE_EQ(r.get<double>("v", 1.0), 2.5);
  EXPECT_DOUBLE_EQ(r.get<double>("w", 1.0), 1.0);
  EXPECT_THROW(r.get<double>("bad", 1.0), InputError);
}
