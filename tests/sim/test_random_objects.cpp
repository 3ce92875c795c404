// Random objects (sim/random_objects.hpp): a seed gives one set, every
// object lies in the documented ranges (sim/README.md, "Random objects"),
// every shape class is drawn, the feasibility rule keeps out what the
// robot cannot slide, and a drawn set written as objects.yaml reads back
// field for field.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/object_class.hpp"
#include "sim/object_movability.hpp"
#include "sim/object_set_writer.hpp"
#include "sim/random_objects.hpp"
#include "sim/world.hpp"
#include "fresh_dir.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

// Exact equality of everything loadObjectSet reads.
void expectSameSpec(const ObjectSpec& a, const ObjectSpec& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.com_offset, b.com_offset);
  EXPECT_EQ(a.contact_friction, b.contact_friction);
  EXPECT_EQ(a.colour_rgb, b.colour_rgb);
  EXPECT_EQ(a.bounding_centre, b.bounding_centre);
  EXPECT_EQ(a.bounding_radius, b.bounding_radius);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(a.parts[i].kind, b.parts[i].kind);
    EXPECT_EQ(a.parts[i].centre, b.parts[i].centre);
    EXPECT_EQ(a.parts[i].radius, b.parts[i].radius);
    EXPECT_EQ(a.parts[i].vertices, b.parts[i].vertices);
  }
  const FrictionModel &fa = a.friction, &fb = b.friction;
  EXPECT_EQ(fa.coefficient, fb.coefficient);
  EXPECT_EQ(fa.easy_axis_ratio, fb.easy_axis_ratio);
  EXPECT_EQ(fa.easy_axis_yaw, fb.easy_axis_yaw);
  EXPECT_EQ(fa.support_spacing, fb.support_spacing);
  ASSERT_EQ(fa.patches.size(), fb.patches.size());
  for (std::size_t i = 0; i < fa.patches.size(); ++i) {
    EXPECT_EQ(fa.patches[i].centre, fb.patches[i].centre);
    EXPECT_EQ(fa.patches[i].radius, fb.patches[i].radius);
    EXPECT_EQ(fa.patches[i].scale, fb.patches[i].scale);
  }
}

bool within(double v, Range r) { return v >= r.lo && v <= r.hi; }

// Centroid of the footprint, sampled independently of the generator (a
// finer grid).
Vec2 centroidOf(const ObjectSpec& s) {
  constexpr int kN = 320;
  const double r = s.bounding_radius, step = 2.0 * r / kN;
  Vec2 sum = Vec2::Zero();
  int n = 0;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      const Vec2 p = s.bounding_centre + Vec2(-r + (i + 0.5) * step, -r + (j + 0.5) * step);
      if (s.contains(p)) {
        sum += p;
        ++n;
      }
    }
  return sum / n;
}

// How far the footprint reaches from `from` along unit vector `u`.
double reach(const ObjectSpec& s, const Vec2& from, const Vec2& u) {
  double h = 0.0;
  for (const ObjectPart& p : s.parts) {
    if (p.kind == ObjectPart::Kind::Circle) h = std::max(h, (p.centre - from).dot(u) + p.radius);
    for (const Vec2& v : p.vertices) h = std::max(h, (v - from).dot(u));
  }
  return h;
}

WorldParams defaultWorld() { return WorldParams{}; }

}  // namespace

TEST(RandomObjects, SameSeedGivesTheSameSet) {
  const RandomObjectDraw a = drawRandomObjects(40, 7, defaultWorld());
  const RandomObjectDraw b = drawRandomObjects(40, 7, defaultWorld());
  ASSERT_EQ(a.objects.size(), 40u);
  ASSERT_EQ(b.objects.size(), 40u);
  for (std::size_t i = 0; i < a.objects.size(); ++i) expectSameSpec(a.objects[i], b.objects[i]);
  EXPECT_EQ(a.shapes, b.shapes);
  EXPECT_EQ(a.immovable_redrawn, b.immovable_redrawn);
  EXPECT_EQ(a.shape_redrawn, b.shape_redrawn);
}

TEST(RandomObjects, FirstObjectsDoNotDependOnTheCount) {
  const RandomObjectDraw few = drawRandomObjects(6, 3, defaultWorld());
  const RandomObjectDraw many = drawRandomObjects(25, 3, defaultWorld());
  for (std::size_t i = 0; i < few.objects.size(); ++i) expectSameSpec(few.objects[i], many.objects[i]);
}

