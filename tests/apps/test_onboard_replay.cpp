// Record a push with only the camera on the robot (data/scene_onboard.yaml,
// cut short) and replay it: the onboard frames and the recorded odometry,
// fed in stamp order, give back the live estimates tick by tick. And a
// recording with a hole in it is refused, naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "process.hpp"
#include "replay_compare.hpp"

using namespace cp::test;
namespace fs = std::filesystem;

namespace {

/// data/scene_onboard.yaml with only sim.time_limit and sim.robot_start
/// changed, in `dir` beside links to the files it names (map, intrinsics),
/// so that it reads the same.
std::string shortOnboardScene(const std::string& dir, const std::string& time_limit, const std::string& robot_start) {
  const fs::path data = fs::path(CP_SOURCE_DIR) / "data";
  fs::create_directory_symlink(data / "maps", fs::path(dir) / "maps");
  fs::create_symlink(data / "camera_onboard.yaml", fs::path(dir) / "camera_onboard.yaml");
  std::string text = readFile((data / "scene_onboard.yaml").string());
  const std::string key = "time_limit: 300";
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  text.replace(at, key.size(), "time_limit: " + time_limit);
  const std::string start = "robot_start: [0.38, 1.0, 0.0]";
  const auto at_start = text.find(start);
  if (at_start == std::string::npos) return "";
  text.replace(at_start, start.size(), "robot_start: " + robot_start);
  const std::string file = dir + "/scene_onboard_short.yaml";
  std::ofstream(file) << text;
  return file;
}

void writeFile(const std::string& file, const std::string& text) { std::ofstream(file) << text; }

}  // namespace

TEST(OnboardReplay, AnOnboardPushReplaysToTheSameEstimatesTickByTick) {
  const std::string dir = tempDir("onboard_replay");
  // Started beside the box (100 deg round from behind, a floor anchor in
  // view), so that the robot relocates before it pushes: 12 s, the approach,
  // a relocation and 10 s of pushing, in which the object goes out of view
  // and the contact prediction takes over. Cost, measured: about 20 CPU-s in all
  // (the sim ~16, the replay ~4), ~50 MB of recording in the test's output directory.
  const std::string scene_file = shortOnboardScene(dir, "12", "[1.518, 0.726, 2.967]");
  ASSERT_FALSE(scene_file.empty()) << "data/scene_onboard.yaml has no 'time_limit: 300' or its robot_start changed";
  const auto sim = run({"sim", "--config", scene_file, "--record", "lossless", "--no-video", "--out", dir + "/sim",
                        "--headless"},
                       dir + "/sim.log");
  // Cut short, the push is not delivered: exit 1, not a fault.
  ASSERT_EQ(sim.code, 1) << sim.output;
  for (const char* f : {"camera.mkv", "camera.mkv.timestamps", "odometry.csv", "recording.yaml"})
    EXPECT_TRUE(fs::exists(dir + "/sim/" + f)) << f;
  // The only camera is camera.mkv, and recording.yaml says it is the one on the robot.
  EXPECT_FALSE(fs::exists(dir + "/sim/camera_onboard.mkv"));
  const std::string layout = readFile(dir + "/sim/recording.yaml");
  EXPECT_NE(layout.find("video: camera.mkv, timestamps: camera.mkv.timestamps, mount: onboard, entry: 0"),
            std::string::npos)
      << layout;
  EXPECT_NE(layout.find("clock: odometry"), std::string::npos) << layout;

  const auto replay = run({"replay", "--config", scene_file, "--video", dir + "/sim", "--no-video", "--out",
                           dir + "/replay", "--headless"},
                          dir + "/replay.log");
  ASSERT_EQ(replay.code, 0) << replay.output;

  const auto live = telemetryTicks(dir + "/sim/telemetry.csv");
  const auto replayed = telemetryTicks(dir + "/replay/telemetry.csv");
  const EstimateComparison cmp = compareEstimates(live, replayed);
  int push = 0, relocate = 0, relocations = 0, same_state = 0;
  std::string last;
  for (const auto& [t, e] : live) {
    push += e.state == "push";
    relocate += e.state == "relocate";
    relocations += e.state == "relocate" && last != "relocate";
    last = e.state;
    const auto it = replayed.find(t);
    same_state += it != replayed.end() && it->second.state == e.state;
  }
  const double frames = static_cast<double>(readJson(dir + "/replay/summary.json")["perception"]["frames"].get<int>());
  std::printf("[measured] onboard recording (lossless, %.1f MB, %.0f frames): live ticks %zu (push %d, relocate %d in "
              "%d relocations), replayed %zu, matched %d, missing %d, known differs %d, same skill state %d; estimate "
              "difference median %.2e m, worst %.2e m, worst yaw %.2e rad\n",
              fs::file_size(dir + "/sim/camera.mkv") / 1e6, frames, live.size(), push, relocate, relocations,
              replayed.size(), cmp.matched, cmp.missing, cmp.known_differs, same_state, cmp.quantile(0.5),
              cmp.worst(), cmp.worst_yaw);
  // The replay covers the approach, a relocation and the push. (A threshold
  // on an age of exactly 0.2 s once went one way live and the other in
  // replay, whose stamps are the recorded microseconds: the tracker now takes
  // its stamps on that clock in both, pipeline::onRecordedClock.)
  EXPECT_GT(push, 100);
  EXPECT_GE(relocations, 1);
  // Tick by tick: every live tick replayed, the same estimates known, within a micrometre.
  EXPECT_EQ(replayed.size(), live.size());
  EXPECT_EQ(cmp.missing, 0);
  EXPECT_EQ(cmp.known_differs, 0);
  EXPECT_GT(cmp.matched, static_cast<int>(live.size() * 9 / 10));
  EXPECT_LE(cmp.worst(), 1e-6);
  EXPECT_LE(cmp.worst_yaw, 1e-6);
  EXPECT_EQ(same_state, static_cast<int>(live.size()));
}

