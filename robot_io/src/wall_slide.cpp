#include "robot_io/wall_slide.hpp"

namespace cp::robot_io {

Twist2 slideAlongObstacle(const Twist2& cmd, const Pose2& robot, const Vec2& away, double gap, double band) {
  if (gap >= band || away.norm() < 1e-9) return cmd;
  const Vec2 n = robot.rotateToLocal(away.normalized());  // robot frame
  const Vec2 v(cmd.vx, cmd.vy);
  const double into = v.dot(n);
  if (into >= 0.0) return cmd;
  const Vec2 slide = v - into * n;
  return Twist2{slide.x(), slide.y(), cmd.wz};
}

}  // namespace cp::robot_io
