#include "perception/robot_silhouette.hpp"

#include <algorithm>

namespace cp::perception {

namespace {
constexpr int kHideSamples = 8;  // discs between the plane and the robot's top, as robotSilhouetteInPlane's default
}  // namespace

PlaneDisc robotDiscInPlane(const RobotSilhouette& robot, const Eigen::Vector3d& camera, double plane_height, double z,
                           double margin) {
  const double H = camera.z();
  const double s = (H - plane_height) / (H - z);
  const cp::Vec2 nadir(camera.x(), camera.y());
  return {nadir + (robot.centre - nadir) * s, (robot.radius + margin) * s};
}

std::vector<PlaneDisc> robotSilhouetteInPlane(const RobotSilhouette& robot, const Eigen::Vector3d& camera,
                                              double plane_height, double from_z, double margin, int samples) {
  std::vector<PlaneDisc> discs;
  const double H = camera.z();
  if (!robot.known || !(H > plane_height)) return discs;
  const double top = std::min(robot.height, H - 1e-3);
  const double bottom = std::clamp(from_z, 0.0, top);
  const int n = std::max(1, samples);
  discs.reserve(n + 1);
  for (int i = 0; i <= n; ++i)
    discs.push_back(robotDiscInPlane(robot, camera, plane_height, bottom + (top - bottom) * i / n, margin));
  return discs;
}

bool robotHidesDisc(const RobotSilhouette& robot, const Eigen::Vector3d& camera, double plane_height,
                    const cp::Vec2& centre, double radius, double margin) {
  // Only the part of the body above the plane stands between it and the
  // camera; below it, the robot is behind the plane's points.
  const double H = camera.z();
  if (!robot.known || robot.height <= plane_height || !(H > plane_height)) return false;
  const double top = std::min(robot.height, H - 1e-3);
  for (int i = 0; i <= kHideSamples; ++i) {
    const double z = plane_height + (top - plane_height) * i / kHideSamples;
    const PlaneDisc d = robotDiscInPlane(robot, camera, plane_height, z, margin);
    if ((centre - d.centre).norm() < d.radius + radius) return true;
  }
  return false;
}

}  // namespace cp::perception