TEST(OnboardReplay, ARecordingMissingACameraFileOrItsTimestampsIsRefusedNamingTheFile) {
  const std::string dir = tempDir("onboard_replay_bad");
  const std::string scene_file = std::string(CP_SOURCE_DIR) + "/data/scene_onboard.yaml";
  // A two-camera recording's layout; the replay checks every file before it opens any.
  writeFile(dir + "/recording.yaml",
            "clock: odometry\nodometry: odometry.csv\ncameras:\n"
            "  - {video: camera.mkv, timestamps: camera.mkv.timestamps, mount: overhead, entry: 0, latency: 0}\n"
            "  - {video: camera_onboard.mkv, timestamps: camera_onboard.mkv.timestamps, mount: onboard, entry: 1, "
            "latency: 0}\n");
  writeFile(dir + "/camera.mkv", "");
  writeFile(dir + "/camera.mkv.timestamps", "frame,t\n0,0.000000\n");
  const auto replay = [&](const std::string& name) {
    return run({"replay", "--config", scene_file, "--video", dir, "--out", dir + "/" + name, "--headless"}, dir + "/" + name + ".log");
  };

  const auto no_video = replay("no_video");
  EXPECT_EQ(no_video.code, 2) << no_video.output;
  EXPECT_NE(no_video.output.find(dir + "/camera_onboard.mkv: missing"), std::string::npos) << no_video.output;

  writeFile(dir + "/camera_onboard.mkv", "");
  const auto no_stamps = replay("no_stamps");
  EXPECT_EQ(no_stamps.code, 2) << no_stamps.output;
  EXPECT_NE(no_stamps.output.find(dir + "/camera_onboard.mkv.timestamps: missing"), std::string::npos)
      << no_stamps.output;

  // The odometry paces a lockstep recording's replay: without it, refused too.
  writeFile(dir + "/camera_onboard.mkv.timestamps", "frame,t\n0,0.000000\n");
  const auto no_odometry = replay("no_odometry");
  EXPECT_EQ(no_odometry.code, 2) << no_odometry.output;
  EXPECT_NE(no_odometry.output.find(dir + "/odometry.csv: missing"), std::string::npos) << no_odometry.output;
  std::printf("[measured] refused (exit %d): %s", no_stamps.code, no_stamps.output.c_str());
}
