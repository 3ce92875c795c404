#include "camera_rays.hpp"

#include <algorithm>
#include <cmath>

namespace cp::sim {

CameraRays::CameraRays(const CameraIntrinsics& cam)
    : width_(cam.width), height_(cam.height), fx_(cam.fx()), fy_(cam.fy()), cx_(cam.cx()), cy_(cam.cy()) {
  for (std::size_t i = 0; i < cam.D.size() && i < 8; ++i) k_[i] = cam.D[i];
  distorted_ = cam.hasDistortion();
  table_.resize(static_cast<std::size_t>(width_) * height_ * 2);
  for (int v = 0; v < height_; ++v) {
    // Warm start along the row: neighbouring pixels have neighbouring rays.
    for (int u = 0; u < width_; ++u) {
      const Eigen::Vector2d n = undistortPixel(u, v);
      const std::size_t i = (static_cast<std::size_t>(v) * width_ + u) * 2;
      table_[i] = static_cast<float>(n.x());
      table_[i + 1] = static_cast<float>(n.y());
    }
  }
}

Eigen::Vector2d CameraRays::distort(const Eigen::Vector2d& n) const {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double radial = (1.0 + k_[0] * r2 + k_[1] * r4 + k_[4] * r6) / (1.0 + k_[5] * r2 + k_[6] * r4 + k_[7] * r6);
  return {x * radial + 2.0 * k_[2] * x * y + k_[3] * (r2 + 2.0 * x * x),
          y * radial + k_[2] * (r2 + 2.0 * y * y) + 2.0 * k_[3] * x * y};
}

Eigen::Vector2d CameraRays::normalisedToPixel(const Eigen::Vector2d& n) const {
  const Eigen::Vector2d d = distorted_ ? distort(n) : n;
  return {fx_ * d.x() + cx_, fy_ * d.y() + cy_};
}

Eigen::Vector2d CameraRays::undistortPixel(double u, double v) const {
  const Eigen::Vector2d target((u - cx_) / fx_, (v - cy_) / fy_);
  if (!distorted_) return target;
  Eigen::Vector2d n = target;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d r = distort(n) - target;
    if (r.squaredNorm() < 1e-26) break;
    constexpr double h = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) = (distort(n + Eigen::Vector2d(h, 0)) - distort(n - Eigen::Vector2d(h, 0))) / (2 * h);
    J.col(1) = (distort(n + Eigen::Vector2d(0, h)) - distort(n - Eigen::Vector2d(0, h))) / (2 * h);
    const double det = J.determinant();
    if (std::abs(det) < 1e-12) break;
    n -= J.inverse() * r;
  }
  return n;
}

Eigen::Vector2d CameraRays::pixelToNormalised(double u, double v) const {
  // Outside the table (the half pixel beyond the border) extrapolate linearly.
  // Truncation is floor here: u, v >= -1 on the image (a negative one is
  // clamped to 0 either way), and this runs for every ray of every frame.
  const int u0 = std::clamp(static_cast<int>(u), 0, std::max(0, width_ - 2));
  const int v0 = std::clamp(static_cast<int>(v), 0, std::max(0, height_ - 2));
  const double a = u - u0, b = v - v0;
  auto at = [&](int uu, int vv) {
    const std::size_t i = (static_cast<std::size_t>(vv) * width_ + uu) * 2;
    return Eigen::Vector2d(table_[i], table_[i + 1]);
  };
  const int u1 = std::min(u0 + 1, width_ - 1), v1 = std::min(v0 + 1, height_ - 1);
  return (1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u1, v0) + (1 - a) * b * at(u0, v1) + a * b * at(u1, v1);
}

}  // namespace cp::sim
