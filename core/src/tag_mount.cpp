#include "core/tag_mount.hpp"

#include <cmath>

namespace cp {

namespace {

Eigen::Isometry3d fromAxes(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                           const Eigen::Vector3d& origin) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = origin;
  return T;
}

}  // namespace

Eigen::Isometry3d faceUpTag(double x, double y, double z, double yaw) {
  const Eigen::Vector3d top(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d normal(0.0, 0.0, 1.0);
  return fromAxes(top.cross(normal), top, normal, {x, y, z});
}

Eigen::Isometry3d uprightTag(double x, double y, double z, double yaw) {
  const Eigen::Vector3d normal(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d top(0.0, 0.0, 1.0);
  return fromAxes(top.cross(normal), top, normal, {x, y, z});
}

Eigen::Isometry3d bodyToOptical() {
  return fromAxes({0.0, -1.0, 0.0}, {0.0, 0.0, -1.0}, {1.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
}

Eigen::Isometry3d cameraOpticalPose(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  body.translation() = Eigen::Vector3d(x, y, z);
  return body * bodyToOptical();
}

}  // namespace cp
