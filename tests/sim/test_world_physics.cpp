// Physics sanity of the object's floor friction: rest stays rest,
// a sliding box stops where Coulomb friction says, an offset centre of mass
// or a sticky corner turns the object the predicted way, a wheeled toy rolls
// farther along its wheels.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/object_set.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

using cp::test::defaultObjects;

namespace {

// Robot parked far away so that only the object moves.
World worldWith(const ObjectSpec& o, const WorldParams& p = {}) {
  return World(p, o, nullptr, Pose2{-5.0, -5.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
}

double slideDistance(World& w, const Vec2& v0, double seconds) {
  w.setObjectVelocity(v0, 0.0);
  w.step(seconds);
  return w.objectPose().position().norm();
}

ObjectSpec boxWithCom(const Vec2& com) {
  ObjectSpec s;
  s.name = "test_box";
  s.mass = 1.0;
  s.height = 0.2;
  s.com_offset = com;
  s.parts = {makeBoxPart(0.30, 0.20)};
  s.friction.coefficient = 0.4;
  finalizeObjectSpec(s, "test");
  return s;
}

// Robot starts behind the object (-x), centred on y = 0, and drives +x.
double yawAfterPush(const ObjectSpec& o, double seconds = 3.0) {
  const double start = -(o.bounding_radius + 0.23 + 0.03);
  World w(WorldParams{}, o, nullptr, Pose2{start, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
  w.setCommand({0.15, 0.0, 0.0});
  w.step(seconds);
  EXPECT_GT(w.objectPose().x, 0.05) << "the object was pushed";
  return w.objectPose().yaw;
}

}  // namespace

TEST(WorldPhysics, ObjectAtRestStaysAtRest) {
  for (const ObjectSpec& o : defaultObjects()) {
    World w = worldWith(o);
    w.step(5.0);
    const Pose2 p = w.objectPose();
    EXPECT_LT(std::hypot(p.x, p.y), 1e-6) << o.name;
    EXPECT_LT(std::abs(p.yaw), 1e-6) << o.name;
  }
}

TEST(WorldPhysics, SupportPointsPutThePressureCentreAtTheCentreOfMass) {
  for (const ObjectSpec& o : defaultObjects()) {
    World w = worldWith(o);
    Vec2 centre = Vec2::Zero();
    double total = 0.0;
    for (const auto& [p, share] : w.supportPoints()) {
      centre += share * p;
      total += share;
      EXPECT_TRUE(o.contains(p)) << o.name;
    }
    EXPECT_NEAR(total, 1.0, 1e-9) << o.name;
    EXPECT_NEAR((centre - o.com_offset).norm(), 0.0, 1e-9) << o.name;
    EXPECT_GE(w.supportPoints().size(), 3u) << o.name;
    EXPECT_LE(static_cast<int>(w.supportPoints().size()), WorldParams{}.max_support_points) << o.name;
  }
}

TEST(WorldPhysics, SlidingBoxStopsWhereCoulombFrictionPredicts) {
  // d = v0^2 / (2 mu g), for any mass.
  for (const char* name : {"low_friction_slider", "large_box", "heavy_box"}) {
    const ObjectSpec& o = cp::test::defaultObject(name);
    World w = worldWith(o);
    const double v0 = 0.6;
    const double predicted = v0 * v0 / (2.0 * o.friction.coefficient * 9.81);
    const double d = slideDistance(w, {v0, 0.0}, 3.0);
    std::cout << name << ": slid " << d << " m, predicted " << predicted << " m\n";
    EXPECT_NEAR(d, predicted, 0.03 * predicted + 0.002) << name;
    EXPECT_LT(w.objectVelocityWorld().vx, 1e-4) << name << " has stopped";
  }
}

TEST(WorldPhysics, FloorFrictionScaleShortensTheSlide) {
  const ObjectSpec& o = cp::test::defaultObject("low_friction_slider");
  World base = worldWith(o);
  WorldParams rough;
  rough.floor_friction_scale = 2.0;
  World carpet = worldWith(o, rough);
  const double d1 = slideDistance(base, {0.5, 0.0}, 3.0);
  const double d2 = slideDistance(carpet, {0.5, 0.0}, 3.0);
  EXPECT_NEAR(d2, 0.5 * d1, 0.05 * d1);
}

TEST(WorldPhysics, OffsetCentreOfMassTurnsTowardsTheHeavySide) {
  // Pushed through its geometric centre, a box whose mass sits to its left
  // (+y) yaws counter-clockwise: the push line passes right of the centre of
  // friction, which is the centre of mass.
  const double left = yawAfterPush(boxWithCom({0.0, 0.06}));
  const double right = yawAfterPush(boxWithCom({0.0, -0.06}));
  const double centred = yawAfterPush(boxWithCom({0.0, 0.0}));
  std::cout << "yaw after push: com left " << left << ", right " << right << ", centred " << centred << "\n";
  EXPECT_GT(left, 0.1);
  EXPECT_LT(right, -0.1);
  EXPECT_NEAR(left, -right, 0.02);  // mirror images
  EXPECT_LT(std::abs(centred), 0.02);
}

TEST(WorldPhysics, StickyCornerTurnsTheBox) {
  // The sticky front-left corner holds that side back: the box first yaws
  // towards it (counter-clockwise), then keeps turning as the bumper slides
  // on its smooth side; it does not go straight like the uniform box.
  const ObjectSpec& o = cp::test::defaultObject("sticky_corner_box");
  const double early = yawAfterPush(o, 1.0);
  const double late = yawAfterPush(o, 5.0);
  std::cout << "sticky corner box yaw after 1 s: " << early << ", after 5 s: " << late << "\n";
  EXPECT_GT(early, 0.02);
  EXPECT_GT(std::abs(late), 0.1);
  ObjectSpec uniform = o;
  uniform.friction.patches.clear();
  EXPECT_LT(std::abs(yawAfterPush(uniform, 5.0)), 0.01);
}

TEST(WorldPhysics, WheeledToySlidesFartherAlongItsEasyAxis) {
  const ObjectSpec& o = cp::test::defaultObject("wheeled_toy");
  World along = worldWith(o);
  World across = worldWith(o);
  const double d_along = slideDistance(along, {0.4, 0.0}, 5.0);
  const double d_across = slideDistance(across, {0.0, 0.4}, 5.0);
  const double mu = o.friction.coefficient;
  std::cout << "wheeled toy: along " << d_along << " m, across " << d_across << " m\n";
  EXPECT_GT(d_along, 5.0 * d_across);
  EXPECT_NEAR(d_along, 0.16 / (2 * mu * o.friction.easy_axis_ratio * 9.81), 0.1 * d_along);
  EXPECT_NEAR(d_across, 0.16 / (2 * mu * 9.81), 0.1 * d_across);
  // Rolling along its axis it keeps its heading.
  EXPECT_LT(std::abs(along.objectPose().yaw), 1e-3);
  EXPECT_LT(std::abs(along.objectPose().y), 1e-3);
}

TEST(WorldPhysics, HeavyBoxIsPushedButSlowsTheRobotLittle) {
  const ObjectSpec& o = cp::test::defaultObject("heavy_box");
  const double start = -(o.bounding_radius + 0.23 + 0.02);
  World w(WorldParams{}, o, nullptr, Pose2{start, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
  w.setCommand({0.15, 0.0, 0.0});
  w.step(3.0);
  EXPECT_TRUE(w.robotObjectContact());
  EXPECT_NEAR(w.robotVelocity().vx, 0.15, 0.01);
  EXPECT_GT(w.objectPose().x, 0.25);
}

TEST(WorldPhysics, TooHeavyForTheMotorsStopsTheRobot) {
  ObjectSpec o = cp::test::defaultObject("heavy_box");
  o.mass = 100.0;  // 0.7 * 100 kg * g = 687 N of friction > 250 N of traction
  WorldParams p;
  World w(p, o, nullptr, Pose2{-0.42, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
  w.setCommand({0.15, 0.0, 0.0});
  w.step(3.0);
  EXPECT_LT(w.objectPose().x, 0.01);
  EXPECT_LT(std::abs(w.robotVelocity().vx), 0.01);
}

TEST(WorldPhysics, SliderPushedThenReleasedStopsWhereFrictionPredicts) {
  // The robot pushes the slippery box, then brakes harder (1 m/s^2) than
  // floor friction brakes the box (mu g = 0.78 m/s^2): the box leaves the
  // bumper and slides v^2 / (2 mu g) further.
  const ObjectSpec& o = cp::test::defaultObject("low_friction_slider");
  const double start = -(o.bounding_radius + 0.23 + 0.01);
  World w(WorldParams{}, o, nullptr, Pose2{start, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
  w.setCommand({0.3, 0.0, 0.0});
  w.step(2.0);
  ASSERT_TRUE(w.robotObjectContact());
  w.setCommand({});
  double release_x = 0.0, release_v = 0.0;
  for (int k = 0; k < 200 && release_v == 0.0; ++k) {
    w.step(0.005);
    if (!w.robotObjectContact()) {
      release_x = w.objectPose().x;
      release_v = w.objectVelocityWorld().vx;
    }
  }
  ASSERT_GT(release_v, 0.2) << "the box separated from the braking robot";
  w.step(3.0);
  const double slid = w.objectPose().x - release_x;
  const double predicted = release_v * release_v / (2.0 * o.friction.coefficient * 9.81);
  std::cout << "released at " << release_v << " m/s, slid " << slid << " m, predicted " << predicted << " m\n";
  EXPECT_NEAR(slid, predicted, 0.05 * predicted);
  EXPECT_GT(w.objectPose().x - w.robotPose().x, 0.23 + 0.09 + 0.005) << "a gap opened (box half-length 0.09)";
}

TEST(WorldPhysics, ARobotTurningWhileItPushesDragsTheObjectSideways) {
  // The bumper's Coulomb friction (contact_friction) acts on what it touches
  // when the robot turns: turning counter-clockwise, the bumper's front
  // moves to the robot's left and takes the object with it. This is why
  // `ours` turns to face the object quickly (control/README.md, "The bumper
  // drags what it touches"); a frictionless bumper does not drag.
  auto lateralAfterTurn = [](ObjectSpec o, double contact_friction, double wz) {
    o.contact_friction = contact_friction;
    finalizeObjectSpec(o, "test");
    const double start = -(o.bounding_radius + 0.23 + 0.005);
    World w(WorldParams{}, o, nullptr, Pose2{start, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
    w.setCommand({0.05, 0.0, 0.0});
    w.step(1.0);  // the bumper meets the box and pushes it
    EXPECT_TRUE(w.robotObjectContact());
    const double y0 = w.objectPose().y;
    w.setCommand({0.05, 0.0, wz});
    w.step(1.0);
    return w.objectPose().y - y0;
  };
  const ObjectSpec box = boxWithCom({0.0, 0.0});
  const double straight = lateralAfterTurn(box, 0.3, 0.0);
  const double ccw = lateralAfterTurn(box, 0.3, 0.8);
  const double cw = lateralAfterTurn(box, 0.3, -0.8);
  const double frictionless = lateralAfterTurn(box, 0.01, 0.8);
  std::cout << "[measured] box moved sideways in 1 s: straight " << straight << " m, turning ccw " << ccw
            << " m, cw " << cw << " m, ccw with a frictionless bumper " << frictionless << " m\n";
  EXPECT_LT(std::abs(straight), 0.002);
  EXPECT_GT(ccw, 0.01);
  EXPECT_LT(cw, -0.01);
  EXPECT_LT(std::abs(frictionless), 0.25 * ccw);
}
