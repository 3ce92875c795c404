// End to end in simulation, lockstep (simulated time, seeded world and
// camera noise): the push on tests/pipeline/data/scene_three_cameras.yaml
// (the embedded fused scene plus a wall camera looking obliquely across the
// room) with the three cameras rendered and the real perception in the
// loop, their fixes fused by one StateEstimator. Shadow trackers built from
// the same scene run on the very same frames and odometry: the overhead
// camera alone (1 camera), overhead + onboard (2), and the wall camera
// alone, so every error is measured on one trajectory against the ground
// truth. The wall camera is only a list entry: the tracker and the
// simulator treat it as any fixed camera.
// Cost: ~65 CPU-s on the shared 2-core machine (37.4 s simulated; mostly the
// three renderers, two of them at 30 Hz).
#include <gtest/gtest.h>

#include <cstdio>

#include "pipeline/scene.hpp"
#include "vision_push_harness.hpp"

using namespace cp;
using namespace cp::pipeline;
using namespace cp::pipeline::testing;

namespace {

std::filesystem::path threeCameraScene() {
  return std::filesystem::path(CP_SOURCE_DIR) / "tests/pipeline/data/scene_three_cameras.yaml";
}


}  // namespace

TEST(ThreeCameras, AWallCameraIsFusedWithTheOverheadAndOnboardOnes) {
  const Scene scene = loadScene(threeCameraScene());
  ASSERT_EQ(scene.cameras.size(), 3u);
  ASSERT_EQ(scene.fixedCameras().size(), 2u);
  ASSERT_EQ(scene.cameras[2].name, "wall");
  const std::optional<double> onboard_radius = loadScene(dataDir() / "scene_onboard.yaml").object_radius;
  ASSERT_TRUE(onboard_radius.has_value());
  auto one = makeVisionTracker(withOnlyCamera(scene, "overhead", *onboard_radius));
  auto two = makeVisionTracker(withoutCamera(scene, "wall"));
  auto wall = makeVisionTracker(withOnlyCamera(scene, "wall", *onboard_radius));
  ASSERT_EQ(two->fixedCameraCount(), 1u);
  ASSERT_TRUE(two->hasOnboard());
  ASSERT_EQ(wall->fixedCameraIndex("wall"), 0);
  VisionPushOptions options;
  options.shadows = {one.get(), two.get(), wall.get()};
  const VisionPushOutcome o = runVisionPush(scene, options);

  const PushProbe& p = o.probe;
  ASSERT_EQ(p.shadow_error.size(), 3u);
  ASSERT_EQ(p.shadow_robot_error.size(), 3u);
  std::printf("[measured] three cameras: %s\n", describeEnd(o.result).c_str());
  std::printf("[measured] object estimate error, RMS over the same %d ticks (m): 1 camera (overhead) %.4f, "
              "2 (+ onboard) %.4f, 3 (+ wall) %.4f; the wall camera alone %.4f (max %.4f)\n",
              p.common.n, p.shadow_error[0].rms(), p.shadow_error[1].rms(), p.common.rms(), p.shadow_error[2].rms(),
              p.shadow_error[2].max);
  std::printf("[measured] robot position error, RMS over the same %d ticks (m): 1 camera %.4f, 2 %.4f, 3 %.4f; "
              "the wall camera alone %.4f (max %.4f)\n",
              p.common_robot.n, p.shadow_robot_error[0].rms(), p.shadow_robot_error[1].rms(), p.common_robot.rms(),
              p.shadow_robot_error[2].rms(), p.shadow_robot_error[2].max);
  EXPECT_TRUE(o.result.delivered) << o.result.reason;
  // Most of the push is compared, not a few ticks where all four happen to be valid.
  EXPECT_GT(p.common.n, p.object_error.n * 7 / 10);
  EXPECT_GT(p.common_robot.n, p.robot_error.n * 7 / 10);
  // The wall camera's fixes reach the estimator: alone, it tracks the
  // object and the robot over most of the push (measured: 11.4 mm and
  // 0.5 mm RMS; a tracker without fixes drifts by metres).
  EXPECT_LT(p.shadow_error[2].rms(), 0.03);
  EXPECT_LT(p.shadow_robot_error[2].rms(), 0.003);
  // Three cameras are not worse than the bounds measured (object 2.0 mm,
  // robot 0.5 mm RMS; pipeline/README.md, "Cameras").
  EXPECT_LT(p.common.rms(), 0.005);
  EXPECT_LT(p.common_robot.rms(), 0.003);
}
