// What `ours` learns of a rail's rolling axis (control/object_response.hpp,
// RollingAxis) in the simulator's physics, on the caster cart whose rolling
// axis lies on its diagonal (0.30 x 0.20 m, 1.2 kg, axis 0.785 rad in its
// body frame, ratio 0.15: data/objects_carts.yaml cart_y0.785_r0.15).
// sim::World stepped directly, perfect sensing with the object's yaw, 30 Hz,
// the sine at w = 1.4 m, five start yaws, 20 s each; on every tick once the cart is
// told a rail, the learned axis (body frame) against the truth. Measured:
// told a rail on every start, median axis error 4.5 deg over the ticks (the
// linear mobility of object_response.hpp, learned from the same pushes:
// 17.1 deg, ClosedLoopResponse in test_closed_loop.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "control/reactive_controller.hpp"
#include "core/angles.hpp"
#include "ours_in_world.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"

using namespace cp;
using namespace cp::eval;

namespace {
const sim::ObjectSpec& diagonalCart() {
  static const std::vector<sim::ObjectSpec> set =
      sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects_carts.yaml");
  return sim::findObject(set, "cart_y0.785_r0.15");
}
}  // namespace

TEST(RailPushClosedLoop, OursLearnsTheDiagonalCartsRollingAxis) {
  const sim::ObjectSpec& spec = diagonalCart();
  std::vector<double> errors;
  int told = 0;
  for (double start_yaw : {0.3, 1.0, -0.5, 2.0, -1.2}) {
    cp::test::OursInWorld setup(spec, start_yaw);
    sim::World& world = setup.world();
    constexpr double kDt = 1.0 / 30.0;
    bool rail = false;
    for (int k = 0; k < 20 * 30; ++k) {
      control::SkillInput in{k * kDt, world.robotPose(), world.objectCentre(), spec.bounding_radius, true};
      in.object_yaw = world.objectPose().yaw;
      const control::SkillOutput o = setup.controller().step(in);
      if (o.state == control::PushState::Done || o.state == control::PushState::Failed) break;
      const control::RollingAxis& ra = setup.ours().rollingAxis();
      if (ra.rolls()) {
        rail = true;
        errors.push_back(std::abs(control::axisMisalignment(ra.axis(), spec.friction.easy_axis_yaw)));
      }
      world.setCommand(o.cmd);
      world.step(kDt);
    }
    told += rail;
  }
  ASSERT_GT(errors.size(), 100u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  std::printf("[measured] told a rail on %d of 5 starts; median axis error %.1f deg over %zu ticks, 90th percentile %.1f deg\n",
              told, 180.0 / kPi * median, errors.size(), 180.0 / kPi * errors[errors.size() * 9 / 10]);
  EXPECT_EQ(told, 5);
  EXPECT_LT(median, 8.0 * kPi / 180.0);
}
