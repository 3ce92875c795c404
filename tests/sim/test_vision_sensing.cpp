// Vision sensing: frames at the camera rate, estimates late by the latency,
// lost targets hold their last estimate.
#include <gtest/gtest.h>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/vision_sensing.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

namespace {
const ObjectSpec& cylinder() {
  return cp::test::defaultObject("small_cylinder");
}
std::unique_ptr<OverheadRenderer> smallRenderer() {
  RenderParams p;
  p.noise_sigma = 0.0;
  return std::make_unique<OverheadRenderer>(CameraIntrinsics::fromFov(160, 120, 1.2),
                                            OverheadRenderer::lookDownFrom(0, 0, 3), RenderScene{}, p);
}
}  // namespace

TEST(VisionSensing, FramesAtTheCameraRateEstimatesAfterTheLatency) {
  World w(WorldParams{}, cylinder(), nullptr, Pose2{0, 0, 0}, Pose2{1, 0, 0}, 1);
  w.setCommand({0.2, 0, 0});
  int frames = 0;
  double truth_at_frame = 0.0;
  auto estimator = [&](const cv::Mat& frame, double t) {
    EXPECT_EQ(frame.cols, 160);
    ++frames;
    Observation o;
    o.t = t;
    o.robot.x = w.robotPose().x;  // a perfect "detector"
    o.object_seen = frames % 2 == 1;  // object lost on every second frame
    o.object = o.object_seen ? w.objectCentre() : Vec2(99, 99);
    truth_at_frame = o.robot.x;
    return o;
  };
  VisionSensingParams vp;
  vp.frame_period = 0.1;
  vp.latency = 0.05;
  auto s = makeVisionSensing(smallRenderer(), estimator, vp);
  EXPECT_FALSE(s->sense(w).robot_seen);  // t = 0: a frame is taken, nothing delivered yet
  for (int k = 0; k < 40; ++k) {
    w.step(0.025);
    const Observation o = s->sense(w);
    if (k < 1) {
      EXPECT_FALSE(o.robot_seen) << "the first frame arrives at t = 0.05";
      continue;
    }
    EXPECT_TRUE(o.robot_seen);
    EXPECT_LE(w.time() - o.t, vp.frame_period + vp.latency + 1e-9);
    EXPECT_GE(w.time() - o.t, vp.latency - 1e-9);
    EXPECT_LT(o.object.x(), 50.0) << "a lost object holds its last estimate";
  }
  EXPECT_EQ(frames, 11);  // t = 0, 0.1, ..., 1.0
  EXPECT_GT(truth_at_frame, 0.0);
}

TEST(VisionSensing, BadSetupIsAnInputError) {
  auto est = [](const cv::Mat&, double) { return Observation{}; };
  VisionSensingParams bad;
  bad.frame_period = 0.0;
  EXPECT_THROW(makeVisionSensing(smallRenderer(), est, bad), InputError);
  EXPECT_THROW(makeVisionSensing(nullptr, est, VisionSensingParams{}), InputError);
  EXPECT_THROW(makeVisionSensing(smallRenderer(), FrameEstimator{}, VisionSensingParams{}), InputError);
}
