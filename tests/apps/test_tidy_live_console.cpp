// The room's console over a live room shows the robot's REST link: sim-server
// serving the embedded room with one object on 127.0.0.1, and `run --ui 0`
// against it (the REST driver, the MJPEG stream, the real perception);
// while the room's push runs the state's `link` names the REST driver,
// connected, the bumper free; the console stays up after the run until
// SIGINT, and the run's exit is the room's (0: delivered). Bounded waits only.
#include <gtest/gtest.h>

#include <csignal>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"
#include "room_link_watch.hpp"

using namespace cp::test;

TEST(TidyLive, TheRobotPanelShowsTheRestLinkDuringTheRoomsPushes) {
  const std::string dir = tempDir("tidy_live_console");
  const std::string scene_file = writeTidyScene(
      dir, "objects:\n  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.0, 1.0]}\n");
  std::string url;
  const pid_t server = startServer(dir, url, {}, scene_file);
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const std::string log = dir + "/run.log";
  const pid_t app = spawn({"run", "--config", scene_file, "--robot-url", url, "--camera", url + "/overhead.mjpg",
                           "--headless", "--no-record", "--ui", "0", "--ui-linger", "300", "--out", dir + "/out"},
                          log);
  const std::string console = waitForConsoleUrl(log);
  if (console.empty()) {
    kill(app, SIGKILL);
    waitFor(app);
    kill(server, SIGINT);
    waitFor(server);
    FAIL() << "no 'ui: URL' line: " << readFile(log);
  }
  const RoomLinkWatch w = watchRoomLink(std::stoi(console.substr(console.rfind(':') + 1)));
  kill(app, SIGINT);  // ends the review
  const int code = waitFor(app);
  kill(server, SIGINT);
  waitFor(server);
  ASSERT_TRUE(w.ended) << readFile(log);
  EXPECT_EQ(code, 0) << readFile(log);
  ASSERT_FALSE(w.link.is_null()) << "the room's console never showed the robot's link\n" << readFile(log);
  EXPECT_EQ(w.link["driver"], "robotino_rest") << w.link.dump();
  EXPECT_EQ(w.link["state"], "connected") << w.link.dump();
  EXPECT_EQ(w.link["bumper"], false) << w.link.dump();
  std::printf("[measured] the room's console over sim-server: the link in %d states polled, last %s\n", w.states_with_link,
              w.link.dump().c_str());
}
