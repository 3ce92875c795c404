// A simulated camera with latency (the scene's camera.latency): each frame
// reaches the tracker that long after it was taken, stamped with its
// exposure, as a real camera's frame does; so the loop runs on fixes that
// are `latency` old and predicts them forward with odometry. And every tick
// carries the movers' picture: the distance sensors, the bumper and (sensing
// modes only) the movers' ground truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/vision_tracker.hpp"
#include "core/errors.hpp"

namespace cp::pipeline {
namespace {

struct Ages {
  int first_fix_tick = -1;  ///< the first tick the object was known
  double age_after = -1.0;  ///< its age at the last tick
};

/// 12 ticks of the embedded scene, standing still, with the overhead
/// camera's latency set to `latency`.
Ages objectAges(double latency) {
  Scene scene = loadScene(std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  scene.overheadCamera()->latency = latency;
  auto room = makeSimulatedRoom(scene, true);
  auto tracker = makeVisionTracker(scene);
  tracker->setBackground(room->renderer->renderBackground());
  SimStateSource source(*room->world, 1.0 / scene.sim.control_rate, room->renderer.get(), nullptr, *tracker);
  source.applySceneCameras(scene);
  Ages a;
  TickState st;
  for (int tick = 0; tick < 12; ++tick) {
    EXPECT_TRUE(source.next(st));
    if (st.object_ok && a.first_fix_tick < 0) a.first_fix_tick = tick;
    a.age_after = st.object_age;
  }
  return a;
}

TEST(SimCameraLatency, FramesArriveLatencyAfterTheirExposureStampedWithIt) {
  const Ages none = objectAges(0.0);
  const Ages late = objectAges(0.1);  // 3 ticks at 30 Hz
  std::printf("[measured] latency 0: object first known at tick %d, age %.4f s; latency 0.1 s: tick %d, age %.4f s\n",
              none.first_fix_tick, none.age_after, late.first_fix_tick, late.age_after);
  EXPECT_EQ(none.first_fix_tick, 0);
  EXPECT_NEAR(none.age_after, 0.0, 1e-6);
  // The first frame (exposed at tick 0) arrives at tick 3; from then on every
  // tick's newest fix is 0.1 s old.
  EXPECT_EQ(late.first_fix_tick, 3);
  EXPECT_NEAR(late.age_after, 0.1, 1e-6);
}

}  // namespace
namespace {

/// The embedded scene with a person standing 0.1 m beside the robot's rim (its left, world +y).
Scene sceneWithAPersonBeside() {
  Scene scene = loadScene(std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  sim::MoverSpec person;
  person.start = scene.sim.robot_start.position() + Vec2(0.0, scene.sim.world.robot_radius + 0.1 + 0.25);
  scene.sim.movers.push_back(person);
  return scene;
}

}  // namespace

TEST(SimMoverPicture, NoisySensingCarriesTheMoversTruthTheRangesAndTheBumper) {
  const Scene scene = sceneWithAPersonBeside();
  auto room = makeSimulatedRoom(scene, false);
  ASSERT_EQ(room->world->movers().size(), 1u) << "the scene's mover is in the world";
  SimStateSource source(*room->world, 1.0 / scene.sim.control_rate, sim::makeNoisySensing(scene.sim.noise, 2));
  source.setMoverNoise(0.01, 5);
  TickState st;
  ASSERT_TRUE(source.next(st));
  ASSERT_TRUE(source.next(st));
  ASSERT_EQ(st.movers.movers.size(), 1u);
  const MovingObstacle& m = st.movers.movers[0];
  const Vec2 truth = room->world->movers()[0].position;
  EXPECT_EQ(m.id, 0);
  EXPECT_NEAR((m.position - truth).norm(), 0.0, 0.05);
  EXPECT_NE(m.position.x(), truth.x()) << "the seeded noise is there";
  EXPECT_DOUBLE_EQ(m.radius, 0.25);
  EXPECT_DOUBLE_EQ(m.stamp, st.t);
  ASSERT_EQ(st.movers.ranges.size(), 9u);
  EXPECT_DOUBLE_EQ(st.movers.ranges_stamp, st.t);
  // Sensor 2 (80 deg) sees the person 10 deg off its centre: 0.112 m.
  EXPECT_NEAR(st.movers.ranges[2].distance, 0.112, 0.01);
  EXPECT_FALSE(st.movers.bumper);
}

TEST(SimMoverPicture, VisionLeavesTheMoversToTheCameraButCarriesTheRanges) {
  const Scene scene = sceneWithAPersonBeside();
  auto room = makeSimulatedRoom(scene, true);
  auto tracker = makeVisionTracker(scene);
  tracker->setBackground(room->renderer->renderBackground());
  SimStateSource source(*room->world, 1.0 / scene.sim.control_rate, room->renderer.get(), nullptr, *tracker);
  TickState st;
  ASSERT_TRUE(source.next(st));
  EXPECT_TRUE(st.movers.movers.empty());
  ASSERT_EQ(st.movers.ranges.size(), 9u);
  EXPECT_LT(st.movers.ranges[2].distance, 0.3);
}

TEST(SimMoverPicture, AMoverOnTheRobotIsRefusedNamingTheSceneAndTheMover) {
  Scene scene = loadScene(std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  sim::MoverSpec person;
  person.start = scene.sim.robot_start.position();
  scene.sim.movers.push_back(person);
  try {
    makeSimulatedRoom(scene, false);
    ADD_FAILURE() << "a mover on the robot was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.yaml: sim.movers[0]:"), std::string::npos) << e.what();
  }
}

}  // namespace cp::pipeline
