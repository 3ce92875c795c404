// A world holding several objects: the first stays "the object", each is
// read by its index, the pushed one is chosen, one taken away no longer
// collides, and the paths add up for the interaction effort.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "sim/world.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

ObjectSpec box(const std::string& name, double mass = 1.5) {
  ObjectSpec o;
  o.name = name;
  o.mass = mass;
  o.parts = {makeBoxPart(0.30, 0.20)};
  o.friction.coefficient = 0.4;
  finalizeObjectSpec(o, name);
  return o;
}

void drive(World& w, const Twist2& cmd, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds * 30); ++k) {
    w.setCommand(cmd);
    w.step(1.0 / 30.0);
  }
}

}  // namespace

TEST(WorldObjects, FurtherObjectsAreReadByIndexAndTheFirstStaysTheObject) {
  World w(WorldParams{}, box("a"), nullptr, {-0.45, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  EXPECT_EQ(w.objectCount(), 1);
  EXPECT_EQ(w.addObject(box("b", 3.0), {2.0, 1.0, 0.5}), 1);
  EXPECT_EQ(w.addObject(box("c"), {-2.0, 1.0, 0.0}), 2);
  EXPECT_EQ(w.objectCount(), 3);
  EXPECT_EQ(w.object().name, "a");
  EXPECT_EQ(w.object(1).name, "b");
  EXPECT_DOUBLE_EQ(w.object(1).mass, 3.0);
  EXPECT_NEAR(w.objectPose(1).x, 2.0, 1e-6);
  EXPECT_NEAR(w.objectPose(1).yaw, 0.5, 1e-6);
  EXPECT_NEAR(w.objectRadius(2), w.objectRadius(), 1e-12);
  EXPECT_EQ(w.pushedObject(), 0);
  w.setPushedObject(1);
  EXPECT_EQ(w.object().name, "b");
  EXPECT_NEAR(w.objectCentre().x(), w.objectCentre(1).x(), 1e-12);
  EXPECT_THROW(w.objectPose(3), InputError);
  EXPECT_THROW(w.setPushedObject(-1), InputError);
}

TEST(WorldObjects, AnObjectOnTheRobotOrAnotherIsRefused) {
  World w(WorldParams{}, box("a"), nullptr, {-0.45, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  EXPECT_THROW(w.addObject(box("on_robot"), {-0.5, 0.1, 0.0}), InputError);
  try {
    w.addObject(box("on_a"), {0.1, 0.05, 0.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'on_a' overlaps object 0"), std::string::npos) << e.what();
  }
  EXPECT_EQ(w.objectCount(), 1);
}

TEST(WorldObjects, PushingOneShovesTheNextAndThePathsAddUp) {
  // b lies just ahead of a: pushing a along +x shoves b too.
  World w(WorldParams{}, box("a"), nullptr, {-0.45, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  w.addObject(box("b"), {0.40, 0.0, 0.0});
  drive(w, {0.15, 0.0, 0.0}, 4.0);
  EXPECT_GT(w.objectPath(0), 0.3);
  EXPECT_GT(w.objectPath(1), 0.2);
  EXPECT_GT(w.objectPose(1).x, 0.6);
  EXPECT_NEAR(w.robotPath(), w.robotPose().x + 0.45, 0.02);
}

TEST(WorldObjects, AnObjectTakenAwayNoLongerCollides) {
  World w(WorldParams{}, box("a"), nullptr, {-0.45, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  w.addObject(box("b"), {0.40, 0.0, 0.0});
  w.removeObject(1);
  EXPECT_TRUE(w.objectRemoved(1));
  EXPECT_FALSE(w.objectRemoved(0));
  drive(w, {0.15, 0.0, 0.0}, 4.0);
  EXPECT_GT(w.objectPose(0).x, 0.3);               // a went through where b was
  EXPECT_NEAR(w.objectPose(1).x, 0.40, 1e-6);      // b stays where it was taken
  EXPECT_DOUBLE_EQ(w.objectPath(1), 0.0);
}
