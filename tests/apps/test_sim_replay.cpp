// Record a short simulated push with the camera in the loop, replay the
// recording, and get the same estimates back.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <filesystem>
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
  std::vector<double> diff;
  for (const auto& [t, e] : b) {
    const auto it = a.find(t);
    if (it == a.end()) continue;
    ++matched;
    diff.push_back(std::hypot(e.rx - it->second.rx, e.ry - it->second.ry));
    diff.push_back(std::hypot(e.ox - it->second.ox, e.oy - it->second.oy));
  }
  ASSERT_FALSE(diff.empty());
  std::sort(diff.begin(), diff.end());
  const double median = diff[diff.size() / 2], p99 = diff[diff.size() * 99 / 100], worst = diff.back();
  const double seconds = summary["time_s"].get<double>();
  const double bytes = static_cast<double>(std::filesystem::file_size(dir + "/sim/camera.mkv"));
  std::printf("[measured] replay of the compressed recording (%.0f KB, %.1f KB/s at 1280x720): %d ticks matched of "
              "%zu, estimate difference median %.4f m, p99 %.4f m, worst %.4f m\n",
              bytes / 1e3, bytes / 1e3 / std::max(1.0, seconds), matched, a.size(), median, p99, worst);
  EXPECT_GT(matched, static_cast<int>(a.size() * 9 / 10));
  EXPECT_LT(median, 0.002);
  EXPECT_LT(p99, 0.005);
}
