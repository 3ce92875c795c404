#pragma once
// Tag poses. The tag frame: origin at the tag's centre, x towards its right
// edge, y towards its top edge, z out of the printed face. A tag lying face
// up with yaw 0 therefore has x = world -y, y = world +x, z = world +z.
#include <Eigen/Geometry>

#include <array>

#include "perception/camera_model.hpp"
#include "perception/tag_detector.hpp"

namespace cp::perception {

/// The four corners in the tag frame, in libapriltag's order
/// (bottom-left, bottom-right, top-right, top-left), z = 0.
std::array<Eigen::Vector3d, 4> tagCornersInTagFrame(double tag_size);

/// Rotation of a tag lying face up on a horizontal plane with the given yaw:
/// maps tag-frame axes to the plane's frame (x fwd, y left, z up).
Eigen::Matrix3d faceUpTagRotation(double yaw);

/// T_camera_tag from one detection (solvePnP IPPE_SQUARE on corners
/// undistorted by the camera model). Throws cp::InputError on size <= 0.
Eigen::Isometry3d estimateTagPose(const TagDetection& det, double tag_size, const CameraModel& camera);

/// A face-up tag located on a known horizontal plane: its centre, the
/// direction of its top edge and its corners, in the frame of that plane.
struct PlanarTag {
  cp::Vec2 center = cp::Vec2::Zero();
  double yaw = 0;                    ///< direction of the tag's top edge
  std::array<cp::Vec2, 4> corners{};  ///< libapriltag order
  double size_error = 0;             ///< measured mean edge / nominal size - 1 (consistency check)
  bool valid = false;                ///< false when a corner ray misses the plane
};

/// Intersects the corner rays of `det` with the plane z = plane_height of
/// frame F (z up) and returns the tag on that plane. Uses the known height
/// instead of the PnP depth, which is far less noisy for small tags seen from
/// above. `nominal_size` only feeds size_error (pass 0 to skip).
PlanarTag locateTagOnPlane(const TagDetection& det, const CameraModel& camera,
                           const Eigen::Isometry3d& T_frame_camera, double plane_height,
                           double nominal_size = 0.0);

/// The point where the viewing ray through a (distorted) pixel meets the plane
/// z = plane_height of frame F; false when the ray is parallel or points away.
bool intersectPixelWithPlane(const cv::Point2d& pixel, const CameraModel& camera,
                             const Eigen::Isometry3d& T_frame_camera, double plane_height, cp::Vec2& out);

}  // namespace cp::perception
