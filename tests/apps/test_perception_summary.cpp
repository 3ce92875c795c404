// summary.json's "perception" (docs/formats.md): the frames detected on, the
// frames the frame check refused and the detections the screen refused, per
// run; null when no camera is in the loop.
#include <gtest/gtest.h>

#include "process.hpp"

using namespace cp::test;

namespace {

long rejectedByCheck(const nlohmann::json& p) {
  long sum = 0;
  for (const auto& [check, n] : p["rejected_by"].items()) sum += n.get<long>();
  return sum;
}

/// `sim` on the short scene with this sensing; its summary.json (dir/run).
nlohmann::json simSummary(const std::string& dir, const std::string& sensing) {
  const auto r = run({"sim", "--config", scene("short_scene.yaml"), "--sensing", sensing, "--no-video", "--headless",
                      "--out", dir + "/run"},
                     dir + "/run.log");
  EXPECT_EQ(r.code, 0) << r.output;
  return readJson(dir + "/run/summary.json");
}

}  // namespace

TEST(PerceptionSummary, AVisionPushCountsItsFramesAndRefusedDetections) {
  const std::string dir = tempDir("perception_summary_vision");
  const auto summary = simSummary(dir, "vision");
  const auto& p = summary["perception"];
  ASSERT_TRUE(p.is_object()) << summary.dump(2);
  const long ticks = summary["ticks"].get<long>();
  std::printf("[measured] vision push: %ld ticks, %ld frames, %ld dropped, %ld detections accepted, %ld rejected\n",
              ticks, p["frames"].get<long>(), p["frames_dropped"].get<long>(), p["detections_accepted"].get<long>(),
              p["detections_rejected"].get<long>());
  // Every tick renders one frame, and a rendered frame is never refused.
  EXPECT_GE(p["frames"].get<long>(), ticks - 1);
  EXPECT_LE(p["frames"].get<long>(), ticks);
  EXPECT_EQ(p["frames_dropped"].get<long>(), 0);
  EXPECT_GE(p["detections_accepted"].get<long>(), p["frames"].get<long>());  // at least the robot's tag
  EXPECT_EQ(p["detections_rejected"].get<long>(), rejectedByCheck(p));
  // The telemetry keeps its columns.
  const std::string telemetry = readFile(dir + "/run/telemetry.csv");
  EXPECT_EQ(telemetry.substr(0, telemetry.find('\n')).find("dropped"), std::string::npos);
}

TEST(PerceptionSummary, NoCameraNoCounts) {
  EXPECT_TRUE(simSummary(tempDir("perception_summary_perfect"), "perfect")["perception"].is_null());
}

TEST(PerceptionSummary, FramesOfTheWrongSizeForTheCameraAreDroppedAndCounted) {
  // A 320x240 video for the scene's 1280x720 camera: the frame check
  // refuses every frame, libapriltag sees none; replay reports bad input.
  const std::string dir = tempDir("perception_summary_dropped");
  const std::string video = dir + "/small.mkv";
  ASSERT_EQ(std::system(("ffmpeg -hide_banner -loglevel error -y -f lavfi -i testsrc=size=320x240:rate=10 -t 2 "
                         "-c:v ffv1 '" + video + "'").c_str()),
            0);
  const auto r = run({"replay", "--config", scene("short_scene.yaml"), "--video", video, "--headless", "--out",
                      dir + "/run"},
                     dir + "/run.log");
  const auto summary = readJson(dir + "/run/summary.json");
  const auto& p = summary["perception"];
  ASSERT_TRUE(p.is_object()) << summary.dump(2);
  std::printf("[measured] 20 frames of 320x240: exit %d, %ld frames detected on, %ld dropped\n", r.code,
              p["frames"].get<long>(), p["frames_dropped"].get<long>());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(p["frames"].get<long>(), 0);
  EXPECT_EQ(p["frames_dropped"].get<long>(), 20);
  EXPECT_FALSE(summary["delivered"].get<bool>());
}
