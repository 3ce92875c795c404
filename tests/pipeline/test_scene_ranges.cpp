// Every number of a scene is finite and within the range declared beside its
// key: a 1e308 or a NaN is refused with the file and the key it sits under
// named (not a neighbour's), and a goal off the map names the file, the key
// and the map.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "pipeline/scene.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

std::string embedded() {
  std::ifstream in(std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The embedded scene with `from` replaced by `to`, written beside the data
/// (its relative paths resolve); the loader's error, "" when it loads.
std::string errorWith(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = embedded();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "";
  text.replace(at, from.size(), to);
  const std::filesystem::path file = std::filesystem::path(CP_SOURCE_DIR) / "data" / ("test_ranges_" + name + ".yaml");
  std::ofstream(file) << text;
  std::string error;
  try {
    loadScene(file);
  } catch (const InputError& e) {
    error = e.what();
  }
  std::filesystem::remove(file);
  return error;
}

struct Case {
  const char* name;
  const char* from;
  const char* to;
  const char* key;  ///< the full key the message must name
};

}  // namespace

TEST(SceneRanges, HugeAndNonFiniteNumbersAreRefusedNamingTheFileAndTheirOwnKey) {
  const Case cases[] = {
      {"robot_tag_size", "size: 0.24", "size: 1e308", "tags.robot.size"},
      {"object_tag_size", "size: 0.16", "size: 1e308", "tags.object.size"},
      {"tiny_tag", "size: 0.16", "size: 1e-9", "tags.object.size"},
      {"tag_height", "height: 0.30", "height: 1e308", "tags.robot.height"},
      {"anchor_size", "{id: 10, size: 0.20", "{id: 10, size: 1e308", "tags.anchors[0].size"},
      {"anchor_x", "x: 5.55, y: 0.45", "x: 1e308, y: 0.45", "tags.anchors[1].x"},
      {"anchor_y_nan", "x: 5.55, y: 0.45", "x: 5.55, y: .nan", "tags.anchors[1].y"},
      {"anchor_y_huge", "x: 5.55, y: 0.45", "x: 5.55, y: -1e308", "tags.anchors[1].y"},
      {"anchor_yaw", "x: 2.50, y: 4.50, yaw: 0.0", "x: 2.50, y: 4.50, yaw: 1e308", "tags.anchors[2].yaw"},
      {"goal_tolerance", "controller: {}", "controller: {goal_tolerance: 1e308}", "controller.goal_tolerance"},
      {"timeout", "controller: {}", "controller: {timeout: 1e308}", "controller.timeout"},
      {"lookahead", "controller: {}", "controller: {max_lookahead: .inf}", "controller.max_lookahead"},
      {"robot_radius_nan", "radius: 0.23", "radius: .nan", "robot.radius"},
      {"planner_inf", "controller: {}", "controller: {}\nplanner: {time_limit: .inf}", "planner.time_limit"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string e = errorWith(c.name, c.from, c.to);
    EXPECT_NE(e.find(std::string("test_ranges_") + c.name + ".yaml: " + c.key + ":"), std::string::npos) << e;
  }
}

TEST(SceneRanges, SimWorldAndPlannerNumbersHaveUpperBoundsToo) {
  const Case cases[] = {
      {"world_mass", "  seed: 1", "  seed: 1\n  world: {robot_mass: 1e308}", "sim.world.robot_mass"},
      {"world_force", "  seed: 1", "  seed: 1\n  world: {max_drive_force: 1e308}", "sim.world.max_drive_force"},
      {"noise_sigma", "  seed: 1", "  seed: 1\n  noise: {position_sigma: 1e308}", "sim.noise.position_sigma"},
      {"render_tile", "  seed: 1", "  seed: 1\n  render: {floor_tile: 1e308}", "sim.render.floor_tile"},
      {"corridor_width", "controller: {}", "controller: {}\ncorridor: {max_width: 1e308}", "corridor.max_width"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string e = errorWith(c.name, c.from, c.to);
    EXPECT_NE(e.find(std::string("test_ranges_") + c.name + ".yaml: " + c.key + ":"), std::string::npos) << e;
  }
  // The planner's checks name the file and the key as well.
  const std::string e = errorWith("planner_time", "controller: {}", "controller: {}\nplanner: {time_limit: 1e308}");
  EXPECT_NE(e.find("test_ranges_planner_time.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("planner.time_limit"), std::string::npos) << e;
  const std::string steps = errorWith("planner_steps", "controller: {}", "controller: {}\nplanner: {smoothing_steps: 100000}");
  EXPECT_NE(steps.find("test_ranges_planner_steps.yaml"), std::string::npos) << steps;
  EXPECT_NE(steps.find("planner.smoothing_steps"), std::string::npos) << steps;
}

TEST(SceneRanges, TheEdgesOfTheDeclaredRangesLoad) {
  EXPECT_EQ(errorWith("edge_tag", "size: 0.24", "size: 2.0"), "");
  EXPECT_EQ(errorWith("edge_goal_tol", "controller: {}", "controller: {goal_tolerance: 2.0}"), "");
  EXPECT_EQ(errorWith("edge_anchor", "x: 5.55, y: 0.45", "x: 5.55, y: -1000"), "");
}

TEST(SceneRanges, AGoalOffTheMapNamesTheFileTheKeyAndTheMap) {
  const std::string e = errorWith("goal_off_map", "goal: [5.2, 3.9]", "goal: [50.0, 3.9]");
  EXPECT_NE(e.find("test_ranges_goal_off_map.yaml: goal: (50.000, 3.900) is outside the map"), std::string::npos) << e;
  EXPECT_NE(e.find("room.yaml"), std::string::npos) << e;
  EXPECT_THROW(requireGoalOnMap(Vec2(-0.5, 1.0), std::string(CP_SOURCE_DIR) + "/data/maps/room.yaml", "--goal"),
               InputError);
  try {
    requireGoalOnMap(Vec2(-0.5, 1.0), std::string(CP_SOURCE_DIR) + "/data/maps/room.yaml", "--goal");
  } catch (const InputError& x) {
    EXPECT_EQ(std::string(x.what()).rfind("--goal: (-0.500, 1.000) is outside the map", 0), 0u) << x.what();
  }
  EXPECT_NO_THROW(requireGoalOnMap(Vec2(5.2, 3.9), std::string(CP_SOURCE_DIR) + "/data/maps/room.yaml", "--goal"));
}

TEST(SceneRanges, SimMoversLoadAndEveryBadValueNamesItsKey) {
  const std::string movers =
      "  seed: 1\n  movers:\n"
      "    - {kind: person, radius: 0.25, start: [3.0, 3.0], start_delay: 1.5, loop: true,\n"
      "       route: [{x: 4.0, y: 3.0, speed: 1.2, pause: 2}, {x: 3.0, y: 3.0}]}\n"
      "    - {kind: robot, start: [5.0, 1.0]}\n";
  EXPECT_EQ(errorWith("movers_ok", "  seed: 1", movers), "");
  {
    std::string text = embedded();
    text.replace(text.find("  seed: 1"), 9, movers);
    const std::filesystem::path file = std::filesystem::path(CP_SOURCE_DIR) / "data" / "test_ranges_movers_load.yaml";
    std::ofstream(file) << text;
    const Scene s = loadScene(file);
    std::filesystem::remove(file);
    ASSERT_EQ(s.sim.movers.size(), 2u);
    const sim::MoverSpec& p = s.sim.movers[0];
    EXPECT_EQ(p.kind, sim::MoverKind::Person);
    EXPECT_DOUBLE_EQ(p.start_delay_s, 1.5);
    EXPECT_TRUE(p.loop);
    ASSERT_EQ(p.route.size(), 2u);
    EXPECT_DOUBLE_EQ(p.route[0].speed, 1.2);
    EXPECT_DOUBLE_EQ(p.route[0].pause_s, 2.0);
    EXPECT_DOUBLE_EQ(p.route[1].position.x(), 3.0);
    EXPECT_EQ(s.sim.movers[1].kind, sim::MoverKind::Robot);
    EXPECT_TRUE(s.sim.movers[1].route.empty());
  }
  const Case cases[] = {
      {"mover_speed", "  seed: 1", "  seed: 1\n  movers: [{start: [3, 3], route: [{x: 4, y: 3, speed: 9}]}]",
       "sim.movers[0].route[0].speed"},
      {"mover_kind", "  seed: 1", "  seed: 1\n  movers: [{kind: ghost, start: [3, 3]}]", "sim.movers[0].kind"},
      {"mover_radius", "  seed: 1", "  seed: 1\n  movers: [{radius: .nan, start: [3, 3]}]", "sim.movers[0].radius"},
      {"mover_start", "  seed: 1", "  seed: 1\n  movers: [{start: [3]}]", "sim.movers[0].start"},
      {"mover_no_start", "  seed: 1", "  seed: 1\n  movers: [{radius: 0.2}]", "sim.movers[0].start"},
      {"mover_pause", "  seed: 1", "  seed: 1\n  movers: [{start: [3, 3], route: [{x: 4, y: 3, pause: -1}]}]",
       "sim.movers[0].route[0].pause"},
      {"mover_loop", "  seed: 1", "  seed: 1\n  movers: [{start: [3, 3], loop: true}]", "sim.movers[0].loop"},
      {"mover_typo", "  seed: 1", "  seed: 1\n  movers: [{start: [3, 3], sped: 1}]", "sim.movers[0].sped"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string e = errorWith(c.name, c.from, c.to);
    EXPECT_NE(e.find(std::string("test_ranges_") + c.name + ".yaml: " + c.key + ":"), std::string::npos) << e;
  }
}
