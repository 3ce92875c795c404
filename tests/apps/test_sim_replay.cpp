// Record a short simulated push with the camera in the loop, replay the
// recording, and get the same estimates back.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "process.hpp"
#include "replay_compare.hpp"

using namespace cp::test;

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
                        "camera.mkv", "camera.mkv.timestamps", "odometry.csv", "recording.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/sim/" + f)) << f;

  // A one-camera overhead recording is laid out as ever: camera.mkv alone.
  EXPECT_FALSE(std::filesystem::exists(dir + "/sim/camera_onboard.mkv"));
  const auto replay = run({"replay", "--config", scene("short_scene.yaml"), "--video", dir + "/sim/camera.mkv",
                           "--background", dir + "/sim/background.png", "--out", dir + "/replay"},
                          dir + "/replay.log");
  ASSERT_EQ(replay.code, 0) << replay.output;
  const auto live = telemetryTicks(dir + "/sim/telemetry.csv");
  const EstimateComparison cmp = compareEstimates(live, telemetryTicks(dir + "/replay/telemetry.csv"));
  ASSERT_FALSE(cmp.diffs.empty());
  const double median = cmp.quantile(0.5), p99 = cmp.quantile(0.99), worst = cmp.worst();
  const int matched = cmp.matched;
  const std::size_t live_ticks = live.size();
  const double seconds = summary["time_s"].get<double>();
  const double bytes = static_cast<double>(std::filesystem::file_size(dir + "/sim/camera.mkv"));
  std::printf("[measured] replay of the compressed recording (%.0f KB, %.1f KB/s at 1280x720): %d ticks matched of "
              "%zu, estimate difference median %.4f m, p99 %.4f m, worst %.4f m\n",
              bytes / 1e3, bytes / 1e3 / std::max(1.0, seconds), matched, live_ticks, median, p99, worst);
  EXPECT_GT(matched, static_cast<int>(live_ticks * 9 / 10));
  EXPECT_LT(median, 0.002);
  EXPECT_LT(p99, 0.005);
}

// The embedded scene (what `demo` runs, 37 s of 1280x720 at 15 fps) recorded
// compressed and replayed: the object's estimate must come back as well as
// the robot's. It rests on the footprint segmented from the frames, which
// chroma subsampling (the edge of a coloured box moved by a pixel, 3.8 mm)
// and one frame's noise (an edge cell, 2 mm) used to move.
TEST(SimAndReplay, TheEmbeddedScenesCompressedRecordingReplaysToTheSameEstimates) {
  const std::string dir = tempDir("sim_replay_embedded");
  const auto sim = run({"sim", "--config", embeddedScene(), "--record", "--out", dir + "/sim", "--headless"},
                       dir + "/sim.log");
  ASSERT_EQ(sim.code, 0) << sim.output;
  const auto replay = run({"replay", "--config", embeddedScene(), "--video", dir + "/sim/camera.mkv", "--background",
                           dir + "/sim/background.png", "--out", dir + "/replay"},
                          dir + "/replay.log");
  ASSERT_EQ(replay.code, 0) << replay.output;
  const auto live = telemetryTicks(dir + "/sim/telemetry.csv");
  const EstimateComparison cmp = compareEstimates(live, telemetryTicks(dir + "/replay/telemetry.csv"));
  ASSERT_FALSE(cmp.object_diffs.empty());
  std::printf("[measured] embedded scene replay: %d ticks matched of %zu; robot and object median %.4f m, p99 %.4f m; "
              "object alone median %.4f m, p99 %.4f m, worst %.4f m\n",
              cmp.matched, live.size(), cmp.quantile(0.5), cmp.quantile(0.99), cmp.objectQuantile(0.5),
              cmp.objectQuantile(0.99), cmp.object_diffs.back());
  EXPECT_GT(cmp.matched, static_cast<int>(live.size() * 9 / 10));
  EXPECT_LT(cmp.objectQuantile(0.5), 0.002);
  EXPECT_LT(cmp.objectQuantile(0.99), 0.005);
  EXPECT_LT(cmp.quantile(0.5), 0.002);
  EXPECT_LT(cmp.quantile(0.99), 0.005);
}
