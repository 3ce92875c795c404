// A simulated camera with latency (the scene's camera.latency): each frame
// reaches the tracker that long after it was taken, stamped with its
// exposure, as a real camera's frame does; so the loop runs on fixes that
// are `latency` old and predicts them forward with odometry.
#include <gtest/gtest.h>

#include <cstdio>

#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/vision_tracker.hpp"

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
}  // namespace cp::pipeline
