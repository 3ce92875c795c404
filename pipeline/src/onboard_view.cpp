#include "pipeline/onboard_view.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace cp::pipeline {

namespace {
perception::DetectorParams onboardDetector(const perception::PerceptionConfig& p, const perception::TagLayout& l) {
  perception::DetectorParams d = p.detector;
  d.family = l.family;
  // A webcam's image is small and the anchors across the room are a few
  // tens of pixels wide: search it at full resolution.
  d.decimate = perception::DetectorParams::stillImage().decimate;
  return d;
}
}  // namespace

OnboardView::OnboardView(const OnboardCameraSpec& spec, const perception::TagLayout& layout,
                         const perception::PerceptionConfig& perception)
    : camera_(spec.intrinsics), T_robot_optical_(spec.T_robot_optical),
      detector_(onboardDetector(perception, layout)),
      estimator_(camera_, layout, spec.T_robot_optical, perception.pose),
      limits_(perception::FrameLimits::forDecimation(1.0).withCamera(spec.intrinsics)) {}

std::optional<perception::OnboardObservation> OnboardView::observe(const cv::Mat& frame, double stamp) {
  if (const auto why = perception::checkFrame(frame, limits_)) {
    if (refused_++ % 100 == 0) spdlog::warn("onboard frame refused ({}): {} so far", *why, refused_);
    return std::nullopt;
  }
  ++frames_;
  return estimator_.estimate(detector_.detect(frame), stamp);
}

bool OnboardView::project(const Eigen::Vector3d& p_world, const Pose2& robot, cv::Point& px) const {
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();
  T_world_robot.linear() = Eigen::AngleAxisd(robot.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_robot.translation() = Eigen::Vector3d(robot.x, robot.y, 0.0);
  const Eigen::Vector3d pc = (T_world_robot * T_robot_optical_).inverse() * p_world;
  if (pc.z() <= 0.05) return false;
  const auto pts = camera_.project({cv::Point3d(pc.x(), pc.y(), pc.z())});
  if (!std::isfinite(pts[0].x) || !std::isfinite(pts[0].y) || std::abs(pts[0].x) > 1e5 || std::abs(pts[0].y) > 1e5)
    return false;
  px = cv::Point(static_cast<int>(std::lround(pts[0].x)), static_cast<int>(std::lround(pts[0].y)));
  return true;
}

}  // namespace cp::pipeline
