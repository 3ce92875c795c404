// The object file: every shipped object loads with sane properties; bad
// files fail with a message naming the file and the key.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.hpp"
#include "sim/object_set.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

std::filesystem::path shippedObjects() { return defaultObjectSetPath(CP_SOURCE_DIR); }

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("cp_sim_" + name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    loadObjectSet(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ObjectSet, ShippedSetHasThePapersObjects) {
  const auto objects = loadObjectSet(shippedObjects());
  EXPECT_GE(objects.size(), 10u);
  for (const char* name : {"small_cylinder", "large_box", "long_box_offset_com", "heavy_box", "low_friction_slider",
                           "sticky_corner_box", "wheeled_toy", "triangle", "l_shape"})
    EXPECT_NO_THROW(findObject(objects, name)) << name;
  for (const ObjectSpec& o : objects) {
    SCOPED_TRACE(o.name);
    EXPECT_GE(o.bounding_radius, 0.059);
    EXPECT_LE(o.bounding_radius, 0.2);
    EXPECT_GE(o.mass, 0.2);
    EXPECT_LE(o.mass, 5.0);
    EXPECT_TRUE(o.contains(o.com_offset));
  }
}

TEST(ObjectSet, BoundingCircleIsTheSmallestAroundTheFootprint) {
  const auto objects = loadObjectSet(shippedObjects());
  const ObjectSpec& box = findObject(objects, "large_box");  // 0.30 x 0.25 centred
  EXPECT_NEAR(box.bounding_radius, 0.5 * std::hypot(0.30, 0.25), 1e-9);
  EXPECT_NEAR(box.bounding_centre.norm(), 0.0, 1e-9);
  const ObjectSpec& cyl = findObject(objects, "small_cylinder");
  EXPECT_NEAR(cyl.bounding_radius, 0.06, 1e-9);
  // The L: its tips (0.16,-0.08), (-0.08,0.16) and its corner (-0.08,-0.08) lie on the circle.
  const ObjectSpec& l = findObject(objects, "l_shape");
  EXPECT_NEAR(l.bounding_radius, 0.12 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(l.bounding_centre.x(), 0.04, 1e-9);
  EXPECT_NEAR(l.bounding_centre.y(), 0.04, 1e-9);
  EXPECT_FALSE(l.contains({0.10, 0.10}));  // the notch of the L is empty
  EXPECT_NEAR(l.area(), 0.038, 0.0005);
}

TEST(ObjectSet, UnknownNameListsTheValidOnes) {
  const auto objects = loadObjectSet(shippedObjects());
  try {
    findObject(objects, "teapot");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("teapot"), std::string::npos) << msg;
    EXPECT_NE(msg.find("heavy_box"), std::string::npos) << msg;
  }
}

TEST(ObjectSet, MissingFileNamesIt) {
  const std::string msg = errorOf("/nonexistent/objects.yaml");
  EXPECT_NE(msg.find("/nonexistent/objects.yaml"), std::string::npos) << msg;
}

TEST(ObjectSet, SyntaxErrorNamesTheFile) {
  const auto f = writeTemp("syntax", "objects: [ {name: a, mass: 1\n");
  const std::string msg = errorOf(f);
  EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
}

TEST(ObjectSet, MissingMassNamesTheKey) {
  const auto f = writeTemp("nomass", "objects:\n  - name: a\n    height: 0.1\n    shape: [{circle: {radius: 0.1}}]\n");
  const std::string msg = errorOf(f);
  EXPECT_NE(msg.find("objects[0].mass"), std::string::npos) << msg;
  EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
}

TEST(ObjectSet, HugeAndNonFiniteNumbersNameTheirKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"mass: 1e308\n    height: 0.1", "objects[0].mass"},
      {"mass: 1\n    height: 1e308", "objects[0].height"},
      {"mass: 1\n    height: 0.1\n    contact_friction: .nan", "objects[0].contact_friction"},
      {"mass: 1\n    height: 0.1\n    com_offset: [0, 1e308]", "objects[0].com_offset"},
      {"mass: 1\n    height: 0.1\n    friction: {coefficient: 1e308}", "objects[0].friction.coefficient"},
  };
  for (const auto& [field, key] : cases) {
    const auto f = writeTemp("huge", "objects:\n  - name: a\n    " + field +
                                         "\n    shape: [{circle: {radius: 0.1}}]\n");
    SCOPED_TRACE(field);
    EXPECT_NE(errorOf(f).find(key), std::string::npos) << errorOf(f);
  }
  const auto r = writeTemp("hugeradius",
                           "objects:\n  - name: a\n    mass: 1\n    height: 0.1\n    shape: [{circle: {radius: 1e308}}]\n");
  EXPECT_NE(errorOf(r).find("objects[0].shape[0].circle.radius"), std::string::npos) << errorOf(r);
}

