// The `eval:` mapping of an eval --config: each world property a
// key with its range, unknown keys and values out of range refused with the
// file and the key named; and the object-only judge on a real trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdio>
#include <fstream>

#include "core/errors.hpp"
#include "eval/protocol.hpp"
#include "eval/world_config.hpp"

using namespace cp;
using namespace cp::eval;
namespace fs = std::filesystem;

namespace {
YamlReader evalSection(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("cp_eval_world_" + name + ".yaml");
  std::ofstream(file) << text;
  return YamlReader::fromFile(file).childOrEmpty("eval");
}
std::string errorOf(const YamlReader& ev) {
  TrialConfig cfg;
  ObjectOverrides o;
  try {
    readEvalSection(ev, cfg, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(EvalWorldConfig, EachPropertyChangesOnlyWhatItNames) {
  TrialConfig cfg;
  ObjectOverrides o;
  readEvalSection(evalSection("ok", "eval:\n  control_dt: 0.05\n  world: {max_linear_accel: 0.3, floor_friction_scale: 1.3}\n"
                                    "  noise: {latency: 0.15}\n  safety: {max_linear_accel: 0.3}\n"
                                    "  objects: {contact_friction: 0.8, easy_axis_ratio: 1.0, patches: false}\n"),
                  cfg, o);
  const TrialConfig def;
  EXPECT_DOUBLE_EQ(cfg.control_dt, 0.05);
  EXPECT_DOUBLE_EQ(cfg.world.max_linear_accel, 0.3);
  EXPECT_DOUBLE_EQ(cfg.world.floor_friction_scale, 1.3);
  EXPECT_DOUBLE_EQ(cfg.world.max_angular_accel, def.world.max_angular_accel);
  EXPECT_DOUBLE_EQ(cfg.noise.latency, 0.15);
  EXPECT_DOUBLE_EQ(cfg.noise.position_sigma, def.noise.position_sigma);
  EXPECT_DOUBLE_EQ(cfg.scene.robot.safety.max_linear_accel, 0.3);
  EXPECT_DOUBLE_EQ(cfg.time_limit, def.time_limit);
  ASSERT_TRUE(o.contact_friction && o.easy_axis_ratio);
  EXPECT_FALSE(o.floor_friction || o.support_spacing);

  std::vector<sim::ObjectSpec> objects(2);
  objects[0].friction.easy_axis_ratio = 0.3;
  objects[1].friction.patches.push_back({});
  applyObjectOverrides(objects, o);
  for (const auto& s : objects) {
    EXPECT_DOUBLE_EQ(s.contact_friction, 0.8);
    EXPECT_DOUBLE_EQ(s.friction.easy_axis_ratio, 1.0);
    EXPECT_TRUE(s.friction.patches.empty());
    EXPECT_DOUBLE_EQ(s.friction.coefficient, sim::FrictionModel{}.coefficient);  // not named: as the file says
  }
}

TEST(EvalWorldConfig, BadKeysAndValuesNameTheFileAndTheKey) {
  const std::string range = errorOf(evalSection("range", "eval: {objects: {contact_friction: 5}}\n"));
  EXPECT_NE(range.find("cp_eval_world_range.yaml"), std::string::npos) << range;
  EXPECT_NE(range.find("eval.objects.contact_friction"), std::string::npos) << range;
  const std::string unknown = errorOf(evalSection("unknown", "eval: {objects: {contact_frictoin: 0.5}}\n"));
  EXPECT_NE(unknown.find("contact_frictoin"), std::string::npos) << unknown;
  const std::string world = errorOf(evalSection("world", "eval: {world: {max_linear_acel: 1}}\n"));
  EXPECT_NE(world.find("max_linear_acel"), std::string::npos) << world;
  const std::string safety = errorOf(evalSection("safety", "eval: {safety: {max_linear_accel: 50}}\n"));
  EXPECT_NE(safety.find("eval.safety.max_linear_accel"), std::string::npos) << safety;
  const std::string top = errorOf(evalSection("top", "eval: {latency: 0.1}\n"));
  EXPECT_NE(top.find("eval.latency"), std::string::npos) << top;
}

TEST(EvalObjectOnlyJudge, ARobotThatLeavesTheCorridorFailsOnlyThePapersCriterion) {
  // The paper-like protocol's cylinder on the sine at w = 1.4 m, the
  // authors' controller, perfect sensing: it delivers, but relocating around
  // the object in the last curve takes the robot's disc past the edge
  // (bench/eval/README.md, why authors falls short of Table I). ~70 s simulated, about a second of CPU.
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects_paper.yaml");
  ProtocolOptions proto;
  proto.controllers = {"authors"};
  proto.paths = {"sine"};
  proto.widths = {1.4};
  proto.objects = {"cylinder"};
  proto.trials = 1;
  proto.seed = 7;
  const auto specs = expandTrials(proto, {"cylinder"});
  ASSERT_EQ(specs.size(), 1u);
  TrialConfig cfg;
  cfg.sensing = "perfect";
  cfg.beside_fraction = protocolPreset("paper").beside_fraction;
  const TrialResult r = runTrial(specs[0], sim::findObject(objects, "cylinder"), cfg);
  std::printf("[measured] authors, sine 1.4, cylinder: delivered %d, violated %d (max %.3f m), object violated %d\n",
              r.delivered, r.corridor_violated, r.max_violation_m, r.object_violated);
  EXPECT_TRUE(r.delivered);
  EXPECT_TRUE(r.corridor_violated);
  EXPECT_FALSE(r.object_violated);
  EXPECT_TRUE(r.successObjectOnly());
}
