#pragma once
// A small exact renderer for perception tests: face-up AprilTags warped with
// their exact homography, prism footprints (robot disc, object polygons) and
// lens distortion through cv::remap, from a known camera pose. Supersampled
// then area-averaged so edges are anti-aliased like a real sensor's.
#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <vector>

#include "core/camera_info.hpp"
#include "core/geometry.hpp"
#include "perception/tag_family.hpp"

namespace cp::perception::test {

struct SynthTag {
  int id = 0;
  double size = 0.16;
  Eigen::Isometry3d T_world_tag = Eigen::Isometry3d::Identity();
};

/// A vertical prism: footprint polygon (world, floor plane) extruded to `height`.
struct SynthPrism {
  std::vector<cp::Vec2> footprint;
  double height = 0.0;
  cv::Scalar colour{40, 40, 200};
};

struct SynthScene {
  cp::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  cv::Scalar floor{130, 135, 128};
  std::vector<SynthPrism> prisms;  ///< drawn lowest first
  std::vector<SynthTag> tags;      ///< drawn after the prisms
  int supersample = 3;
  double noise_sigma = 1.5;  ///< gray levels
  unsigned noise_seed = 7;
};

/// A camera `height` above (x, y) looking straight down, image top towards
/// world +x, optionally tilted about the camera's x axis by `tilt` radians.
Eigen::Isometry3d lookDown(double x, double y, double height, double tilt = 0.0);

/// A face-up tag at (x, y, z) with the given yaw (the mounting convention of docs/formats.md).
Eigen::Isometry3d faceUpTag(double x, double y, double z, double yaw);

/// A 1280x720 camera with a 70 degree horizontal field of view; with
/// `distorted`, a moderate barrel distortion (k1 -0.25, k2 0.08, p 1e-3).
cp::CameraIntrinsics testCamera(bool distorted, int width = 1280, int height = 720);

/// A regular n-gon (circle approximation) footprint.
std::vector<cp::Vec2> discFootprint(const cp::Vec2& centre, double radius, int n = 72);
/// A footprint given in a body frame, placed at `pose`.
std::vector<cp::Vec2> placeFootprint(const std::vector<cp::Vec2>& body, const cp::Pose2& pose);

cv::Mat renderScene(const SynthScene& scene, const TagFamilyHandle& family);

}  // namespace cp::perception::test
