#include "perception/tag_prediction.hpp"

#include <cmath>

namespace cp::perception {

std::optional<TagPrediction> predictTag(int id, const cp::Vec2& centre, double height, double size, double yaw,
                                        const CameraModel& camera, const Eigen::Isometry3d& T_frame_camera) {
  const Eigen::Isometry3d T_camera_frame = T_frame_camera.inverse();
  const double h = 0.5 * size, c = std::cos(yaw), s = std::sin(yaw);
  std::vector<cv::Point3d> pts;
  const Eigen::Vector2d offsets[5] = {{0, 0}, {h, h}, {h, -h}, {-h, -h}, {-h, h}};
  for (const Eigen::Vector2d& o : offsets) {
    const Eigen::Vector3d p(centre.x() + c * o.x() - s * o.y(), centre.y() + s * o.x() + c * o.y(), height);
    const Eigen::Vector3d pc = T_camera_frame * p;
    if (!(pc.z() > 1e-6)) return std::nullopt;
    pts.emplace_back(pc.x(), pc.y(), pc.z());
  }
  const std::vector<cv::Point2d> px = camera.project(pts);
  TagPrediction out;
  out.id = id;
  // OpenCV's pixel centres -> libapriltag's (TagDetection's convention).
  out.center = {px[0].x + kApriltagPixelOffset, px[0].y + kApriltagPixelOffset};
  double edge = 0.0;
  for (int k = 1; k <= 4; ++k) edge += cv::norm(px[static_cast<std::size_t>(k)] - px[static_cast<std::size_t>(k % 4 + 1)]);
  out.size_px = 0.25 * edge;
  return out;
}

std::optional<TagPrediction> predictMountedTag(const TagMount& mount, const cp::Pose2& body, const CameraModel& camera,
                                               const Eigen::Isometry3d& T_frame_camera) {
  const cp::Vec2 centre = body.transformToWorld(mount.offset);
  return predictTag(mount.id, centre, mount.height, mount.size, body.yaw + mount.yaw_offset, camera, T_frame_camera);
}

}  // namespace cp::perception
