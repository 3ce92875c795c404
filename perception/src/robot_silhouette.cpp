#include "perception/robot_silhouette.hpp"

#include <algorithm>

namespace cp::perception {

std::vector<PlaneDisc> robotSilhouetteInPlane(const RobotSilhouette& robot, const Eigen::Vector3d& camera,
                                              double plane_height, double from_z, double margin, int samples) {
  std::vector<PlaneDisc> discs;
  const double H = camera.z();
  if (!robot.known || !(H > plane_height)) return discs;
  const double top = std::min(robot.height, H - 1e-3);
  const double bottom = std::clamp(from_z, 0.0, top);
  const cp::Vec2 nadir(camera.x(), camera.y());
  const int n = std::max(1, samples);
  for (int i = 0; i <= n; ++i) {
    const double z = bottom + (top - bottom) * i / n;
    const double s = (H - plane_height) / (H - z);
    discs.push_back({nadir + (robot.centre - nadir) * s, (robot.radius + margin) * s});
  }
  return discs;
}

bool robotHidesDisc(const RobotSilhouette& robot, const Eigen::Vector3d& camera, double plane_height,
                    const cp::Vec2& centre, double radius, double margin) {
  // Only the part of the body above the plane stands between it and the
  // camera; below it, the robot is behind the plane's points.
  if (robot.height <= plane_height) return false;
  for (const PlaneDisc& d : robotSilhouetteInPlane(robot, camera, plane_height, plane_height, margin))
    if ((centre - d.centre).norm() < d.radius + radius) return true;
  return false;
}

}  // namespace cp::perception
