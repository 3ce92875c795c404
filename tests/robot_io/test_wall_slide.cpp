// Sliding along a static obstacle: inside the band the part of the command
// heading into the obstacle goes, the rest stays; outside it, or heading
// away, the command is untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "robot_io/wall_slide.hpp"

using cp::Pose2;
using cp::Twist2;
using cp::Vec2;
using cp::robot_io::slideAlongObstacle;

TEST(WallSlide, TheComponentIntoTheWallGoesInsideTheBandOnly) {
  // A wall above (away = -y), the robot facing +x, heading 10 degrees up into it.
  const Pose2 robot{1.0, 2.0, 0.0};
  const Twist2 cmd{0.15 * std::cos(0.1745), 0.15 * std::sin(0.1745), 0.3};
  const Twist2 slid = slideAlongObstacle(cmd, robot, Vec2(0.0, -1.0), 0.01, 0.03);
  EXPECT_NEAR(slid.vx, cmd.vx, 1e-12);  // along the face: kept
  EXPECT_NEAR(slid.vy, 0.0, 1e-12);     // into it: gone
  EXPECT_DOUBLE_EQ(slid.wz, 0.3);
  // Outside the band: unchanged.
  const Twist2 far = slideAlongObstacle(cmd, robot, Vec2(0.0, -1.0), 0.05, 0.03);
  EXPECT_DOUBLE_EQ(far.vy, cmd.vy);
  // Heading away from it: unchanged.
  const Twist2 away{0.1, -0.1, 0.0};
  EXPECT_DOUBLE_EQ(slideAlongObstacle(away, robot, Vec2(0.0, -1.0), 0.0, 0.03).vy, -0.1);
}

TEST(WallSlide, TheRobotsOwnHeadingIsTakenIntoAccount) {
  // The robot faces +y (yaw pi/2) with the wall on its world right (away = -x):
  // its command "left" (+vy, robot frame) is world -x, away from it: kept;
  // "right" (-vy) is world +x, into it: gone.
  const Pose2 robot{0.0, 0.0, M_PI / 2};
  EXPECT_NEAR(slideAlongObstacle(Twist2{0.1, 0.1, 0}, robot, Vec2(-1.0, 0.0), 0.0, 0.03).vy, 0.1, 1e-12);
  const Twist2 into = slideAlongObstacle(Twist2{0.1, -0.1, 0}, robot, Vec2(-1.0, 0.0), 0.0, 0.03);
  EXPECT_NEAR(into.vy, 0.0, 1e-12);
  EXPECT_NEAR(into.vx, 0.1, 1e-12);
}
