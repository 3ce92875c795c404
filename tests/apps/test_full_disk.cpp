// A full disk mid-push, without root or a tmpfs: the app runs with a file
// size limit (RLIMIT_FSIZE, SIGXFSZ ignored), so a write past it fails with
// EFBIG as on a full disk. The robot is sim-server's, so what it received
// (its debug log, one line per command) shows whether it was stopped.
// - telemetry.csv is the push's record: its write failing is a runtime
//   fault (robot stopped first, a message naming the file, exit 3, no
//   summary.json claiming success);
// - the camera recording is for replay later: its failing stops the
//   recording, never the push.
#include <gtest/gtest.h>

#include <filesystem>

#include "process.hpp"

using namespace cp::test;

namespace {

struct LimitedRun {
  int code = -1;
  double t_exit = 0.0;  ///< monotonic clock, when the test saw the process end
  std::string log;
  std::vector<ServerCommand> commands;  ///< what the robot received
};

/// `sim --robot-url` against a fresh sim-server, every file it writes capped
/// at `limit` bytes.
LimitedRun pushWithFileSizeLimit(const std::string& dir, rlim_t limit, std::vector<std::string> extra) {
  LimitedRun r;
  std::string url;
  const pid_t server = startServer(dir, url, {"--log-level", "debug"});
  EXPECT_GT(server, 0) << readFile(dir + "/server.log");
  if (server <= 0) return r;
  std::vector<std::string> args{"sim", "--config", scene("short_scene.yaml"), "--robot-url", url, "--no-video",
                                "--headless", "--out", dir + "/run"};
  args.insert(args.end(), extra.begin(), extra.end());
  r.code = waitFor(spawn(args, dir + "/run.log", limit));
  r.t_exit = monotonicSeconds();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // any zeros of the dead-man switch arrive
  kill(server, SIGINT);
  waitFor(server);
  r.log = readFile(dir + "/run.log");
  r.commands = serverCommands(dir + "/server.log");
  return r;
}

}  // namespace

TEST(FullDisk, TelemetryWriteFailureStopsTheRobotFirstAndExits3) {
  const std::string dir = tempDir("full_disk_telemetry");
  // telemetry.csv of this push is about 40 kB; path.csv and corridor.json are under 1 kB.
  const auto r = pushWithFileSizeLimit(dir, 16 * 1024, {});
  ASSERT_FALSE(r.commands.empty()) << r.log;
  // The robot was driven, then its last command before the app ended was a zero.
  std::size_t last_motion = r.commands.size();
  for (std::size_t i = 0; i < r.commands.size(); ++i)
    if (!r.commands[i].zero) last_motion = i;
  ASSERT_LT(last_motion, r.commands.size()) << "the robot was never driven\n" << r.log;
  const bool zero_before_exit = last_motion + 1 < r.commands.size() && r.commands[last_motion + 1].t < r.t_exit;
  const auto telemetry_size = std::filesystem::file_size(dir + "/run/telemetry.csv");
  std::printf("[measured] full disk at 16 kB: exit %d, telemetry.csv %ju bytes, %zu commands at the robot, the first "
              "zero after the last motion %.1f ms before the app ended\n",
              r.code, static_cast<std::uintmax_t>(telemetry_size), r.commands.size(),
              zero_before_exit ? (r.t_exit - r.commands[last_motion + 1].t) * 1e3 : -1.0);
  EXPECT_EQ(r.code, 3) << r.log;
  EXPECT_TRUE(zero_before_exit) << r.log;
  EXPECT_NE(r.log.find(dir + "/run/telemetry.csv: write failed"), std::string::npos) << r.log;
  if (std::filesystem::exists(dir + "/run/summary.json")) {
    const auto summary = readJson(dir + "/run/summary.json");
    EXPECT_FALSE(summary["delivered"].get<bool>());
    EXPECT_TRUE(summary["runtime_fault"].get<bool>());
  }
}

TEST(FullDisk, RecordingWriteFailureStopsTheRecordingNotThePush) {
  const std::string dir = tempDir("full_disk_recording");
  // camera.mkv grows by about 1.4 MB/s; telemetry, odometry, summary and figures stay under 200 kB.
  const auto r = pushWithFileSizeLimit(dir, 256 * 1024, {"--record"});
  const auto summary = readJson(dir + "/run/summary.json");
  const auto video_size = std::filesystem::file_size(dir + "/run/camera.mkv");
  std::printf("[measured] recording into a 256 kB limit: exit %d, delivered %d, camera.mkv %ju bytes\n", r.code,
              summary["delivered"].get<bool>(), static_cast<std::uintmax_t>(video_size));
  EXPECT_EQ(r.code, 0) << r.log;
  EXPECT_TRUE(summary["delivered"].get<bool>());
  EXPECT_LE(video_size, 256u * 1024u);
  // The message names the recording: it stops while the push goes on, or,
  // when the encoder (slower on a loaded machine) reaches the limit only
  // with its last frames, it is reported incomplete when it closes.
  EXPECT_NE(r.log.find("camera.mkv"), std::string::npos) << r.log;
  const bool reported = r.log.find("recording stops (the push goes on)") != std::string::npos ||
                        r.log.find("the recording is incomplete") != std::string::npos;
  EXPECT_TRUE(reported) << r.log;
  ASSERT_FALSE(r.commands.empty());
  EXPECT_TRUE(r.commands.back().zero);
}