TEST(RandomObjects, DifferentSeedsGiveDifferentObjects) {
  const RandomObjectDraw a = drawRandomObjects(30, 7, defaultWorld());
  const RandomObjectDraw b = drawRandomObjects(30, 8, defaultWorld());
  EXPECT_NE(objectSetYaml(a.objects), objectSetYaml(b.objects));
  int same_mass = 0;
  for (std::size_t i = 0; i < a.objects.size(); ++i) same_mass += a.objects[i].mass == b.objects[i].mass;
  EXPECT_LE(same_mass, 1);  // masses to 1 g, log-uniform over 0.1-8 kg: a coincidence at most
  // Objects of one seed differ from each other too (each has its own stream).
  std::set<double> masses;
  for (const ObjectSpec& o : a.objects) masses.insert(o.mass);
  EXPECT_GE(masses.size(), 28u);
}

TEST(RandomObjects, EveryObjectLiesInTheDocumentedRanges) {
  const RandomObjectDraw d = drawRandomObjects(400, 11, defaultWorld());
  std::set<std::string> names;
  int anisotropic = 0;
  for (std::size_t i = 0; i < d.objects.size(); ++i) {
    const ObjectSpec& o = d.objects[i];
    SCOPED_TRACE(o.name);
    EXPECT_TRUE(names.insert(o.name).second);
    EXPECT_TRUE(within(o.bounding_radius, kRandomBoundingRadius)) << o.bounding_radius;
    EXPECT_NEAR(o.bounding_centre.norm(), 0.0, 5e-4);  // the body origin (the tag) at the bounding centre
    EXPECT_TRUE(within(o.mass, kRandomMass)) << o.mass;
    EXPECT_TRUE(within(o.friction.coefficient, kRandomFloorFriction)) << o.friction.coefficient;
    EXPECT_TRUE(within(o.contact_friction, kRandomContactFriction)) << o.contact_friction;
    EXPECT_TRUE(within(o.height, kRandomHeight)) << o.height;
    EXPECT_LE(o.friction.patches.size(), std::size_t(kRandomMaxPatches));
    for (const FrictionPatch& p : o.friction.patches) {
      EXPECT_TRUE(o.contains(p.centre));
      EXPECT_TRUE(within(p.scale, kRandomPatchScale)) << p.scale;
      EXPECT_GE(p.radius, kRandomPatchRadius.lo * o.bounding_radius - 1e-4);
      EXPECT_LE(p.radius, kRandomPatchRadius.hi * o.bounding_radius + 1e-4);
    }
    EXPECT_TRUE(within(o.friction.easy_axis_ratio, kRandomEasyAxisRatio)) << o.friction.easy_axis_ratio;
    EXPECT_TRUE(within(o.friction.easy_axis_yaw, kRandomEasyAxisYaw)) << o.friction.easy_axis_yaw;
    if (isAnisotropic(o)) ++anisotropic;
    // Centre of mass: inside, and at most 60 % of the half-extent from the
    // centroid in its own direction (tolerance: the sampled centroids and the
    // 0.1 mm rounding).
    EXPECT_TRUE(o.contains(o.com_offset));
    const Vec2 c = centroidOf(o);
    const Vec2 off = o.com_offset - c;
    if (off.norm() > 1e-9) {
      EXPECT_LE(off.norm(), kRandomComFraction * reach(o, c, off.normalized()) + 0.01 * o.bounding_radius)
          << off.transpose();
    }
    for (const ObjectPart& p : o.parts)
      if (p.kind == ObjectPart::Kind::Polygon) {
        EXPECT_GE(p.vertices.size(), std::size_t(kRandomPolygonSides.lo));
        EXPECT_LE(p.vertices.size(), std::size_t(kRandomPolygonSides.hi));
      }
    if (d.shapes[i] == RandomShape::Union) {
      EXPECT_GE(o.parts.size(), 2u);
      EXPECT_LE(o.parts.size(), 3u);
    }
  }
  // A third anisotropic: 133 expected of 400 (binomial sd 9.4).
  EXPECT_GT(anisotropic, 100);
  EXPECT_LT(anisotropic, 167);
}

