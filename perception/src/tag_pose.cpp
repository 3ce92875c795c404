#include "perception/tag_pose.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>

#include "core/errors.hpp"

namespace cp::perception {

std::array<Eigen::Vector3d, 4> tagCornersInTagFrame(double s) {
  const double h = 0.5 * s;
  return {Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
          Eigen::Vector3d(-h, h, 0)};
}

Eigen::Matrix3d faceUpTagRotation(double yaw) {
  // Columns: tag x (right) -> -y, tag y (top) -> +x, tag z (face) -> +z at yaw 0.
  Eigen::Matrix3d r0;
  r0 << 0, 1, 0,  //
      -1, 0, 0,   //
      0, 0, 1;
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r0;
}

Eigen::Isometry3d estimateTagPose(const TagDetection& det, double tag_size, const CameraModel& camera) {
  if (!(tag_size > 0.0) || !std::isfinite(tag_size))
    throw InputError("tag " + std::to_string(det.id) + ": size must be > 0");
  const auto c = tagCornersInTagFrame(tag_size);
  // IPPE_SQUARE wants (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2):
  // top-left, top-right, bottom-right, bottom-left = libapriltag 3, 2, 1, 0.
  const int order[4] = {3, 2, 1, 0};
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> px;
  for (int k : order) {
    const auto& p = c[static_cast<std::size_t>(k)];
    obj.emplace_back(p.x(), p.y(), 0.0);
    px.push_back(openCvPixel(det.corners[static_cast<std::size_t>(k)]));
  }
  const std::vector<cv::Point2d> ideal = camera.undistortPixels(px);
  cv::Mat rvec, tvec;
  cv::solvePnP(obj, ideal, camera.K(), cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::cv2eigen(R, Re);
  cv::cv2eigen(tvec, te);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Re;
  T.translation() = te;
  return T;
}

bool intersectPixelWithPlane(const cv::Point2d& pixel, const CameraModel& camera,
                             const Eigen::Isometry3d& T_frame_camera, double plane_height, cp::Vec2& out) {
  const Eigen::Vector3d dir = T_frame_camera.linear() * camera.rayThroughPixel(pixel);
  const Eigen::Vector3d origin = T_frame_camera.translation();
  if (std::abs(dir.z()) < 1e-12) return false;
  const double t = (plane_height - origin.z()) / dir.z();
  if (!(t > 0.0) || !std::isfinite(t)) return false;
  const Eigen::Vector3d p = origin + t * dir;
  out = {p.x(), p.y()};
  return true;
}

PlanarTag locateTagOnPlane(const TagDetection& det, const CameraModel& camera,
                           const Eigen::Isometry3d& T_frame_camera, double plane_height, double nominal_size) {
  PlanarTag tag;
  for (std::size_t k = 0; k < 4; ++k) {
    const cv::Point2d px = openCvPixel(det.corners[k]);
    if (!intersectPixelWithPlane(px, camera, T_frame_camera, plane_height, tag.corners[k])) return tag;
  }
  const auto& c = tag.corners;
  // The centre of a square is the mean of its corners (exact on the plane,
  // unlike the projected image centre).
  tag.center = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  // Top direction: from the bottom edge's midpoint to the top edge's, and
  // (for robustness) from the left edge's midpoint to the right edge's turned
  // by +90 degrees; averaged as vectors.
  const cp::Vec2 up = 0.5 * (c[2] + c[3]) - 0.5 * (c[0] + c[1]);
  const cp::Vec2 right = 0.5 * (c[1] + c[2]) - 0.5 * (c[0] + c[3]);
  const cp::Vec2 up_from_right(-right.y(), right.x());
  const cp::Vec2 dir = up + up_from_right;
  tag.yaw = std::atan2(dir.y(), dir.x());
  if (nominal_size > 0.0) {
    const double mean_edge =
        0.25 * ((c[1] - c[0]).norm() + (c[2] - c[1]).norm() + (c[3] - c[2]).norm() + (c[0] - c[3]).norm());
    tag.size_error = mean_edge / nominal_size - 1.0;
  }
  tag.valid = std::isfinite(tag.center.x()) && std::isfinite(tag.center.y()) && std::isfinite(tag.yaw);
  return tag;
}

}  // namespace cp::perception
