// Record a short simulated push with the camera in the loop, replay the
// recording, and get the same estimates back.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "process.hpp"

using namespace cp::test;

namespace {
struct Est {
  double rx, ry, ox, oy;
};
/// t -> estimates, for the rows where both robot and object are known.
std::map<long long, Est> estimates(const std::string& telemetry) {
  std::map<long long, Est> out;
  std::istringstream in(readFile(telemetry));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 6 || c[1].empty() || c[4].empty()) continue;
    out[std::llround(std::stod(c[0]) * 1000)] = {std::stod(c[1]), std::stod(c[2]), std::stod(c[4]), std::stod(c[5])};
  }
  return out;
}
}  // namespace

TEST(SimAndReplay, VisionPushDeliversAndItsRecordingReplaysToTheSameEstimates) {
  const std::string dir = tempDir("sim_replay");
  const auto sim = run({"sim", "--config", scene("short_scene.yaml"), "--record", "--out", dir + "/sim", "--headless"},
                       dir + "/sim.log");
  const auto summary = readJson(dir + "/sim/summary.json");
  std::printf("[measured] sim: exit %d, delivered %d, time %.1f s, final error %.3f m, corridor %.2f m\n", sim.code,
              summary["delivered"].get<bool>(), summary["time_s"].get<double>(),
              summary["final_error_m"].get<double>(), summary["corridor_width_m"].get<double>());
  EXPECT_EQ(sim.code, 0) << sim.output;
  EXPECT_TRUE(summary["delivered"].get<bool>());
  for (const char* f : {"telemetry.csv", "trajectory.png", "signals.png", "overlay.mp4", "path.csv", "corridor.json",
                        "camera.mkv", "camera.mkv.timestamps", "odometry.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/sim/" + f)) << f;

  const auto replay = run({"replay", "--config", scene("short_scene.yaml"), "--video", dir + "/sim/camera.mkv",
                           "--background", dir + "/sim/background.png", "--out", dir + "/replay"},
                          dir + "/replay.log");
  ASSERT_EQ(replay.code, 0) << replay.output;
  const auto a = estimates(dir + "/sim/telemetry.csv");
  const auto b = estimates(dir + "/replay/telemetry.csv");
  int matched = 0;
  double worst = 0.0;
  for (const auto& [t, e] : b) {
    const auto it = a.find(t);
    if (it == a.end()) continue;
    ++matched;
    worst = std::max({worst, std::hypot(e.rx - it->second.rx, e.ry - it->second.ry),
                      std::hypot(e.ox - it->second.ox, e.oy - it->second.oy)});
  }
  std::printf("[measured] replay: %d ticks matched of %zu recorded, worst estimate difference %.4f m\n", matched,
              a.size(), worst);
  EXPECT_GT(matched, static_cast<int>(a.size() * 9 / 10));
  EXPECT_LT(worst, 0.01);
}
