// Camera pose over the floor from anchors rendered through a known camera:
// position within 1 cm, rotation within 0.5 degree; a tag located on the
// floor through the written floor.yaml lands within 1 cm; bad input refused.
#include <gtest/gtest.h>

#include <cstdio>

#include "calib/floor_calibration.hpp"
#include "core/errors.hpp"
#include "floor_scene.hpp"
#include "core/angles.hpp"
#include "perception/pose_estimator.hpp"

using namespace cp;
using namespace cp::calib;
using namespace cp::calib::test;

namespace {
double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

/// Frames rendered once: the floor renderer dominates the suite's run time.
const std::vector<cv::Mat>& floorFrames() {
  static const std::vector<cv::Mat> frames = [] {
    std::vector<cv::Mat> f;
    for (unsigned seed = 1; seed <= 3; ++seed) f.push_back(renderFloor(floorTags(), trueWorldCamera(), seed));
    return f;
  }();
  return frames;
}
}  // namespace

TEST(FloorCalibration, RecoversTheCameraPoseFromRenderedAnchors) {
  FloorCalibrator calib(floorLayout(), floorCamera());
  for (const auto& f : floorFrames()) EXPECT_EQ(calib.addFrame(f), 5);
  const FloorResult r = calib.estimate();
  const Eigen::Isometry3d truth = trueWorldCamera();
  const double pos_err = (r.calibration.T_world_camera.translation() - truth.translation()).norm();
  const double rot_err = rotationErrorDeg(r.calibration.T_world_camera.linear(), truth.linear());
  std::printf("floor: position error %.2f mm, rotation error %.3f deg, reprojection %.3f px, spread %.2f mm\n",
              1000.0 * pos_err, rot_err, r.calibration.reprojection_error_px, 1000.0 * r.position_spread_m);
  for (const auto& a : r.anchors)
    std::printf("  anchor %d: %d frames, %.3f px (%.3f px from the others)\n", a.id, a.frames, a.rms_px,
                a.leave_one_out_px);
  EXPECT_LT(pos_err, 0.01);
  EXPECT_LT(rot_err, 0.5);
  EXPECT_TRUE(r.acceptable()) << r.refusal;
  EXPECT_EQ(r.anchors.size(), 5u);
  EXPECT_TRUE(r.missing_anchor_ids.empty());
  EXPECT_EQ(r.frames_used, 3);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();

  // The tracker places a tag lying on the floor (tag 5, as a robot tag of
  // height 0) through the floor.yaml just written.
  const auto file = std::filesystem::temp_directory_path() / "cp_calib_floor.yaml";
  perception::saveFloorCalibration(r.calibration, file);
  const perception::FloorCalibration loaded = perception::loadFloorCalibration(file);
  perception::TagLayout tracked = floorLayout();
  tracked.robot = {5, 0.16, 0.0, 0.0, Vec2::Zero()};
  const perception::CameraModel camera(floorCamera());
  const perception::OverheadPoseEstimator tracker(camera, tracked, loaded);
  perception::TagDetector detector(perception::DetectorParams{});
  const auto obs = tracker.estimate(detector.detect(floorFrames()[0]), 0.0);
  ASSERT_TRUE(obs.robot_seen);
  const double err = (obs.robot.position() - Vec2(1.3, 0.9)).norm();
  const double yaw_err = std::abs(angleDiff(obs.robot.yaw, 0.7));
  std::printf("tracker: tag 5 placed %.2f mm from its true position, yaw off %.3f deg\n", 1000.0 * err,
              yaw_err * 180.0 / M_PI);
  EXPECT_LT(err, 0.01);
  EXPECT_LT(yaw_err, 0.5 * M_PI / 180.0);

  const cv::Mat overlay = calib.drawResult(floorFrames()[0], r);
  EXPECT_EQ(overlay.size(), floorFrames()[0].size());
  EXPECT_EQ(overlay.type(), CV_8UC3);
}

TEST(FloorCalibration, RefusesWhenAnAnchorIsMisplacedInTheScene) {
  auto layout = floorLayout();
  layout.anchors[2].x += 0.10;  // anchor 12 measured 10 cm off
  FloorCalibrator calib(layout, floorCamera());
  calib.addFrame(floorFrames()[0]);
  const FloorResult r = calib.estimate();
  std::printf("misplaced anchor: reprojection %.2f px; refusal: %s\n", r.calibration.reprojection_error_px,
              r.refusal.c_str());
  EXPECT_FALSE(r.acceptable());
  EXPECT_NE(r.refusal.find("anchor 12 disagrees most"), std::string::npos) << r.refusal;
}

TEST(FloorCalibration, WarnsWithASingleAnchorInView) {
  const std::vector<FloorTag> only{floorTags()[0]};
  FloorCalibrator calib(floorLayout(), floorCamera());
  EXPECT_EQ(calib.addFrame(renderFloor(only, trueWorldCamera(), 9)), 1);
  const FloorResult r = calib.estimate();
  EXPECT_EQ(r.missing_anchor_ids.size(), 4u);
  bool single = false;
  for (const auto& w : r.warnings) single |= w.find("only 1 anchor") != std::string::npos;
  EXPECT_TRUE(single);
}

TEST(FloorCalibration, ASceneWithoutAnchorsIsBadInput) {
  auto layout = floorLayout();
  layout.anchors.clear();
  try {
    FloorCalibrator calib(layout, floorCamera());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tags.anchors"), std::string::npos) << e.what();
  }
}

TEST(FloorCalibration, AnchorsNotInViewIsBadInput) {
  FloorCalibrator calib(floorLayout(), floorCamera());
  const cv::Mat empty_floor(floorCamera().height, floorCamera().width, CV_8UC1, cv::Scalar(140));
  EXPECT_EQ(calib.addFrame(empty_floor), 0);
  try {
    calib.estimate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no anchor"), std::string::npos) << e.what();
  }
}

TEST(FloorCalibration, AFrameOfAnotherSizeIsBadInput) {
  FloorCalibrator calib(floorLayout(), floorCamera());
  EXPECT_THROW(calib.addFrame(cv::Mat(480, 640, CV_8UC1, cv::Scalar(140)), "small.png"), InputError);
}