TEST(RandomObjects, CoversEveryShapeClassAndKind) {
  const RandomObjectDraw d = drawRandomObjects(200, 2, defaultWorld());
  std::map<ShapeClass, int> classes;
  std::set<std::size_t> sides;
  std::set<std::string> union_kinds;
  int strongly_anisotropic = 0;
  std::set<int> axis_quarters;  // the easy axis in each quarter of [0, pi)
  std::set<int> com_shares;     // centre-of-mass offsets spread over the range
  for (std::size_t i = 0; i < d.objects.size(); ++i) {
    const ObjectSpec& o = d.objects[i];
    const ShapeClass c = shapeClassOf(o);
    ++classes[c];
    // The class the generator drew is the one a reader of the file sees.
    EXPECT_EQ(shapeClassName(c), d.shapes[i] == RandomShape::Circle    ? "circle"
                                 : d.shapes[i] == RandomShape::Box     ? "box"
                                 : d.shapes[i] == RandomShape::Polygon ? "polygon"
                                                                       : "union")
        << o.name;
    if (c == ShapeClass::Polygon) sides.insert(o.parts[0].vertices.size());
    if (c == ShapeClass::Union) union_kinds.insert(o.name.substr(o.name.rfind('_') + 1));
    if (isAnisotropic(o) && o.friction.easy_axis_ratio <= 0.3) {
      ++strongly_anisotropic;
      axis_quarters.insert(static_cast<int>(o.friction.easy_axis_yaw / (0.25 * kPi)));
    }
    com_shares.insert(static_cast<int>(5.0 * o.com_offset.norm() / o.bounding_radius));
  }
  for (ShapeClass c : {ShapeClass::Circle, ShapeClass::Box, ShapeClass::Polygon, ShapeClass::Union})
    EXPECT_GE(classes[c], 30) << shapeClassName(c);  // 50 expected each
  EXPECT_EQ(sides, (std::set<std::size_t>{3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(union_kinds, (std::set<std::string>{"L", "T", "U"}));
  EXPECT_GE(strongly_anisotropic, 15);
  EXPECT_GE(axis_quarters.size(), 4u);
  EXPECT_GE(com_shares.size(), 3u);
}

TEST(RandomObjects, EveryObjectBuildsAWorld) {
  // Box2D takes every part as drawn (no polygon it would weld or drop).
  const RandomObjectDraw d = drawRandomObjects(120, 5, defaultWorld());
  for (const ObjectSpec& o : d.objects) {
    SCOPED_TRACE(o.name);
    EXPECT_NO_THROW(World(defaultWorld(), o, nullptr, Pose2{2.0, 0.0, 0.0}, Pose2{0.0, 0.0, 0.3}, 1));
  }
}

TEST(RandomObjects, DrawnSetReadsBackFieldForField) {
  const RandomObjectDraw d = drawRandomObjects(80, 9, defaultWorld());
  const auto dir = cp::test::freshDir("random_objects_round_trip");
  const auto file = dir / "objects.yaml";
  writeObjectSet(d.objects, file, "drawn by the test\nsecond line");
  const std::vector<ObjectSpec> back = loadObjectSet(file);
  ASSERT_EQ(back.size(), d.objects.size());
  for (std::size_t i = 0; i < back.size(); ++i) expectSameSpec(d.objects[i], back[i]);
  // Written again, the text is the same: nothing drifts on a second pass.
  EXPECT_EQ(objectSetYaml(back, "drawn by the test\nsecond line"),
            objectSetYaml(d.objects, "drawn by the test\nsecond line"));
  // Boxes and union parts are written as readable boxes.
  EXPECT_NE(objectSetYaml(d.objects).find("- box: {size: "), std::string::npos);
}

TEST(RandomObjects, ShippedSetReadsBackFieldForField) {
  const std::vector<ObjectSpec> shipped = loadObjectSet(defaultObjectSetPath(CP_SOURCE_DIR));
  const auto file = cp::test::freshDir("shipped_round_trip") / "objects.yaml";
  writeObjectSet(shipped, file);
  const std::vector<ObjectSpec> back = loadObjectSet(file);
  ASSERT_EQ(back.size(), shipped.size());
  for (std::size_t i = 0; i < back.size(); ++i) expectSameSpec(shipped[i], back[i]);
}

TEST(RandomObjects, NoDrawnObjectNeedsMoreThanTheDriveForce) {
  const WorldParams world = defaultWorld();
  const RandomObjectDraw d = drawRandomObjects(300, 4, world);
  for (const ObjectSpec& o : d.objects) EXPECT_LE(easiestSlidingForce(o, world), world.max_drive_force) << o.name;
  // A weaker robot (20 N): the rule refuses draws and every object kept stays
  // under the weaker limit; the shapes are drawn as before.
  WorldParams weak = world;
  weak.max_drive_force = 20.0;
  const RandomObjectDraw w = drawRandomObjects(300, 4, weak);
  EXPECT_GT(w.immovable_redrawn, d.immovable_redrawn);
  EXPECT_GT(w.immovable_redrawn, 10);
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    EXPECT_LE(easiestSlidingForce(w.objects[i], weak), 20.0) << w.objects[i].name;
    EXPECT_EQ(w.objects[i].parts.size(), d.objects[i].parts.size());
    EXPECT_EQ(w.objects[i].bounding_radius, d.objects[i].bounding_radius);
  }
}

TEST(RandomObjects, SlidingForceIsFrictionTimesWeightAlongTheEasyAxis) {
  ObjectSpec box;
  box.name = "box";
  box.mass = 3.0;
  box.parts = {makeBoxPart(0.3, 0.2)};
  box.friction.coefficient = 0.5;
  finalizeObjectSpec(box, "test");
  WorldParams w;
  w.floor_friction_scale = 1.2;
  EXPECT_NEAR(easiestSlidingForce(box, w), 0.5 * 1.2 * 3.0 * w.gravity, 1e-9);
  box.friction.easy_axis_ratio = 0.1;
  EXPECT_NEAR(easiestSlidingForce(box, w), 0.1 * 0.5 * 1.2 * 3.0 * w.gravity, 1e-9);
  // A patch over the whole footprint doubling the friction doubles the force.
  box.friction.patches = {{Vec2::Zero(), 1.0, 2.0}};
  EXPECT_NEAR(easiestSlidingForce(box, w), 2.0 * 0.1 * 0.5 * 1.2 * 3.0 * w.gravity, 1e-9);
  w.max_drive_force = 3.0;
  EXPECT_FALSE(robotCanSlide(box, w));
  w.max_drive_force = 4.0;
  EXPECT_TRUE(robotCanSlide(box, w));
}

TEST(RandomObjects, TheRuleAgreesWithTheWorld) {
  // A disc pushed through its centre: with a drive force below the sliding
  // force the robot cannot keep it moving (past the first impact, 2 s in);
  // a little above, it slides.
  ObjectSpec disc;
  disc.name = "drum";
  disc.mass = 8.0;
  disc.parts = {makeCirclePart(0.15)};
  disc.friction.coefficient = 0.8;
  finalizeObjectSpec(disc, "test");
  const double needed = easiestSlidingForce(disc, WorldParams{});  // ~63 N
  auto pushed = [&](double drive_force) {
    WorldParams w;
    w.max_drive_force = drive_force;
    World world(w, disc, nullptr, Pose2{-0.385, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
    world.setCommand({0.3, 0.0, 0.0});
    world.step(2.0);
    const double x0 = world.objectPose().x;
    world.step(2.0);
    return world.objectPose().x - x0;
  };
  EXPECT_LT(pushed(0.9 * needed), 0.002);
  EXPECT_GT(pushed(1.3 * needed), 0.3);
}

TEST(RandomObjects, CountOptionIsParsed) {
  EXPECT_EQ(parseRandomObjectCount("random:4", "--objects"), 4);
  EXPECT_EQ(parseRandomObjectCount("random:100000", "--objects"), 100000);
  EXPECT_EQ(parseRandomObjectCount("all", "--objects"), std::nullopt);
  EXPECT_EQ(parseRandomObjectCount("large_box,triangle", "--objects"), std::nullopt);
  for (const char* bad : {"random:", "random:0", "random:-3", "random:x", "random:100001", "random:4.5"}) {
    try {
      parseRandomObjectCount(bad, "--objects");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("--objects"), std::string::npos) << msg;
      EXPECT_NE(msg.find(bad), std::string::npos) << msg;
    }
  }
  EXPECT_THROW(drawRandomObjects(0, 1, defaultWorld()), InputError);
}

TEST(ObjectClass, ShippedObjectsFallInTheirClasses) {
  const std::vector<ObjectSpec> shipped = loadObjectSet(defaultObjectSetPath(CP_SOURCE_DIR));
  EXPECT_EQ(shapeClassOf(findObject(shipped, "small_cylinder")), ShapeClass::Circle);
  EXPECT_EQ(shapeClassOf(findObject(shipped, "large_box")), ShapeClass::Box);
  EXPECT_EQ(shapeClassOf(findObject(shipped, "triangle")), ShapeClass::Polygon);
  EXPECT_EQ(shapeClassOf(findObject(shipped, "hexagon_basket")), ShapeClass::Polygon);
  EXPECT_EQ(shapeClassOf(findObject(shipped, "l_shape")), ShapeClass::Union);
  EXPECT_TRUE(isAnisotropic(findObject(shipped, "wheeled_toy")));
  EXPECT_FALSE(isAnisotropic(findObject(shipped, "large_box")));
  // A rotated box is still a box; a trapezoid is not.
  ObjectSpec s;
  s.parts = {makeBoxPart(0.3, 0.1, {0.01, 0.02}, 0.7)};
  EXPECT_EQ(shapeClassOf(s), ShapeClass::Box);
  ObjectPart trapezoid;
  trapezoid.vertices = {{-0.1, -0.1}, {0.1, -0.1}, {0.08, 0.1}, {-0.1, 0.1}};
  s.parts = {trapezoid};
  EXPECT_EQ(shapeClassOf(s), ShapeClass::Polygon);
}