TEST(ObjectSet, NegativeMassIsRejected) {
  const auto f =
      writeTemp("negmass", "objects:\n  - name: a\n    mass: -1\n    height: 0.1\n    shape: [{circle: {radius: 0.1}}]\n");
  EXPECT_NE(errorOf(f).find("objects[0].mass"), std::string::npos) << errorOf(f);
}

TEST(ObjectSet, ConcavePolygonPartIsRejected) {
  const auto f = writeTemp("concave",
                           "objects:\n  - name: a\n    mass: 1\n    height: 0.1\n    shape:\n"
                           "      - polygon: [[0,0],[0.2,0],[0.05,0.05],[0.2,0.2],[0,0.2]]\n");
  const std::string msg = errorOf(f);
  EXPECT_NE(msg.find("shape[0]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("convex"), std::string::npos) << msg;
}

TEST(ObjectSet, CentreOfMassOutsideIsRejected) {
  const auto f = writeTemp("com", "objects:\n  - name: a\n    mass: 1\n    height: 0.1\n    com_offset: [0.5, 0]\n"
                                  "    shape: [{box: {size: [0.2, 0.2]}}]\n");
  EXPECT_NE(errorOf(f).find("com_offset"), std::string::npos) << errorOf(f);
}

TEST(ObjectSet, DuplicateNameIsRejected) {
  const std::string one = "  - name: a\n    mass: 1\n    height: 0.1\n    shape: [{circle: {radius: 0.1}}]\n";
  const auto f = writeTemp("dup", "objects:\n" + one + one);
  const std::string msg = errorOf(f);
  EXPECT_NE(msg.find("duplicate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("objects[1].name"), std::string::npos) << msg;
}

TEST(ObjectSet, PartWithTwoShapesIsRejected) {
  const auto f = writeTemp("twoshapes", "objects:\n  - name: a\n    mass: 1\n    height: 0.1\n"
                                        "    shape: [{circle: {radius: 0.1}, box: {size: [0.1, 0.1]}}]\n");
  EXPECT_NE(errorOf(f).find("objects[0].shape[0]"), std::string::npos) << errorOf(f);
}

TEST(ObjectSet, WrongTypeNamesTheKey) {
  const auto f = writeTemp("type", "objects:\n  - name: a\n    mass: heavy\n    height: 0.1\n"
                                   "    shape: [{circle: {radius: 0.1}}]\n");
  EXPECT_NE(errorOf(f).find("objects[0].mass"), std::string::npos) << errorOf(f);
}

TEST(ObjectSet, FrictionRatioAboveOneIsRejected) {
  const auto f = writeTemp("ratio", "objects:\n  - name: a\n    mass: 1\n    height: 0.1\n"
                                    "    shape: [{circle: {radius: 0.1}}]\n    friction: {easy_axis_ratio: 2}\n");
  EXPECT_NE(errorOf(f).find("friction.easy_axis_ratio"), std::string::npos) << errorOf(f);
}
