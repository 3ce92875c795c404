#pragma once
// The camera model of core::CameraIntrinsics as the renderer needs it:
// distortion of normalised coordinates (plumb_bob k1 k2 p1 p2 k3, rational
// k4 k5 k6, as OpenCV), its numerical inverse, and a per-pixel table of the
// undistorted ray through every pixel centre.
#include <Eigen/Dense>
#include <vector>

#include "core/camera_info.hpp"

namespace cp::sim {

class CameraRays {
 public:
  explicit CameraRays(const CameraIntrinsics& cam);

  /// Normalised undistorted (x, y) -> distorted pixel.
  Eigen::Vector2d normalisedToPixel(const Eigen::Vector2d& n) const;
  /// Pixel (OpenCV convention: integer coordinates at pixel centres) ->
  /// normalised undistorted (x, y), bilinear in the precomputed table (exact at
  /// pixel centres, error far below 1e-3 px in between).
  Eigen::Vector2d pixelToNormalised(double u, double v) const;
  /// The same, by Newton iteration on the distortion model (slow, exact).
  Eigen::Vector2d undistortPixel(double u, double v) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Eigen::Vector2d distort(const Eigen::Vector2d& n) const;
  int width_, height_;
  double fx_, fy_, cx_, cy_;
  double k_[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // k1 k2 p1 p2 k3 k4 k5 k6
  bool distorted_ = false;
  std::vector<float> table_;  // 2 floats per pixel, row-major
};

}  // namespace cp::sim
