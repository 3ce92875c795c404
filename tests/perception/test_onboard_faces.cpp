// The onboard camera on synthetic projections (tag corners projected through
// the camera model, pixel noise, seeded): the object's centre from a tag on
// its side, the robot in the world from anchors on walls and the floor, the
// fusion of both into the state estimator, and the contact prediction that
// bridges the object's absence from the view.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/angles.hpp"
#include "core/tag_mount.hpp"
#include "perception/onboard_pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/tag_pose.hpp"
#include "projected_tag.hpp"

namespace cp::perception {
namespace {

using testing::projectedTag;

Eigen::Isometry3d planar(const cp::Pose2& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x, p.y, 0);
  return T;
}

// The large box of data/scene_onboard.yaml: 0.30 x 0.25 m, a tag on each side.
TagLayout boxLayout() {
  TagLayout l;
  l.robot = {0, 0.24, 0.30, 0, cp::Vec2::Zero()};
  l.object = {1, 0.16, 0.25, 0, cp::Vec2::Zero()};
  l.object_faces = {{2, 0.12, uprightTag(-0.152, 0, 0.17, kPi)},
                    {3, 0.12, uprightTag(0.152, 0, 0.17, 0)},
                    {4, 0.12, uprightTag(0, 0.127, 0.17, kPi / 2)},
                    {5, 0.12, uprightTag(0, -0.127, 0.17, -kPi / 2)}};
  AnchorTag w1{20, 0.20, 3.0, 0.6, kPi, AnchorTag::Mount::Wall, 0.38};
  AnchorTag w2{21, 0.20, 3.0, -0.4, kPi, AnchorTag::Mount::Wall, 0.38};
  AnchorTag f1{10, 0.20, 1.6, 0.15, 0.3};
  l.anchors = {w1, w2, f1};
  return l;
}

const Eigen::Isometry3d kRobotOptical = cameraOpticalPose(0.10, 0.0, 0.30, 0.0, 0.30, 0.0);

CameraModel onboardCamera() {
  CameraIntrinsics intr = CameraIntrinsics::fromFov(640, 480, deg2rad(70));
  intr.D = {-0.04, 0.008, 0, 0, 0};
  return CameraModel(intr);
}

/// The detections of every tag of `l` in front of the camera and inside the
/// image, for the robot at `robot` and the object (centre) at `object`.
std::vector<TagDetection> view(const TagLayout& l, const CameraModel& cam, const cp::Pose2& robot,
                               const cp::Pose2& object, std::mt19937& rng, double noise_px) {
  const Eigen::Isometry3d T_optical_world = (planar(robot) * kRobotOptical).inverse();
  std::vector<std::pair<int, std::pair<double, Eigen::Isometry3d>>> tags;
  for (const auto& f : l.object_faces) tags.push_back({f.id, {f.size, planar(object) * f.T_parent_tag}});
  for (const auto& a : l.anchors) tags.push_back({a.id, {a.size, a.pose()}});
  std::vector<TagDetection> out;
  for (const auto& [id, st] : tags) {
    const Eigen::Isometry3d T = T_optical_world * st.second;
    // Facing the camera (normal towards it) and in front of it.
    if (T.translation().z() < 0.1 || T.linear().col(2).dot(T.translation()) > 0) continue;
    const TagDetection d = projectedTag(id, st.first, T, cam, rng, noise_px);
    bool inside = true;
    for (const auto& c : d.corners) inside = inside && c.x() > 0 && c.y() > 0 && c.x() < 640 && c.y() < 480;
    if (inside) out.push_back(d);
  }
  return out;
}

TEST(OnboardFaces, ObjectCentreFromTheTagOnItsSide) {
  const CameraModel cam = onboardCamera();
  const OnboardPoseEstimator est(cam, boxLayout(), kRobotOptical);
  std::mt19937 rng(11);
  double worst = 0, worst_yaw = 0;
  int n = 0;
  // Pushing (the back face 0.28 m from the camera) and further back, turned.
  for (const cp::Pose2& obj : {cp::Pose2{0.53, 0.0, 0.0}, cp::Pose2{0.8, 0.1, 0.2}, cp::Pose2{1.2, -0.2, -0.3},
                               cp::Pose2{0.6, 0.05, 0.1}, cp::Pose2{1.0, 0.3, 1.3}}) {
    const auto dets = view(boxLayout(), cam, {0, 0, 0}, obj, rng, 0.2);
    const OnboardObservation o = est.estimate(dets, 0.0);
    ASSERT_TRUE(o.object_seen) << obj.x;
    worst = std::max(worst, (o.object.position() - obj.position()).norm());
    worst_yaw = std::max(worst_yaw, std::abs(angleDiff(o.object.yaw, obj.yaw)));
    ++n;
  }
  std::printf("[measured] onboard face tags: worst centre error %.4f m, yaw %.2f deg over %d poses\n", worst,
              rad2deg(worst_yaw), n);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(worst_yaw, deg2rad(4));
}

TEST(OnboardFaces, RobotInTheWorldFromWallAndFloorAnchors) {
  const CameraModel cam = onboardCamera();
  const TagLayout l = boxLayout();
  const OnboardPoseEstimator est(cam, l, kRobotOptical);
  std::mt19937 rng(12);
  const cp::Pose2 robot{0.9, 0.05, 0.05};
  const auto dets = view(l, cam, robot, {10, 10, 0}, rng, 0.15);
  const OnboardObservation o = est.estimate(dets, 0.0);
  ASSERT_TRUE(o.robot_in_world_seen);
  EXPECT_EQ(o.anchors_seen.size(), 3u);  // two on the wall, one on the floor: not coplanar (SQPnP)
  const double err = (o.robot_in_world.position() - robot.position()).norm();
  const double yaw_err = std::abs(angleDiff(o.robot_in_world.yaw, robot.yaw));
  std::printf("[measured] onboard anchors: robot error %.4f m, yaw %.3f deg, reprojection %.3f px, nearest %.2f m\n",
              err, rad2deg(yaw_err), o.anchor_reprojection_px, o.anchor_range);
  EXPECT_LT(err, 0.03);
  EXPECT_LT(yaw_err, deg2rad(1));
  // One wall tag alone (planar: IPPE) still places the robot.
  std::vector<TagDetection> one;
  for (const auto& d : dets)
    if (d.id == 20) one.push_back(d);
  ASSERT_EQ(one.size(), 1u);
  const OnboardObservation o1 = est.estimate(one, 0.0);
  ASSERT_TRUE(o1.robot_in_world_seen);
  std::printf("[measured] onboard one wall anchor at %.2f m: robot error %.4f m\n", o1.anchor_range,
              (o1.robot_in_world.position() - robot.position()).norm());
  EXPECT_LT((o1.robot_in_world.position() - robot.position()).norm(), 0.10);
}

TEST(OnboardFaces, TheEstimatorPlacesTheObjectThroughTheRobotAtTheFramesStamp) {
  const CameraModel cam = onboardCamera();
  const TagLayout l = boxLayout();
  const OnboardPoseEstimator est(cam, l, kRobotOptical);
  StateEstimator se;
  std::mt19937 rng(13);
  // The robot drives +x at 0.1 m/s (odometry = world here); frames arrive
  // 0.1 s late: each is placed where the robot was when it was taken.
  const cp::Pose2 object{1.5, 0.0, 0.0};
  double worst = 0;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    const cp::Pose2 robot{0.5 + 0.1 * t, 0.0, 0.0};
    se.addOdometry(t, robot);
    if (k < 1) continue;
    const double shot = t - 0.1;
    const cp::Pose2 robot_then{0.5 + 0.1 * shot, 0.0, 0.0};
    OnboardObservation o = est.estimate(view(l, cam, robot_then, object, rng, 0.15), shot);
    se.addObservation(o);
    const PerceptionState s = se.state(t);
    if (k > 5 && s.object.valid) worst = std::max(worst, (s.object.position - object.position()).norm());
  }
  std::printf("[measured] onboard fused, frames 0.1 s late: worst object error %.4f m\n", worst);
  ASSERT_TRUE(se.state(3.0).object.valid);
  EXPECT_LT(worst, 0.02);
}

