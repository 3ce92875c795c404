#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "planning/map_io.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using cp::planning::loadMap;

namespace {

// This process's folder, removed when its tests are done (temp_dir.hpp).
fs::path tempDir() { return cp::test::processTempDir("map_io"); }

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

// --- Header bounds: a lying or nonsense header is bad input (exit 2) naming
// the file and the key, never an allocation of gigabytes or an "unexpected error".

namespace {

std::string mapWith(const std::string& resolution, const std::string& origin, const std::string& image = "m.pgm") {
  return "image: " + image + "\nresolution: " + resolution + "\norigin: " + origin +
         "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

void expectNamed(const std::string& e, const std::string& file, const std::string& key) {
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find(key), std::string::npos) << e;
}

}  // namespace

TEST(MapIo, NonsenseResolutionIsRefusedNamingTheKey) {
  for (const char* r : {"0", ".nan", "1e9", "1e-9", "-.inf", "0.00001"}) {
    const std::string e = errorOf(writeYaml("res.yaml", mapWith(r, "[0, 0, 0]")));
    SCOPED_TRACE(r);
    expectNamed(e, "res.yaml", "resolution");
  }
  EXPECT_NO_THROW(loadMap(writeYaml("res_ok.yaml", mapWith("0.0001", "[0, 0, 0]"))));
}

TEST(MapIo, NonsenseOriginIsRefusedNamingTheKey) {
  for (const char* o : {"[.nan, 0, 0]", "[0, .inf, 0]", "[0, 0, .nan]", "[1e300, 0, 0]"}) {
    const std::string e = errorOf(writeYaml("orig.yaml", mapWith("0.05", o)));
    SCOPED_TRACE(o);
    expectNamed(e, "orig.yaml", "origin");
  }
}

TEST(MapIo, AnImageHeaderClaimingAHugeMapIsRefusedBeforeDecoding) {
  const fs::path d = tempDir();
  // PGM headers claiming 100000 x 100000 (and one just over the cell cap),
  // with almost no pixel data behind them.
  for (const char* dims : {"100000 100000", "16385 10", "9000 9000"}) {
    std::ofstream(d / "huge.pgm", std::ios::binary) << "P5\n# a comment\n" << dims << "\n255\n" << std::string(16, '\0');
    const std::string e = errorOf(writeYaml("huge.yaml", mapWith("0.05", "[0, 0, 0]", "huge.pgm")));
    SCOPED_TRACE(dims);
    expectNamed(e, "huge.yaml", "image");
    EXPECT_NE(e.find("pixels"), std::string::npos) << e;
  }
  // A PNG whose IHDR claims 60000 x 60000.
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\xea\x60\0\0\xea\x60\x08\x00\0\0\0\0\0\0\0\0", 37);
  std::ofstream(d / "huge.png", std::ios::binary) << png;
  const std::string e = errorOf(writeYaml("hugepng.yaml", mapWith("0.05", "[0, 0, 0]", "huge.png")));
  expectNamed(e, "hugepng.yaml", "image");
  EXPECT_NE(e.find("60000x60000"), std::string::npos) << e;
}

TEST(MapIo, ADirectoryOrATruncatedImageIsRefusedNamingTheKey) {
  const fs::path d = tempDir();
  fs::create_directories(d / "adir.pgm");
  expectNamed(errorOf(writeYaml("dir.yaml", mapWith("0.05", "[0, 0, 0]", "adir.pgm"))), "dir.yaml", "image");
  std::ofstream(d / "short.pgm", std::ios::binary) << "P5\n400 300\n255\n" << std::string(10, '\x7f');
  expectNamed(errorOf(writeYaml("short.yaml", mapWith("0.05", "[0, 0, 0]", "short.pgm"))), "short.yaml", "image");
}
