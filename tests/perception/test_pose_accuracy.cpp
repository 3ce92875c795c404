// Accuracy on rendered frames with known ground truth: the default
// scene's camera 3 m over the floor at 1280x720, its tags; robot and object
// positions within 1 cm, robot yaw within 1 degree, object radius within 10 %,
// with the scene's mild distortion and with a stronger one.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/angles.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "fixtures/default_scene.hpp"

namespace cp::perception {
namespace {

using namespace test;

std::vector<cp::Vec2> box(double lx, double ly) {
  return {{-lx / 2, -ly / 2}, {lx / 2, -ly / 2}, {lx / 2, ly / 2}, {-lx / 2, ly / 2}};
}

struct Shape {
  const char* name;
  std::vector<cp::Vec2> body;
};

std::vector<Shape> objectShapes() {
  return {
      // Each top face holds the object's 0.16 m tag (0.20 m with its white ring).
      {"small_cylinder", discFootprint({0, 0}, 0.15, 48)},
      {"large_box", box(0.36, 0.26)},
      {"long_box", box(0.50, 0.16)},
      {"triangle", {{-0.15, -0.25}, {0.35, 0.0}, {-0.15, 0.25}}},
      {"l_shape", {{-0.12, -0.12}, {0.35, -0.12}, {0.35, 0.12}, {0.12, 0.12}, {0.12, 0.35}, {-0.12, 0.35}}},
  };
}

class OverheadAccuracy : public ::testing::TestWithParam<bool> {};

TEST_P(OverheadAccuracy, RobotAndObjectWithinACentimetreAndADegree) {
  const bool strong = GetParam();
  const TagLayout layout = defaultLayout();
  const CameraIntrinsics intr = defaultCamera(strong);
  const CameraModel cam(intr);
  const Eigen::Isometry3d T_wc = defaultCameraPose(0.03);
  const TagFamilyHandle fam(layout.family);
  // Tags in the corners of the strongly distorting lens are ~20 px wide:
  // quad detection needs the full resolution there.
  DetectorParams dp;
  dp.decimate = strong ? 1.0f : 2.0f;
  TagDetector detector(dp);
  const std::vector<ScenePlacement> placements = {
      {{1.5, 2.0, 0.3}, true, {2.4, 2.2, -0.4}, box(0.3, 0.2), true},
      {{4.6, 1.2, 2.5}, true, {3.8, 3.6, 1.2}, box(0.3, 0.2), true},
      {{3.0, 3.8, -1.9}, true, {1.2, 1.0, 3.0}, box(0.3, 0.2), true},
      {{0.9, 3.9, -0.8}, true, {5.0, 2.5, 0.1}, box(0.3, 0.2), true},
  };
  double worst_robot = 0, worst_yaw = 0, worst_object = 0, worst_cam = 0;
  unsigned seed = 11;
  for (const auto& p : placements) {
    const cv::Mat img = renderScene(makeScene(layout, intr, T_wc, p, seed++), fam);
    const auto dets = detector.detect(img);
    // Full chain: the camera's pose from the anchors, then the tags.
    const FloorCalibration floor = estimateFloorFromAnchors(dets, layout, cam);
    worst_cam = std::max(worst_cam, (floor.T_world_camera.translation() - T_wc.translation()).norm());
    const OverheadPoseEstimator est(cam, layout, floor);
    const OverheadObservation obs = est.estimate(dets, 1.0);
    ASSERT_TRUE(obs.robot_seen);
    ASSERT_TRUE(obs.object_seen);
    EXPECT_EQ(obs.anchors_seen.size(), 4u);
    worst_robot = std::max(worst_robot, (obs.robot.position() - p.robot.position()).norm());
    worst_yaw = std::max(worst_yaw, std::abs(angleDiff(obs.robot.yaw, p.robot.yaw)));
    worst_object = std::max(worst_object, (obs.object_tag.tag_centre - p.object.position()).norm());
  }
  std::printf("strong_distortion=%d worst errors: camera %.4f m, robot %.4f m, yaw %.3f deg, object tag %.4f m\n",
              strong, worst_cam, worst_robot, rad2deg(worst_yaw), worst_object);
  EXPECT_LT(worst_robot, 0.01);
  EXPECT_LT(rad2deg(worst_yaw), 1.0);
  EXPECT_LT(worst_object, 0.01);
}

TEST_P(OverheadAccuracy, MountOffsetsAreApplied) {
  TagLayout layout = defaultLayout();
  layout.robot.yaw_offset = 0.5;  // the tag's top is turned 0.5 rad left of the robot's front
  layout.robot.offset = {0.05, -0.03};
  const CameraIntrinsics intr = defaultCamera(GetParam());
  const Eigen::Isometry3d T_wc = defaultCameraPose();
  const cp::Pose2 robot{2.0, 1.8, -0.7};
  // Render the tag where the mounting puts it.
  SynthScene s = makeScene(layout, intr, T_wc, {robot, false, {}, {}, false});
  const cp::Vec2 tag_c = robot.transformToWorld(layout.robot.offset);
  s.prisms.push_back({discFootprint(robot.position(), 0.23), layout.robot.height, cv::Scalar(95, 95, 95)});
  s.tags.push_back({0, layout.robot.size, faceUpTag(tag_c.x(), tag_c.y(), layout.robot.height, robot.yaw + 0.5)});
  const cv::Mat img = renderScene(s, TagFamilyHandle(layout.family));
  const CameraModel cam(intr);
  FloorCalibration floor;
  floor.T_world_camera = T_wc;
  const auto obs = OverheadPoseEstimator(cam, layout, floor).estimate(TagDetector(DetectorParams{}).detect(img), 0.0);
  ASSERT_TRUE(obs.robot_seen);
  EXPECT_LT((obs.robot.position() - robot.position()).norm(), 0.01);
  EXPECT_LT(std::abs(angleDiff(obs.robot.yaw, robot.yaw)), deg2rad(1.0));
}

TEST_P(OverheadAccuracy, ObjectRadiusWithinTenPercentForEveryShape) {
  const bool strong = GetParam();
  const TagLayout layout = defaultLayout();
  const CameraIntrinsics intr = defaultCamera(strong);
  const CameraModel cam(intr);
  const Eigen::Isometry3d T_wc = defaultCameraPose();
  const TagFamilyHandle fam(layout.family);
  // The object's 0.16 m tag is about 20 px wide near the edge of the strongly
  // distorting lens: quad detection needs the full resolution there.
  DetectorParams dp;
  dp.decimate = strong ? 1.0f : 2.0f;
  TagDetector detector(dp);
  FloorCalibration floor;
  floor.T_world_camera = T_wc;
  const OverheadPoseEstimator est(cam, layout, floor);
  const std::vector<cp::Pose2> poses = {{1.4, 1.3, 0.6}, {4.3, 3.4, -2.0}, {3.2, 2.4, 1.0}};
  BackgroundModel bg;
  ScenePlacement empty;
  empty.with_robot = empty.with_object = false;
  bg.setBackground(renderScene(makeScene(layout, intr, T_wc, empty, 3), fam));
  double worst_rel = 0, worst_centre = 0;
  for (const auto& shape : objectShapes()) {
    for (const auto& pose : poses) {
      ScenePlacement p;
      p.robot = {pose.x - 0.75, pose.y + 0.5, 0.0};  // nearby but not touching
      p.object = pose;
      p.object_body = shape.body;
      const cv::Mat img = renderScene(makeScene(layout, intr, T_wc, p, 5), fam);
      const auto dets = detector.detect(img);
      const auto obs = est.estimate(dets, 0.0);
      if (!obs.object_seen) {
        for (const auto& d : dets) std::printf("  det id %d margin %.1f hamming %d\n", d.id, d.decision_margin, d.hamming);
        if (std::getenv("CP_DUMP")) cv::imwrite("/tmp/radius.png", img);
      }
      ASSERT_TRUE(obs.object_seen) << shape.name;
      ASSERT_TRUE(obs.robot_seen) << shape.name;
      RobotSilhouette rs{true, obs.robot.position(), 0.23, layout.robot.height};
      const ObjectFootprint f = estimateObjectFootprint(img, bg, cam, T_wc, obs.object_tag.tag_centre,
                                                        obs.object_tag.tag_yaw, layout.object.height, rs, 0.2);
      cp::Vec2 true_c;
      double true_r = 0;
      boundingCircle(placeFootprint(shape.body, pose), true_c, true_r);
      const double rel = std::abs(f.radius - true_r) / true_r;
      const double cerr = (f.centre - true_c).norm();
      std::printf("%-15s at (%.1f, %.1f): r %.4f (true %.4f, %+.1f %%), centre error %.4f m, fill %.2f, %s\n",
                  shape.name, pose.x, pose.y, f.radius, true_r, 100 * (f.radius - true_r) / true_r, cerr, f.fill,
                  f.reason.c_str());
      EXPECT_TRUE(f.trustworthy) << shape.name << ": " << f.reason;
      worst_rel = std::max(worst_rel, rel);
      worst_centre = std::max(worst_centre, cerr);
      // The tag offset carries the centre to a later tag fix.
      EXPECT_LT((f.centreFromTag(obs.object_tag.tag_centre, obs.object_tag.tag_yaw) - f.centre).norm(), 1e-9);
    }
  }
  std::printf("strong_distortion=%d worst radius error %.1f %%, worst centre error %.4f m\n", strong,
              100 * worst_rel, worst_centre);
  EXPECT_LT(worst_rel, 0.10);
  EXPECT_LT(worst_centre, 0.01);
}

INSTANTIATE_TEST_SUITE_P(SceneAndStrongDistortion, OverheadAccuracy, ::testing::Bool());

TEST(ObjectFootprint, UntrustworthySegmentationFallsBackAndSaysWhy) {
  const TagLayout layout = defaultLayout();
  const CameraIntrinsics intr = defaultCamera(false);
  const CameraModel cam(intr);
  const Eigen::Isometry3d T_wc = defaultCameraPose();
  const TagFamilyHandle fam(layout.family);
  ScenePlacement p;
  p.object = {2.0, 2.0, 0.0};
  p.object_body = box(0.3, 0.2);
  p.robot = {2.0 - 0.15 - 0.23 + 0.01, 2.0, 0.0};  // pushing: robot touches the object
  const cv::Mat img = renderScene(makeScene(layout, intr, T_wc, p, 5), fam);
  BackgroundModel none;
  const cp::Vec2 tag = p.object.position();
  ObjectFootprint f = estimateObjectFootprint(img, none, cam, T_wc, tag, 0.0, 0.2, {}, 0.17);
  EXPECT_FALSE(f.trustworthy);
  EXPECT_DOUBLE_EQ(f.radius, 0.17);
  EXPECT_NE(f.reason.find("background"), std::string::npos) << f.reason;

  BackgroundModel bg;
  ScenePlacement empty;
  empty.with_robot = empty.with_object = false;
  bg.setBackground(renderScene(makeScene(layout, intr, T_wc, empty, 3), fam));
  f = estimateObjectFootprint(img, bg, cam, T_wc, tag, 0.0, 0.2, {true, p.robot.position(), 0.23, 0.3}, 0.17);
  EXPECT_FALSE(f.trustworthy);
  EXPECT_DOUBLE_EQ(f.radius, 0.17);
  EXPECT_NE(f.reason.find("robot"), std::string::npos) << f.reason;
  // Without knowing where the robot is, the region swallows the robot and leaks.
  f = estimateObjectFootprint(img, bg, cam, T_wc, tag, 0.0, 0.2, {}, 0.17);
  EXPECT_FALSE(f.trustworthy) << f.reason << " r=" << f.radius;
  // A frame with nothing at the tag's place.
  f = estimateObjectFootprint(bg.background(), bg, cam, T_wc, tag, 0.0, 0.2, {}, 0.17);
  EXPECT_FALSE(f.trustworthy);
  EXPECT_EQ(f.centre, tag);
}

TEST(BackgroundModel, RunningMedianForgetsATransientAndRejectsMismatchedFrames) {
  BackgroundModel bg;
  EXPECT_FALSE(bg.ready());
  EXPECT_THROW(bg.foreground(cv::Mat(4, 4, CV_8UC3)), InputError);
  const cv::Mat floor(40, 40, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::Mat with_box = floor.clone();
  cv::rectangle(with_box, {10, 10}, {20, 20}, cv::Scalar(30, 60, 200), cv::FILLED);
  bg.learn(with_box);  // the first frame initialises, box and all
  for (int i = 0; i < 200; ++i) bg.learn(floor);
  EXPECT_EQ(cv::countNonZero(bg.foreground(floor)), 0);
  EXPECT_EQ(cv::countNonZero(bg.foreground(with_box)), 121);
  EXPECT_THROW(bg.foreground(cv::Mat(10, 10, CV_8UC3)), InputError);
}

}  // namespace
}  // namespace cp::perception
