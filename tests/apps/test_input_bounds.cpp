// Hostile input to `detect` and `plan`, end to end (fuzz/ feeds the readers
// alone): frames libapriltag cannot take, detector knobs that crash it, NaN
// on the command line. Each is bad input (exit 2) with a message naming the
// file or the option, never a crash.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace {

using cp::test::run;
using cp::test::tempDir;

/// A binary PGM of w x h mid-grey pixels (no OpenCV needed to write it).
std::string writePgm(const std::string& dir, const std::string& name, int w, int h) {
  const std::string file = dir + "/" + name;
  std::ofstream(file, std::ios::binary) << "P5\n" << w << " " << h << "\n255\n"
                                        << std::string(static_cast<std::size_t>(w) * h, '\x80');
  return file;
}

/// The first bytes of a baseline JPEG whose frame header claims 60000 x 60000.
std::string writeHugeClaimJpeg(const std::string& dir) {
  const std::string file = dir + "/huge.jpg";
  const unsigned char bytes[] = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08, 0xEA, 0x60, 0xEA, 0x60, 0x03,
                                 0x01, 0x22, 0x00, 0x02, 0x11, 0x01, 0x03, 0x11, 0x01, 0xFF, 0xD9};
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  return file;
}

bool mentions(const cp::test::RunResult& r, const std::string& what) { return r.output.find(what) != std::string::npos; }

TEST(InputBounds, DetectRefusesATinyFrameInsteadOfCrashing) {
  const std::string dir = tempDir("bounds_tiny");
  const std::string tiny = writePgm(dir, "tiny.pgm", 640, 3);
  const auto r = run({"detect", tiny}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "tiny.pgm")) << r.output;
  EXPECT_TRUE(mentions(r, "640x3")) << r.output;
}

TEST(InputBounds, DetectRefusesAHugeClaimedJpegBeforeDecodingIt) {
  const std::string dir = tempDir("bounds_huge");
  const auto r = run({"detect", writeHugeClaimJpeg(dir)}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "huge.jpg")) << r.output;
  EXPECT_TRUE(mentions(r, "60000x60000")) << r.output;
}

TEST(InputBounds, DetectStillReportsTheGoodFramesBesideABadOne) {
  const std::string dir = tempDir("bounds_mixed");
  const std::string good = writePgm(dir, "good.pgm", 64, 48);
  const std::string tiny = writePgm(dir, "tiny.pgm", 640, 3);
  const auto r = run({"detect", good, tiny, "--json"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "\"source\":\"" + good + "\"")) << r.output;
  EXPECT_TRUE(mentions(r, "tiny.pgm")) << r.output;
}

TEST(InputBounds, DetectMinimumFrameGrowsWithDecimate) {
  const std::string dir = tempDir("bounds_decimate");
  const std::string frame = writePgm(dir, "short.pgm", 640, 20);
  EXPECT_EQ(run({"detect", frame, "--decimate", "2"}, dir + "/a.txt").code, 0);
  const auto r = run({"detect", frame, "--decimate", "8"}, dir + "/b.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "640x20")) << r.output;
}

TEST(InputBounds, DetectOptionsOutOfRangeNameTheOptionAndTheValue) {
  const std::string dir = tempDir("bounds_options");
  const std::string frame = writePgm(dir, "frame.pgm", 64, 48);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--blur", "1000"},      {"--blur", "-1000"},  {"--blur", "nan"},     {"--decimate", "1000"},
      {"--decimate", "0.5"},   {"--decimate", "nan"}, {"--threads", "100000"}, {"--threads", "0"},
      {"--timeout", "-1"},     {"--max-frames", "-3"}};
  for (const auto& [option, value] : cases) {
    const auto r = run({"detect", frame, option, value}, dir + "/log.txt");
    SCOPED_TRACE(option + " " + value);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(mentions(r, option)) << r.output;
    EXPECT_TRUE(mentions(r, value == "nan" ? "nan" : value)) << r.output;
  }
  // The edges of the ranges are accepted.
  EXPECT_EQ(run({"detect", frame, "--blur", "10", "--decimate", "8", "--threads", "64"}, dir + "/ok.txt").code, 0);
  EXPECT_EQ(run({"detect", frame, "--blur", "-10", "--decimate", "1", "--threads", "1"}, dir + "/ok.txt").code, 0);
}

TEST(InputBounds, PlanRefusesNanAndOutOfRangeNumbers) {
  const std::string dir = tempDir("bounds_plan");
  const std::string map = std::string(CP_SOURCE_DIR) + "/data/maps/room.yaml";
  const std::vector<std::vector<std::string>> cases = {
      {"--object-radius", "nan"}, {"--object-radius", "0"},  {"--object-radius", "1e9"},
      {"--robot-radius", "-1"},   {"--time-limit", "inf"},  {"--max-width", "-2"},
      {"--seed", "-5"}};
  for (const auto& extra : cases) {
    std::vector<std::string> args = {"plan", "--map", map, "--start", "1", "1", "--goal", "4", "3", "--out", dir};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run(args, dir + "/log.txt");
    SCOPED_TRACE(extra[0] + " " + extra[1]);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(mentions(r, extra[0])) << r.output;
  }
  const auto r = run({"plan", "--map", map, "--start", "nan", "1", "--goal", "4", "3", "--out", dir}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "--start")) << r.output;
}

TEST(InputBounds, PlanRefusesAnOversizedMapHeaderAsBadInput) {
  const std::string dir = tempDir("bounds_map");
  std::ofstream(dir + "/big.pgm", std::ios::binary) << "P5\n60000 60000\n255\n" << std::string(64, '\0');
  std::ofstream(dir + "/big.yaml") << "image: big.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const auto r = run({"plan", "--map", dir + "/big.yaml", "--start", "1", "1", "--goal", "2", "2", "--out", dir},
                     dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "big.yaml")) << r.output;
  EXPECT_TRUE(mentions(r, "image")) << r.output;
}

}  // namespace
