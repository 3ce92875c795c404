// End to end in simulation, lockstep (simulated time, seeded world and
// camera noise): the push on data/scene_fused.yaml with both cameras
// rendered (overhead and on the robot) and the real perception in the loop,
// their observations fused. One push: the overhead-only and the
// onboard-only trackers (the same VisionTracker, built from the scene with
// one of its cameras) run as shadows on the very same frames and odometry,
// so the three object-estimate errors are measured on one trajectory, on
// the same ticks, against the ground truth.
// Cost: ~81 CPU-s on the shared 2-core machine (56.8 s simulated; mostly the
// two renderers: the onboard view at 10 Hz and the overhead one at 30 Hz;
// the shadows add only their detection and filtering). One push for the
// three errors instead of three pushes.
#include <gtest/gtest.h>

#include <cstdio>

#include "pipeline/scene.hpp"
#include "vision_push_harness.hpp"

using namespace cp;
using namespace cp::pipeline;
using namespace cp::pipeline::testing;

TEST(FusedPush, BothCamerasDeliverAndEstimateTheObjectBetterThanEitherAlone) {
  const Scene scene = loadScene(dataDir() / "scene_fused.yaml");
  ASSERT_NE(scene.overheadCamera(), nullptr);
  ASSERT_NE(scene.onboardCamera(), nullptr);
  // The onboard camera alone cannot measure the radius: the onboard scene's.
  const std::optional<double> onboard_radius = loadScene(dataDir() / "scene_onboard.yaml").object_radius;
  ASSERT_TRUE(onboard_radius.has_value());
  auto overhead_only = makeVisionTracker(withOnlyCamera(scene, "overhead", *onboard_radius));
  auto onboard_only = makeVisionTracker(withOnlyCamera(scene, "onboard", *onboard_radius));
  ASSERT_FALSE(overhead_only->hasOnboard());
  ASSERT_FALSE(onboard_only->hasOverhead());
  VisionPushOptions options;
  options.shadows = {overhead_only.get(), onboard_only.get()};
  const VisionPushOutcome o = runVisionPush(scene, options);

  const PushProbe& p = o.probe;
  ASSERT_EQ(p.shadow_error.size(), 2u);
  const ErrorStats& fused = p.common;
  const ErrorStats& overhead = p.shadow_error[0];
  const ErrorStats& onboard = p.shadow_error[1];
  std::printf("[measured] fused: %s\n", describeEnd(o.result).c_str());
  std::printf("[measured] object estimate error over the same %d ticks (mean / rms / max, m): "
              "overhead only %.4f / %.4f / %.4f, onboard only %.4f / %.4f / %.4f, fused %.4f / %.4f / %.4f\n",
              fused.n, overhead.mean(), overhead.rms(), overhead.max, onboard.mean(), onboard.rms(), onboard.max,
              fused.mean(), fused.rms(), fused.max);
  EXPECT_TRUE(o.result.delivered) << o.result.reason;
  // Most of the push is compared (not a few ticks where all three happen to be valid).
  EXPECT_GT(fused.n, o.probe.object_error.n * 8 / 10);
  EXPECT_LT(fused.mean(), overhead.mean());
  EXPECT_LT(fused.mean(), onboard.mean());
}
