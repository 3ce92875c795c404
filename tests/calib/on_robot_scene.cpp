#include "on_robot_scene.hpp"

#include <random>

#include "perception/tag_pose.hpp"

namespace cp::calib::test {

const CameraIntrinsics& onboardCamera() {
  static const CameraIntrinsics c = loadCameraIntrinsics(std::string(CP_SOURCE_DIR) + "/data/camera_onboard.yaml");
  return c;
}

CameraBodyPose trueOnRobot() { return {0.12, -0.03, 0.38, 0.015, 0.42, 0.04}; }

std::vector<FloorTag> onRobotAnchors() {
  return {{10, 0.16, 1.00, 0.00, 0.0}, {11, 0.16, 1.05, 0.40, 0.7},  {12, 0.16, 1.30, -0.35, -1.2},
          {13, 0.16, 0.80, 0.65, 2.0}, {14, 0.16, 1.60, 0.10, 3.0},  {15, 0.16, 0.75, -0.55, 1.0}};
}

perception::TagLayout onRobotLayout() {
  perception::TagLayout l;
  l.family = "tag36h11";
  l.robot.id = 0;
  l.robot.size = 0.16;
  l.object.id = 1;
  l.object.size = 0.10;
  for (const auto& t : onRobotAnchors()) l.anchors.push_back({t.id, t.size, t.x, t.y, t.yaw});
  return l;
}

std::vector<Pose2> robotPoses() { return {{0.10, 0.00, 0.00}, {0.15, 0.30, -0.35}, {0.00, -0.25, 0.45}}; }

RobotView projectedView(const CameraIntrinsics& intrinsics, const CameraBodyPose& truth, const Pose2& robot,
                        const Pose2& claimed, double sigma_px, unsigned seed, const std::string& source,
                        const std::vector<TagMount3d>& anchors) {
  const perception::CameraModel camera(intrinsics);
  const Eigen::Isometry3d T_optical_world = (robotOnFloor(robot) * truth.opticalPose()).inverse();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_px);
  RobotView v;
  v.source = source;
  v.robot = claimed;
  for (const auto& a : anchors) {
    const Eigen::Isometry3d& T_world_tag = a.T_parent_tag;
    AnchorSighting s;
    s.id = a.id;
    std::vector<cv::Point3d> pts;
    bool in_front = true;
    const auto corners = perception::tagCornersInTagFrame(a.size);
    for (std::size_t k = 0; k < 4; ++k) {
      s.world[k] = T_world_tag * corners[k];
      const Eigen::Vector3d p = T_optical_world * s.world[k];
      in_front = in_front && p.z() > 0.1;
      pts.emplace_back(p.x(), p.y(), p.z());
    }
    if (!in_front) continue;
    const auto px = camera.project(pts);
    bool inside = true;
    for (std::size_t k = 0; k < 4; ++k) {
      inside = inside && px[k].x > 5 && px[k].y > 5 && px[k].x < intrinsics.width - 6 && px[k].y < intrinsics.height - 6;
      s.pixels[k] = px[k] + cv::Point2d(noise(rng), noise(rng));
    }
    if (inside) v.anchors.push_back(s);
  }
  return v;
}

cv::Mat renderOnboardView(const Pose2& robot, unsigned seed) {
  return renderFloor(onRobotAnchors(), robotOnFloor(robot) * trueOnRobot().opticalPose(), seed);
}

}  // namespace cp::calib::test
