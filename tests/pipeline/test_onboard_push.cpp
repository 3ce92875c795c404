// End to end in simulation, lockstep (simulated time, seeded world and
// camera noise): the push on data/scene_onboard.yaml with only the camera on
// the robot rendered and the real perception in the loop. Delivered, with
// the object's estimate error measured against the ground truth every tick;
// and with the onboard view blanked for 3 s once the skill relocates, the
// push goes on (the estimate is predicted, the command is not zeroed).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/angles.hpp"
#include "pipeline/scene.hpp"
#include "vision_push_harness.hpp"

using namespace cp;
using namespace cp::pipeline;
using namespace cp::pipeline::testing;

TEST(OnboardPush, OnlyTheCameraOnTheRobotDeliversTheEmbeddedBox) {
  const Scene scene = loadScene(dataDir() / "scene_onboard.yaml");
  ASSERT_NE(scene.onboardCamera(), nullptr);
  ASSERT_EQ(scene.overheadCamera(), nullptr);
  const VisionPushOutcome o = runVisionPush(scene);
  std::printf("[measured] onboard only: %s, mean object estimate error %.4f m over %d ticks\n",
              describeEnd(o.result).c_str(), o.probe.object_error.mean(), o.probe.object_error.n);
  EXPECT_TRUE(o.result.delivered) << o.result.reason;
  EXPECT_LT(o.probe.object_error.mean(), 0.10);
}

TEST(OnboardPush, AThreeSecondAbsenceWhileRelocatingDoesNotStopThePush) {
  Scene scene = loadScene(dataDir() / "scene_onboard.yaml");
  // The robot starts beside the box, 100 deg round from straight behind it
  // (the path leaves the box at 47 deg), turned so that the floor anchor by
  // the door is in view as well as the box: the skill must relocate round
  // the box before its first push. From the scene's own start, straight
  // behind the box, `ours` now pushes without ever relocating, and the
  // absence asked for is one during a relocation.
  scene.sim.robot_start = Pose2{1.518, 0.726, deg2rad(170.0)};
  VisionPushOptions options;
  options.blackout_seconds = 3.0;
  // What the test asks is measured 5 s after the view came back: the push
  // ends there (the rest of it cost a minute of CI and asserted nothing).
  options.stop_when = [](const PushProbe& p) { return p.object_after_return.has_value(); };
  const VisionPushOutcome o = runVisionPush(scene, options);
  const double pushed_after = o.probe.object_at_return && o.probe.object_after_return
                                  ? (*o.probe.object_after_return - *o.probe.object_at_return).norm()
                                  : 0.0;
  std::printf("[measured] onboard, view blanked 3 s from t = %.1f s: %s (%s) after %.1f s, error to the goal %.3f m; "
              "%d of %d blackout ticks sent motion; object pushed %.2f m in the 5 s after the view came back\n",
              o.probe.blackout_from, o.result.stopped_by_operator ? "still pushing, stopped by the test" : o.result.end_state.c_str(),
              o.result.reason.c_str(), o.result.time_s, o.result.final_error_m, o.probe.blackout_moving,
              o.probe.blackout_ticks, pushed_after);
  ASSERT_GE(o.probe.blackout_from, 0.0) << "the skill never relocated";
  EXPECT_GT(o.probe.blackout_ticks, 60);
  // The robot kept moving through the absence (not zeroed as stale) ...
  EXPECT_GT(o.probe.blackout_moving, o.probe.blackout_ticks / 2);
  // ... the push was not failed as "object lost" or stale: it was still
  // running 5 s after the view came back (or delivered by then) ...
  EXPECT_EQ(o.result.reason.find("lost"), std::string::npos) << o.result.reason;
  EXPECT_TRUE(o.result.stopped_by_operator || o.result.delivered) << o.result.end_state << ": " << o.result.reason;
  // ... and it pushed the object on once the view came back.
  EXPECT_GT(pushed_after, 0.2);
}
