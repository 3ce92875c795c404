#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "planning/map_io.hpp"

namespace fs = std::filesystem;
using cp::planning::loadMap;

namespace {

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("cp_map_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// A 4 x 3 PGM: top-left black (occupied), top-right 205 (unknown), rest white.
void writePgm(const fs::path& file) {
  std::ofstream f(file, std::ios::binary);
  f << "P5\n4 3\n255\n";
  const unsigned char px[12] = {0, 254, 254, 205, 254, 254, 254, 254, 254, 254, 254, 254};
  f.write(reinterpret_cast<const char*>(px), 12);
}

fs::path writeYaml(const std::string& name, const std::string& body) {
  const fs::path d = tempDir();
  writePgm(d / "m.pgm");
  std::ofstream(d / name) << body;
  return d / name;
}

const std::string kGood =
    "image: m.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

std::string errorOf(const fs::path& yaml) {
  try {
    loadMap(yaml);
  } catch (const cp::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MapIo, RowZeroIsTheBottomOfTheImage) {
  const cp::OccupancyGrid g = loadMap(writeYaml("good.yaml", kGood));
  ASSERT_EQ(g.width, 4);
  ASSERT_EQ(g.height, 3);
  EXPECT_DOUBLE_EQ(g.resolution, 0.1);
  EXPECT_EQ(g.at(0, 2), 1);    // image top-left -> top row of the grid
  EXPECT_EQ(g.at(3, 2), 255);  // 205 is between the thresholds: unknown
  EXPECT_EQ(g.at(0, 0), 0);
  EXPECT_TRUE(g.blocked(3, 2));
  const cp::Vec2 c = g.cellCentre(0, 0);
  EXPECT_NEAR(c.x(), 1.05, 1e-12);
  EXPECT_NEAR(c.y(), 2.05, 1e-12);
}

TEST(MapIo, NegateInvertsOccupancy) {
  std::string body = kGood;
  body.replace(body.find("negate: 0"), 9, "negate: 1");
  const cp::OccupancyGrid g = loadMap(writeYaml("neg.yaml", body));
  EXPECT_EQ(g.at(0, 2), 0);  // black is free when negated
  EXPECT_EQ(g.at(0, 0), 1);  // white is occupied
}

TEST(MapIo, OriginYawRotatesCells) {
  std::string body = kGood;
  body.replace(body.find("[1.0, 2.0, 0.0]"), 15, "[1.0, 2.0, 1.5707963267948966]");
  const cp::OccupancyGrid g = loadMap(writeYaml("yaw.yaml", body));
  EXPECT_NEAR(g.origin.yaw, M_PI / 2, 1e-12);
  const cp::Vec2 c = g.cellCentre(0, 0);  // +x of the map is world +y
  EXPECT_NEAR(c.x(), 1.0 - 0.05, 1e-12);
  EXPECT_NEAR(c.y(), 2.0 + 0.05, 1e-12);
  int cx, cy;
  g.worldToCell(c, cx, cy);
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, 0);
}

TEST(MapIo, ErrorsNameTheFileAndTheKey) {
  std::string e = errorOf(writeYaml("noimg.yaml", "image: missing.pgm\nresolution: 0.1\norigin: [0,0,0]\n"
                                                  "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  EXPECT_NE(e.find("noimg.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("image"), std::string::npos) << e;
  EXPECT_NE(e.find("missing.pgm"), std::string::npos) << e;

  e = errorOf(writeYaml("nores.yaml", "image: m.pgm\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  EXPECT_NE(e.find("resolution"), std::string::npos) << e;
  e = errorOf(writeYaml("badres.yaml", "image: m.pgm\nresolution: -1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  EXPECT_NE(e.find("resolution"), std::string::npos) << e;
  e = errorOf(writeYaml("badorigin.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  EXPECT_NE(e.find("origin"), std::string::npos) << e;
  e = errorOf(writeYaml("badneg.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"));
  EXPECT_NE(e.find("negate"), std::string::npos) << e;
  e = errorOf(writeYaml("badthr.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.3\nfree_thresh: 0.6\n"));
  EXPECT_NE(e.find("free_thresh"), std::string::npos) << e;
  e = errorOf(writeYaml("badthr2.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.2\n"));
  EXPECT_NE(e.find("occupied_thresh"), std::string::npos) << e;
  e = errorOf(writeYaml("malformed.yaml", "image: [m.pgm\nresolution: : 0.1\n"));
  EXPECT_NE(e.find("malformed.yaml"), std::string::npos) << e;
  e = errorOf(tempDir() / "does_not_exist.yaml");
  EXPECT_NE(e.find("does_not_exist.yaml"), std::string::npos) << e;
  // An image that is not an image.
  const fs::path d = tempDir();
  std::ofstream(d / "garbage.pgm") << "not a picture";
  std::ofstream(d / "garbage.yaml") << "image: garbage.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.2\n";
  e = errorOf(d / "garbage.yaml");
  EXPECT_NE(e.find("image"), std::string::npos) << e;
}

TEST(MapIo, ShippedMapsLoad) {
  const fs::path maps = fs::path(CP_SOURCE_DIR) / "data" / "maps";
  const cp::OccupancyGrid room = loadMap(maps / "room.yaml");
  EXPECT_NEAR(room.widthMetres(), 6.0, 1e-9);
  EXPECT_NEAR(room.heightMetres(), 5.0, 1e-9);
  const cp::OccupancyGrid wh = loadMap(maps / "warehouse.yaml");
  EXPECT_NEAR(wh.widthMetres(), 40.0, 1e-9);
  EXPECT_NEAR(wh.resolution, 0.05, 1e-12);
  const cp::OccupancyGrid home = loadMap(maps / "home.yaml");
  EXPECT_GT(home.width, 0);
}

TEST(MapIo, SaveThenLoadRoundTrips) {
  const cp::OccupancyGrid a = loadMap(writeYaml("rt_src.yaml", kGood));
  const fs::path out = tempDir() / "roundtrip.yaml";
  cp::planning::saveMap(a, out);
  const cp::OccupancyGrid b = loadMap(out);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_DOUBLE_EQ(a.origin.x, b.origin.x);
}
