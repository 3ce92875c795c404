// Onboard geometry on synthetic projections: the object relative to the robot
// within 1 cm, and the robot in the world from anchors in view.
#include <gtest/gtest.h>

#include <random>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/tag_mount.hpp"
#include "perception/onboard_pose_estimator.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/tag_pose.hpp"
#include "projected_tag.hpp"

namespace cp::perception {
namespace {

using testing::projectedTag;

Eigen::Isometry3d faceUp(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = faceUpTagRotation(yaw);
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TagLayout layout() {
  TagLayout l;
  l.robot = {0, 0.24, 0.30, 0, cp::Vec2::Zero()};
  l.object = {1, 0.16, 0.20, 0, cp::Vec2::Zero()};
  l.anchors = {{10, 0.20, 2.0, 0.5, 0.0}, {11, 0.20, 2.0, -0.5, 1.0}, {12, 0.20, 2.6, 0.0, 2.0}};
  return l;
}

TEST(OnboardGeometry, ObjectRelativeToTheRobotWithinACentimetre) {
  CameraIntrinsics intr = CameraIntrinsics::fromFov(1280, 720, deg2rad(90));
  intr.D = {-0.1, 0.01, 0, 0, 0};
  const CameraModel cam(intr);
  // Camera at the robot's front, 0.45 m up, pitched 35 degrees down.
  const Eigen::Isometry3d T_rc = cameraOpticalPose(0.2, 0.0, 0.45, 0.0, deg2rad(35), 0.0);
  const OnboardPoseEstimator est(cam, layout(), T_rc);
  std::mt19937 rng(4);
  double worst = 0;
  for (const cp::Vec2& obj : {cp::Vec2(0.6, 0.0), cp::Vec2(0.9, 0.3), cp::Vec2(1.4, -0.4), cp::Vec2(0.7, -0.25)}) {
    const Eigen::Isometry3d T_cam_tag = T_rc.inverse() * faceUp(obj.x(), obj.y(), 0.20, 0.4);
    const auto det = projectedTag(1, 0.16, T_cam_tag, cam, rng, 0.15);
    const OnboardObservation o = est.estimate({det}, 0.0);
    ASSERT_TRUE(o.object_seen);
    worst = std::max(worst, (o.object.position() - obj).norm());
    EXPECT_LT(std::abs(angleDiff(o.object.yaw, 0.4)), deg2rad(3));
  }
  std::printf("onboard: worst object error %.4f m\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(OnboardGeometry, RobotInTheWorldFromAnchorsInView) {
  const CameraModel cam(CameraIntrinsics::fromFov(1280, 720, deg2rad(90)));
  const Eigen::Isometry3d T_rc = cameraOpticalPose(0.2, 0.0, 0.45, 0.0, deg2rad(35), 0.0);
  const TagLayout l = layout();
  const OnboardPoseEstimator est(cam, l, T_rc);
  const cp::Pose2 robot{0.8, 0.1, 0.1};
  Eigen::Isometry3d T_wr = Eigen::Isometry3d::Identity();
  T_wr.linear() = Eigen::AngleAxisd(robot.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_wr.translation() = Eigen::Vector3d(robot.x, robot.y, 0);
  std::mt19937 rng(5);
  std::vector<TagDetection> dets;
  for (const auto& a : l.anchors)
    dets.push_back(projectedTag(a.id, a.size, (T_wr * T_rc).inverse() * faceUp(a.x, a.y, 0.0, a.yaw), cam, rng, 0.1));
  const OnboardObservation o = est.estimate(dets, 0.0);
  ASSERT_TRUE(o.robot_in_world_seen);
  EXPECT_EQ(o.anchors_seen.size(), 3u);
  const double err = (o.robot_in_world.position() - robot.position()).norm();
  std::printf("onboard: robot from anchors error %.4f m, yaw %.3f deg, reprojection %.3f px\n", err,
              rad2deg(std::abs(angleDiff(o.robot_in_world.yaw, robot.yaw))), o.anchor_reprojection_px);
  EXPECT_LT(err, 0.02);
  EXPECT_LT(std::abs(angleDiff(o.robot_in_world.yaw, robot.yaw)), deg2rad(1));
}

TEST(OnboardGeometry, MountParsingNamesTheKey) {
  EXPECT_EQ(parseCameraMount("overhead", "scene.yaml: camera.mount"), CameraMount::Overhead);
  EXPECT_EQ(parseCameraMount("onboard", "scene.yaml: camera.mount"), CameraMount::Onboard);
  try {
    parseCameraMount("ceiling", "scene.yaml: camera.mount");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.mount"), std::string::npos);
  }
}

}  // namespace
}  // namespace cp::perception
