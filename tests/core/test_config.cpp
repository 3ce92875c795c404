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

TEST(Config, EveryFloatingPointNumberReadMustBeFinite) {
  const auto f = writeTemp("cp_cfg_finite.yaml",
                           "a: .nan\nb: .inf\nc: [1.0, -.inf]\nd: 2.5\nanchors:\n  - {x: 1, y: .nan}\n");
  const YamlReader r = YamlReader::fromFile(f);
  // Whatever the caller checks afterwards: a NaN passes every `v < lo` test.
  for (const std::string key : {"a", "b"}) {
    const std::string msg = messageOf([&] { r.get<double>(key); });
    EXPECT_NE(msg.find("cp_cfg_finite.yaml: " + key + ": must be a finite number"), std::string::npos) << msg;
    EXPECT_NE(messageOf([&] { r.get<double>(key, 1.0); }), "") << key;
    EXPECT_NE(messageOf([&] { r.get<float>(key); }), "") << key;
  }
  EXPECT_NE(messageOf([&] { r.get<std::vector<double>>("c"); }).find("c: must be a finite number"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.get<double>("d"), 2.5);
  // The key of the element that holds it, not a neighbour's.
  const std::string anchor = messageOf([&] { r.sequence("anchors")[0].get<double>("y"); });
  EXPECT_NE(anchor.find("anchors[0].y: must be a finite number"), std::string::npos) << anchor;
}

TEST(Config, RequiredNumbersAndPairsHaveTheirRange) {
  const auto f = writeTemp("cp_cfg_range.yaml", "size: 1e308\nok: 0.5\noffset: [0.1, 7]\nxy: [0.1, 0.2]\n");
  const YamlReader r = YamlReader::fromFile(f);
  EXPECT_NE(messageOf([&] { r.number("size", 0.01, 2.0); }).find("size: must be in [0.01, 2]"), std::string::npos);
  EXPECT_NE(messageOf([&] { r.number("absent", 0.01, 2.0); }).find("absent: missing"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.number("ok", 0.01, 2.0), 0.5);
  EXPECT_NE(messageOf([&] { r.pair("offset", -5.0, 5.0); }).find("offset: must hold numbers in [-5, 5] (got 7)"),
            std::string::npos);
  const auto xy = r.pair("xy", -5.0, 5.0);
  EXPECT_DOUBLE_EQ(xy[1], 0.2);
}
