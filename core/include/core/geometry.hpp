#pragma once
// Planar value types shared by every module. World frame follows ROS REP-103:
// x forward, y left, yaw counter-clockwise, metres and radians.
#include <Eigen/Core>
#include <cmath>

namespace cp {

using Vec2 = Eigen::Vector2d;

/// Planar pose: position and heading (yaw) in the world frame.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Vec2 position() const { return {x, y}; }
  /// A vector given in this pose's frame, expressed in the parent frame.
  Vec2 rotateToWorld(const Vec2& v) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
  }
  /// A world vector expressed in this pose's frame.
  Vec2 rotateToLocal(const Vec2& v) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
  }
  Vec2 transformToWorld(const Vec2& p) const { return position() + rotateToWorld(p); }
  Vec2 transformToLocal(const Vec2& p) const { return rotateToLocal(p - position()); }
};

/// A planar velocity in the robot frame (what the Robotino omnidrive takes).
struct Twist2 {
  double vx = 0.0;  ///< m/s, forward
  double vy = 0.0;  ///< m/s, left
  double wz = 0.0;  ///< rad/s, counter-clockwise

  bool isZero() const { return vx == 0.0 && vy == 0.0 && wz == 0.0; }
};

inline bool isFinite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
inline bool isFinite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}
inline bool isFinite(const Twist2& t) {
  return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.wz);
}

/// 2-D cross product (z of the 3-D cross product).
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Distance from point p to the segment a-b.
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace cp
