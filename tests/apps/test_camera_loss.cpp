// A camera that dies mid-push is a runtime fault (docs/cli.md: exit 3, the
// robot stopped first), even though the skill, which no longer sees the
// object, gives up first ("object lost" after controller.object_lost_timeout,
// 2 s): the session asks the camera source, which has had no frame for longer
// than CameraSourceParams::silence_is_fault, and reports the camera.
#include <gtest/gtest.h>

#include "process.hpp"

using namespace cp::test;

TEST(CameraLoss, ADeadCameraMidPushIsARuntimeFaultWithExit3) {
  const std::string dir = tempDir("camera_loss");
  std::string url;
  // The push starts about 2 s after the server; at 7 s the stream stops for good.
  const pid_t server = startServer(dir, url, {"--log-level", "debug", "--stall-camera-at", "7", "--stall-camera-for",
                                              "1000"});
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const auto r = run({"run", "--config", scene("short_scene.yaml"), "--robot-url", url, "--camera",
                      url + "/overhead.mjpg", "--headless", "--no-record", "--out", dir + "/run"},
                     dir + "/run.log");
  const double t_exit = monotonicSeconds();
  kill(server, SIGINT);
  waitFor(server);
  const auto cmds = serverCommands(dir + "/server.log");
  const auto summary = readJson(dir + "/run/summary.json");
  const std::string reason = summary["reason"].get<std::string>();
  std::printf("[measured] dead camera: exit %d, reason '%s', %zu commands at the robot, the last one %s, %.2f s "
              "before the app ended\n",
              r.code, reason.c_str(), cmds.size(), cmds.empty() ? "-" : cmds.back().zero ? "zero" : "motion",
              cmds.empty() ? -1.0 : t_exit - cmds.back().t);
  EXPECT_NE(readFile(dir + "/server.log").find("camera stream stalled"), std::string::npos);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_TRUE(summary["runtime_fault"].get<bool>());
  EXPECT_FALSE(summary["delivered"].get<bool>());
  EXPECT_NE(reason.find("camera lost"), std::string::npos) << reason;
  ASSERT_FALSE(cmds.empty());
  EXPECT_TRUE(cmds.back().zero);
}
