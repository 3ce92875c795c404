// Scene loading: each section reaches the module that reads it, and a key
// nobody reads (a typo) is an error naming the file and the key.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "core/errors.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/vision_tracker.hpp"
#include "planning/map_io.hpp"
#include "sim/random_objects.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

std::string embedded() {
  std::ifstream in(std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The embedded scene with `extra` appended (or `from` replaced by `to`),
/// written beside the data so its relative paths still resolve.
std::filesystem::path variant(const std::string& name, const std::string& extra, const std::string& from = "",
                              const std::string& to = "") {
  std::string text = embedded();
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const std::filesystem::path file = std::filesystem::path(CP_SOURCE_DIR) / "data" / ("test_" + name + ".yaml");
  std::ofstream(file) << text << "\n" << extra;
  return file;
}

std::string loadError(const std::filesystem::path& file) {
  try {
    loadScene(file);
  } catch (const InputError& e) {
    std::filesystem::remove(file);
    return e.what();
  }
  std::filesystem::remove(file);
  return "";
}

}  // namespace

TEST(Scene, TheEmbeddedSceneLoadsWithOursAsItsController) {
  const Scene s = loadScene(defaultScenePath());
  EXPECT_EQ(s.skill.type, "ours");
  ASSERT_TRUE(s.goal.has_value());
  EXPECT_DOUBLE_EQ(s.skill.v_max, s.max_speed);
}

TEST(Scene, AMisspelledSectionIsRefusedNamingFileAndKey) {
  const auto file = variant("planer", "planer: {algorithm: RRTstar}\n");
  const std::string e = loadError(file);
  EXPECT_NE(e.find("test_planer.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("planer: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'planner'"), std::string::npos) << e;
}

TEST(Scene, AMisspelledNestedKeyIsRefusedWithItsFullName) {
  const auto file = variant("nested", "", "  control_rate: 30", "  control_rat: 30");
  const std::string e = loadError(file);
  EXPECT_NE(e.find("sim.control_rat: unknown key"), std::string::npos) << e;
  const auto file2 = variant("anchor", "", "{id: 10, size: 0.20, x: 0.45", "{id: 10, sise: 0.20, x: 0.45");
  const std::string e2 = loadError(file2);
  EXPECT_NE(e2.find("tags.anchors[0]"), std::string::npos) << e2;
}

TEST(Scene, OutOfRangeValuesAreRefused) {
  const std::string e = loadError(variant("rate", "", "  control_rate: 30", "  control_rate: 1e-9"));
  EXPECT_NE(e.find("sim.control_rate: must be in [1, 200]"), std::string::npos) << e;
  const std::string e2 = loadError(variant("speed", "", "  max_speed: 0.15", "  max_speed: 1e6"));
  EXPECT_NE(e2.find("robot.max_speed"), std::string::npos) << e2;
}

TEST(Scene, ThePlannerSectionChangesThePlan) {
  const Scene base = loadScene(defaultScenePath());
  const auto file = variant("planner", "planner: {algorithm: rrtstar, time_limit: 0.5}\n");
  const Scene s = loadScene(file);
  std::filesystem::remove(file);
  EXPECT_NE(s.planner.algorithm, base.planner.algorithm);
  const OccupancyGrid map = planning::loadMap(s.map);
  planning::Planner planner(map, s.planner);
  const PlanInfo plan = planOnMap(map, planner, s.robot_radius, s.corridor)(Vec2(1.1, 1.0), *s.goal, 0.2);
  ASSERT_TRUE(plan.plan.has_value());
  std::printf("[measured] planner %s: %.2f m in %.0f ms\n", plan.plan->algorithm.c_str(), plan.plan->path.length(),
              1e3 * plan.plan->planning_time_s);
  EXPECT_EQ(plan.plan->algorithm, "rrtstar");
}

TEST(Scene, TheCorridorSectionCapsTheWidth) {
  const auto file = variant("corridor", "corridor: {max_width: 0.9}\n");
  const Scene s = loadScene(file);
  std::filesystem::remove(file);
  const OccupancyGrid map = planning::loadMap(s.map);
  planning::Planner planner(map, s.planner);
  const PlanInfo plan = planOnMap(map, planner, s.robot_radius, s.corridor)(Vec2(1.1, 1.0), *s.goal, 0.2);
  EXPECT_LE(plan.corridor.width(), 0.9 + 1e-9);
}

TEST(Scene, ThePerceptionSectionReachesTheTracker) {
  // A decision margin no tag reaches: the camera then sees no robot at all.
  const auto strict = variant("perception", "perception: {pose: {min_decision_margin: 1000}}\n");
  const Scene s = loadScene(strict);
  std::filesystem::remove(strict);
  const Scene base = loadScene(defaultScenePath());
  auto room = makeSimulatedRoom(base, true);
  const cv::Mat frame = room->renderer->render(*room->world);
  TickState normal, refused;
  makeVisionTracker(base)->update(frame, 0.0, 0.0, normal);
  makeVisionTracker(s)->update(frame, 0.0, 0.0, refused);
  EXPECT_TRUE(normal.robot_ok);
  EXPECT_FALSE(refused.robot_ok);
}

TEST(Scene, ARandomObjectIsDrawnFromItsSeed) {
  const auto file = variant("random_object", "", "object: large_box", "object: random\n  object_seed: 4");
  const Scene s = loadScene(file);
  std::filesystem::remove(file);
  auto room = makeSimulatedRoom(s, false);
  const sim::ObjectSpec expected = sim::drawRandomObjects(1, 4, s.sim.world).objects.front();
  EXPECT_EQ(room->object->name, expected.name);
  EXPECT_EQ(room->object->name.rfind("s4_0_", 0), 0u) << room->object->name;
  EXPECT_EQ(room->object->mass, expected.mass);
  EXPECT_EQ(room->world->object().bounding_radius, expected.bounding_radius);
  // Another seed, another object; a seed without `random` is refused.
  const auto other = variant("random_object_5", "", "object: large_box", "object: random\n  object_seed: 5");
  const Scene s5 = loadScene(other);
  std::filesystem::remove(other);
  EXPECT_NE(makeSimulatedRoom(s5, false)->object->mass, expected.mass);
  const auto bad = variant("random_object_bad", "", "object: large_box", "object: large_box\n  object_seed: 5");
  try {
    loadScene(bad);
    ADD_FAILURE() << "object_seed without random accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("object_seed"), std::string::npos) << e.what();
  }
  std::filesystem::remove(bad);
}
