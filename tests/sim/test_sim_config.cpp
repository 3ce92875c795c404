// The sim's parameters from YAML: keys override defaults; unknown keys and
// bad values name the file and key.
#include <gtest/gtest.h>

#include <set>

#include "core/errors.hpp"
#include "error_message.hpp"
#include "formats_table.hpp"
#include "sim/sim_config.hpp"

using namespace cp;
using namespace cp::sim;

namespace {
YamlReader reader(const std::string& text) { return YamlReader(YAML::Load(text), "scene.yaml", "sim"); }
std::string errorOf(const std::function<void()>& f) { return cp::test::messageOf(f); }
}  // namespace

TEST(SimConfig, KeysOverrideDefaults) {
  const WorldParams p = readWorldParams(reader("{floor_friction_scale: 1.3, robot_radius: 0.2, map_border_walls: false}"));
  EXPECT_EQ(p.floor_friction_scale, 1.3);
  EXPECT_EQ(p.robot_radius, 0.2);
  EXPECT_FALSE(p.map_border_walls);
  EXPECT_EQ(p.robot_mass, WorldParams{}.robot_mass);
  const NoiseParams n = readNoiseParams(reader("{latency: 0.1}"));
  EXPECT_EQ(n.latency, 0.1);
  EXPECT_EQ(n.dropout_prob, NoiseParams{}.dropout_prob);
  const RenderParams r = readRenderParams(reader("{seed: 9, floor_bgr: [10, 20, 30]}"));
  EXPECT_EQ(r.seed, 9u);
  EXPECT_EQ(r.floor_bgr[2], 30.0);
}

TEST(SimConfig, UnknownKeyIsNamedWithTheValidOnes) {
  const std::string msg = errorOf([] { readWorldParams(reader("{floor_friction: 2}")); });
  EXPECT_NE(msg.find("scene.yaml: sim.floor_friction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("floor_friction_scale"), std::string::npos) << msg;
}

TEST(SimConfig, BadValuesAreNamed) {
  EXPECT_NE(errorOf([] { readWorldParams(reader("{robot_radius: -1}")); }).find("robot_radius"), std::string::npos);
  EXPECT_NE(errorOf([] { readWorldParams(reader("{robot_radius: big}")); }).find("sim.robot_radius"),
            std::string::npos);
  EXPECT_NE(errorOf([] { readNoiseParams(reader("{dropout_prob: 2}")); }).find("dropout_prob"), std::string::npos);
  EXPECT_NE(errorOf([] { readRenderParams(reader("{supersampling: 0}")); }).find("sim.supersampling"),
            std::string::npos);
}

TEST(SimConfig, ParamsBuiltInCodeMeetTheDeclaredRanges) {
  // validate() checks a struct built in code (eval's, a test's) against the
  // same declarations a scene is read with: one range per key.
  WorldParams w;
  w.max_speed = 50.0;  // declared [0.01, 10] m/s
  const std::string world_msg = errorOf([&] { validate(w); });
  EXPECT_NE(world_msg.find("sim.world.max_speed: must be in [0.01, 10] m/s (got 50)"), std::string::npos) << world_msg;
  NoiseParams n;
  n.dropout_prob = 1.0;  // within the declared [0, 1], but a target never seen again
  const std::string noise_msg = errorOf([&] { validate(n); });
  EXPECT_NE(noise_msg.find("sim.noise.dropout_prob: must be < 1"), std::string::npos) << noise_msg;
  EXPECT_NO_THROW(validate(WorldParams{}));
  EXPECT_NO_THROW(validate(NoiseParams{}));
}

TEST(SimConfig, TheFormatsTablesAreTheDeclarations) {
  cp::test::expectFormatsTable("sim.world", "worldParamsMarkdownTable", worldParamsMarkdownTable());
  cp::test::expectFormatsTable("sim.noise", "noiseParamsMarkdownTable", noiseParamsMarkdownTable());
  cp::test::expectFormatsTable("sim.render", "renderParamsMarkdownTable", renderParamsMarkdownTable());
}

TEST(SimConfig, EveryDeclaredDefaultLiesInItsRangeAndKeysAreUnique) {
  // A default outside its own range would make the scene that writes the
  // default refused; a key declared twice would read one member twice.
  EXPECT_NO_THROW(checkDeclared(WorldParams{}, worldParamDecls(), "sim.world"));
  EXPECT_NO_THROW(checkDeclared(NoiseParams{}, noiseParamDecls(), "sim.noise"));
  EXPECT_NO_THROW(checkDeclared(RenderParams{}, renderParamDecls(), "sim.render"));
  std::set<std::string> keys;
  for (const auto& d : worldParamDecls()) EXPECT_TRUE(keys.insert(d.key).second) << d.key;
}

TEST(SimConfig, AColourIsThreeComponentsInRange) {
  EXPECT_NE(errorOf([] { readRenderParams(reader("{floor_bgr: [1, 2]}")); }).find("sim.floor_bgr: must be a list of 3"),
            std::string::npos);
  EXPECT_NE(errorOf([] { readRenderParams(reader("{robot_bgr: [1, 2, 300]}")); }).find("sim.robot_bgr: must be in [0, 255] (got 300)"),
            std::string::npos);
}
