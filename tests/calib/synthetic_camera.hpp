#pragma once
// Test-only renderer: a textured plane seen through a pinhole camera with
// plumb_bob distortion, exact up to supersampling. Each output pixel is the
// mean albedo of s x s sub-pixel rays; a ray is the undistortion of its
// sub-pixel (to ~1e-5 px), intersected with the plane. Ground truth for the
// calibration tests.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <functional>

#include "core/camera_info.hpp"

namespace cp::calib::test {

/// Grey level (0..255) of the plane at plane coordinates (x, y) in metres.
using Albedo = std::function<double(double x, double y)>;

struct RenderOptions {
  int supersample = 3;
  double background = 90.0;   // where a ray misses the plane (behind the camera)
  double blur_sigma_px = 0.0; // optical blur after sampling
  double noise_sigma = 0.0;   // grey levels, Gaussian
  unsigned seed = 1;
};

class SyntheticCamera {
 public:
  explicit SyntheticCamera(const CameraIntrinsics& camera, int supersample = 3);
  /// Renders the plane z = 0 of frame P, posed at T_camera_plane, as gray 8 bit.
  cv::Mat render(const Eigen::Isometry3d& T_camera_plane, const Albedo& albedo, const RenderOptions& opt = {}) const;
  /// Pixel of a camera-frame point, with distortion (the forward model).
  cv::Point2d project(const Eigen::Vector3d& p_camera) const;
  const CameraIntrinsics& camera() const { return camera_; }

 private:
  CameraIntrinsics camera_;
  int supersample_;
  std::vector<cv::Point2d> rays_;  // normalised (x, y) per sub-pixel, row-major
};

/// Albedo of a chessboard with cols x rows inner corners; inner corner (c, r)
/// is at (c*square, r*square); white paper margin of one square.
Albedo chessboardAlbedo(int cols, int rows, double square);

/// Albedo from an image drawn at `pixels_per_metre` with its top-left pixel's
/// corner at plane (0, 0); `margin` metres of white paper around it.
Albedo imageAlbedo(const cv::Mat& gray, double pixels_per_metre, double margin);

/// T_camera_plane that puts plane point `centre` at pixel (u, v), `depth` metres
/// in front of the camera, tilted by roll/pitch/yaw (radians) about the plane axes.
Eigen::Isometry3d poseLookingAt(const CameraIntrinsics& camera, const Eigen::Vector3d& centre, double u, double v,
                                double depth, double roll, double pitch, double yaw);

}  // namespace cp::calib::test
