// The room sim-server serves from a scene (pipeline::sceneServedRoom): the
// scene's map under the world and its camera, the robot at its start pose,
// and a misspelt key refused like every other scene load.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_server_room.hpp"

using namespace cp;

TEST(SimServerRoom, TheEmbeddedSceneGivesItsMapCameraAndStartPose) {
  const auto file = pipeline::defaultScenePath();
  const pipeline::Scene scene = pipeline::loadScene(file);
  const auto room = pipeline::sceneServedRoom(file, true);
  ASSERT_TRUE(room->world);
  EXPECT_TRUE(room->has_map);
  EXPECT_GT(room->map.width, 0);
  ASSERT_TRUE(room->renderer) << "the embedded scene has an overhead camera";
  EXPECT_NEAR(room->world->robotPose().x, scene.sim.robot_start.x, 1e-6);
  EXPECT_NEAR(room->world->robotPose().y, scene.sim.robot_start.y, 1e-6);
  const auto without_camera = pipeline::sceneServedRoom(file, false);
  EXPECT_FALSE(without_camera->renderer);
  EXPECT_FALSE(without_camera->onboard);
}

TEST(SimServerRoom, AMisspeltSceneKeyIsRefusedNamingIt) {
  std::ifstream in(pipeline::defaultScenePath());
  std::stringstream text;
  text << in.rdbuf();
  const auto file = pipeline::dataDir() / "test_sim_server_room_typo.yaml";
  std::ofstream(file) << text.str() << "\nplanr:\n  algorithm: rrtconnect\n";
  try {
    (void)pipeline::sceneServedRoom(file, false);
    ADD_FAILURE() << "a scene with 'planr:' was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planr"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}
