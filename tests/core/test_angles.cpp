#include <gtest/gtest.h>

#include "core/angles.hpp"
#include "core/geometry.hpp"

using namespace cp;

TEST(Angles, WrapStaysInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-2 * kPi - 0.1), -0.1, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(Angles, DiffIsShortestSignedRotation) {
  EXPECT_NEAR(angleDiff(0.1, -0.1), 0.2, 1e-12);
  EXPECT_NEAR(angleDiff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angleDiff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
}

TEST(Geometry, PoseTransformsRoundTrip) {
  const Pose2 p{1.0, 2.0, 0.7};
  const Vec2 q{3.0, -1.0};
  const Vec2 local = p.transformToLocal(q);
  EXPECT_NEAR((p.transformToWorld(local) - q).norm(), 0.0, 1e-12);
  const Pose2 east{0, 0, kPi / 2};
  EXPECT_NEAR((east.rotateToWorld(Vec2::UnitX()) - Vec2::UnitY()).norm(), 0.0, 1e-12);
}

TEST(Geometry, DistanceToSegmentHandlesEndsAndDegenerateSegments) {
  EXPECT_NEAR(distanceToSegment({0.5, 1.0}, {0, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distanceToSegment({2.0, 0.0}, {0, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distanceToSegment({3.0, 4.0}, {0, 0}, {0, 0}), 5.0, 1e-12);
}
