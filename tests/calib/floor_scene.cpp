#include "floor_scene.hpp"

#include <cmath>

#include "perception/tag_family.hpp"

namespace cp::calib::test {

const CameraIntrinsics& floorCamera() {
  static const CameraIntrinsics c = [] {
    CameraIntrinsics k;
    k.width = 960;
    k.height = 720;
    k.K = {560.0, 0.0, 482.0, 0.0, 558.0, 356.0, 0.0, 0.0, 1.0};
    k.D = {-0.12, 0.03, 0.0005, -0.0003, 0.0};
    return k;
  }();
  return c;
}

const SyntheticCamera& floorRenderer() {
  static const SyntheticCamera r(floorCamera(), 2);
  return r;
}

Eigen::Isometry3d trueWorldCamera() {
  // Straight down: image right = world -y, image down = world -x, optical axis = world -z.
  Eigen::Matrix3d down;
  down.col(0) = Eigen::Vector3d(0, -1, 0);
  down.col(1) = Eigen::Vector3d(-1, 0, 0);
  down.col(2) = Eigen::Vector3d(0, 0, -1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(12.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix() *
               down;
  // The optical axis meets the floor at (2.0, 1.5), 2.8 m from the camera.
  T.translation() = Eigen::Vector3d(2.0, 1.5, 0.0) - 2.8 * T.linear().col(2);
  return T;
}

std::vector<FloorTag> floorTags() {
  return {{10, 0.20, 0.9, 0.6, 0.0},  {11, 0.20, 3.3, 0.9, 0.5},   {12, 0.20, 0.9, 2.3, -0.8},
          {13, 0.20, 3.0, 2.5, 2.0},  {14, 0.20, 2.1, 1.6, M_PI},  {5, 0.16, 1.3, 0.9, 0.7}};
}

perception::TagLayout floorLayout() {
  perception::TagLayout l;
  l.family = "tag36h11";
  l.robot.id = 0;
  l.robot.size = 0.16;
  l.object.id = 1;
  l.object.size = 0.10;
  for (const auto& t : floorTags())
    if (t.id >= 10) l.anchors.push_back({t.id, t.size, t.x, t.y, t.yaw});
  return l;
}

cv::Mat renderFloor(const std::vector<FloorTag>& tags, const Eigen::Isometry3d& T_world_camera, unsigned seed) {
  static const perception::TagFamilyHandle family("tag36h11");
  struct Placed {
    cv::Mat bitmap;
    double cx, cy, top_x, top_y, right_x, right_y, cell, half_extent;
  };
  std::vector<Placed> placed;
  const int total = family.totalWidth();
  for (const auto& t : tags) {
    const double cell = t.size / family.widthAtBorder();
    // Top edge towards (cos yaw, sin yaw); right edge towards the top turned by -90 degrees.
    placed.push_back({family.bitmap(t.id), t.x, t.y, std::cos(t.yaw), std::sin(t.yaw), std::sin(t.yaw),
                      -std::cos(t.yaw), cell, 0.5 * total * cell});
  }
  const Albedo albedo = [&placed, total](double x, double y) {
    for (const auto& p : placed) {
      const double dx = x - p.cx, dy = y - p.cy;
      if (std::abs(dx) > 1.5 * p.half_extent || std::abs(dy) > 1.5 * p.half_extent) continue;
      const double right = dx * p.right_x + dy * p.right_y;  // along the tag's right edge
      const double up = dx * p.top_x + dy * p.top_y;         // along the tag's top edge
      const int col = static_cast<int>(std::floor(right / p.cell + 0.5 * total));
      const int row = static_cast<int>(std::floor(-up / p.cell + 0.5 * total));
      if (col < 0 || row < 0 || col >= total || row >= total) continue;
      return 25.0 + p.bitmap.at<unsigned char>(row, col) * (200.0 / 255.0);
    }
    return 140.0;  // floor
  };
  RenderOptions opt;
  opt.blur_sigma_px = 0.5;
  opt.noise_sigma = 2.0;
  opt.seed = seed;
  return floorRenderer().render(T_world_camera.inverse(), albedo, opt);
}

}  // namespace cp::calib::test
