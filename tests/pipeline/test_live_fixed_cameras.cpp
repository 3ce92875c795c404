// The live state source (CameraStateSource, as `run` uses it) with two
// fixed cameras: the overhead one paces the loop, a wall camera is read
// beside it (addFixedCamera) and its frames reach the tracker's wall camera.
// The cameras are the simulator's renderers behind the FrameSource
// interface, on a world standing still, each frame stamped on the monotonic
// clock; the assertions are on what the frames show, not on how fast.
#include <gtest/gtest.h>

#include "core/clock.hpp"
#include "pipeline/camera_state_source.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/vision_tracker.hpp"
#include "vision_push_harness.hpp"

namespace cp::pipeline {
namespace {

/// The view of `world` now, stamped with the monotonic clock.
class StillCamera : public perception::FrameSource {
 public:
  StillCamera(sim::World& world, sim::OverheadRenderer& renderer) : world_(world), renderer_(renderer) {}
  bool read(perception::Frame& frame) override {
    frame.image = renderer_.render(world_);
    frame.stamp = monotonicNow();
    frame.index = index_++;
    return true;
  }
  std::string describe() const override { return "a rendered fixed camera"; }

 private:
  sim::World& world_;
  sim::OverheadRenderer& renderer_;
  int index_ = 0;
};

TEST(LiveFixedCameras, AWallCameraReadBesideTheOverheadOneReachesTheTracker) {
  const Scene scene = testing::withoutCamera(
      loadScene(std::string(CP_SOURCE_DIR) + "/tests/pipeline/data/scene_three_cameras.yaml"), "onboard");
  ASSERT_EQ(scene.fixedCameras().size(), 2u);
  auto room = makeSimulatedRoom(scene, true);
  const std::vector<sim::OverheadRenderer*> renderers = room->fixedRenderers();
  ASSERT_EQ(renderers.size(), 2u);
  auto tracker = makeVisionTracker(scene);
  // The wall camera alone, fed through the fused tracker: its estimates come
  // from the wall camera's frames only.
  Scene wall_only = scene;
  wall_only.cameras = {*scene.fixedCameras()[1]};
  wall_only.object_radius = 0.19;
  auto wall = makeVisionTracker(wall_only);
  tracker->addShadow(*wall);
  StillCamera overhead(*room->world, *renderers[0]), wall_camera(*room->world, *renderers[1]);
  CameraStateSource source(overhead, *tracker, nullptr, nullptr, CameraSourceParams{});
  source.addFixedCamera(&wall_camera, 1, 0.0);
  TickState st;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(source.next(st));
  EXPECT_EQ(tracker->fixedCamera(0).framesProcessed(), 5);
  EXPECT_EQ(tracker->fixedCamera(1).framesProcessed(), 5);
  EXPECT_GT(tracker->fixedCamera(1).screenCounters().accepted, 0);
  TickState w;
  wall->refresh(monotonicNow(), w);
  // (The robot at its start stands 71 degrees off the wall camera's axis,
  // outside its view; the object is in it.)
  ASSERT_TRUE(w.object_ok) << "the wall camera's fixes did not reach its tracker";
  EXPECT_LT((w.object - room->world->objectCentre()).norm(), 0.03);
  EXPECT_FALSE(w.robot_ok);
}

}  // namespace
}  // namespace cp::pipeline