TEST(OnboardFaces, OutOfViewTheObjectIsPushedAlongByTheRobotAndCarriesItsFixAge) {
  StateEstimatorParams p;
  p.contact_prediction_after = 0.2;
  p.configured_object_radius = 0.2;
  StateEstimator se(p);
  // Robot at x = 0 touching-ish the object at 0.38 (pushing its back face).
  se.addOdometry(0.0, {0, 0, 0});
  se.addRobotFix(0.0, {0, 0, 0});
  se.addObjectFix(0.0, {0.38, 0.0});
  // Blind for 3 s while the robot drives on 0.3 m: the object goes along.
  for (int k = 1; k <= 30; ++k) se.addOdometry(0.1 * k, {0.01 * k, 0, 0});
  const PerceptionState s = se.state(3.0);
  ASSERT_TRUE(s.object.valid);
  EXPECT_NEAR(s.object.age, 3.0, 1e-9);
  EXPECT_NEAR(s.object.position.x(), 0.68, 0.01);
  std::printf("[measured] blind push 0.30 m: object predicted at x %.3f (true 0.68), fix age %.1f s\n",
              s.object.position.x(), s.object.age);
  // Blind for longer than the gap (the robot drives 0.6 m, past the last
  // fix): the object is still ahead of it, in contact, not behind it.
  StateEstimator se3(p);
  se3.addOdometry(0.0, {0, 0, 0});
  se3.addRobotFix(0.0, {0, 0, 0});
  se3.addObjectFix(0.0, {0.38, 0.0});
  for (int k = 1; k <= 30; ++k) se3.addOdometry(0.1 * k, {0.02 * k, 0, 0});
  EXPECT_NEAR(se3.state(3.0).object.position.x(), 0.98, 0.01);
  EXPECT_NEAR(se3.state(3.0).object.position.y(), 0.0, 0.01);
  // Relocating (the robot moves away and around): the object stays put.
  StateEstimator se2(p);
  se2.addOdometry(0.0, {0, 0, 0});
  se2.addRobotFix(0.0, {0, 0, 0});
  se2.addObjectFix(0.0, {0.5, 0.0});
  for (int k = 1; k <= 30; ++k) se2.addOdometry(0.1 * k, {-0.005 * k, 0.01 * k, 0});
  EXPECT_NEAR((se2.state(3.0).object.position - cp::Vec2(0.5, 0.0)).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace cp::perception
