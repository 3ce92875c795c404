// The 3-D mounting convention that the renderer, the onboard perception and
// the calibration share (core/tag_mount.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "core/tag_mount.hpp"

using namespace cp;

namespace {
void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << a.transpose() << " vs " << b.transpose();
}
}  // namespace

TEST(TagMount, AFaceUpTagWithYawZeroHasItsTopTowardsXAndItsRightTowardsMinusY) {
  const auto T = faceUpTag(1.0, 2.0, 0.0, 0.0);
  expectNear(T.linear().col(1), {1, 0, 0});
  expectNear(T.linear().col(0), {0, -1, 0});
  expectNear(T.linear().col(2), {0, 0, 1});
  expectNear(T.translation(), {1, 2, 0});
  // Turned by 90 degrees, the top points to +y.
  expectNear(faceUpTag(0, 0, 0, M_PI / 2).linear().col(1), {0, 1, 0});
}

TEST(TagMount, AnUprightTagFacesAlongItsYawWithItsTopUp) {
  const auto T = uprightTag(0.0, 0.0, 0.3, M_PI);  // on the -x face of an object, facing -x
  expectNear(T.linear().col(2), {-1, 0, 0});
  expectNear(T.linear().col(1), {0, 0, 1});
  // Seen by a viewer at -x looking towards +x, the tag's right is the viewer's right (-y).
  expectNear(T.linear().col(0), {0, -1, 0});
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

TEST(TagMount, ACameraPitchedDownLooksForwardAndDown) {
  const auto T = cameraOpticalPose(0.2, 0.0, 0.4, 0.0, 0.5, 0.0);
  const Eigen::Vector3d forward = T.linear().col(2);  // optical z
  EXPECT_GT(forward.x(), 0.0);
  EXPECT_NEAR(forward.z(), -std::sin(0.5), 1e-12);
  // Image right (optical x) is the robot's right (-y); image down (optical y) points down-forward.
  expectNear(T.linear().col(0), {0, -1, 0});
  EXPECT_LT(T.linear().col(1).z(), 0.0);
  expectNear(T.translation(), {0.2, 0.0, 0.4});
  // With no rotation the optical frame is the REP-103 optical frame.
  expectNear(cameraOpticalPose(0, 0, 0, 0, 0, 0).linear().col(2), {1, 0, 0});
}
