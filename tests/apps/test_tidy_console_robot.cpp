// The room's console shows the robot's link as `run`'s does: `tidy --ui`
// on the embedded room with one object; while its push runs the state's
// `link` names the simulated driver, connected, the bumper free.
#include <gtest/gtest.h>

#include <csignal>


#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"
#include "tidy_console_app.hpp"
// After Eigen-free headers only: httplib pulls in <resolv.h>.
#include <httplib.h>

using namespace cp::test;
using nlohmann::json;

TEST(TidyConsole, TheRobotPanelShowsTheLinkDuringTheRoomsPushes) {
  const std::string dir = tempDir("tidy_console_robot");
  const std::string scene_file = writeTidyScene(
      dir, "objects:\n  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.3, 1.0]}\n");
  const TidyConsoleApp app = startTidyConsole(dir, scene_file);
  ASSERT_GT(app.port, 0) << "no 'ui: URL' line: " << readFile(app.log);
  httplib::Client c("127.0.0.1", app.port);
  c.set_connection_timeout(5, 0);
  c.set_read_timeout(10, 0);

  json link;  // the last non-null link seen while the push ran
  bool ended = false;
  // Bounded: one push of well under 100 simulated seconds, paced 5x.
  for (int i = 0; i < 6000 && !ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto state = c.Get("/api/state");
    if (!state || state->status != 200) continue;
    const json s = json::parse(state->body);
    if (s.contains("link") && !s["link"].is_null()) link = s["link"];
    ended = s.value("ended", false);
  }
  ASSERT_TRUE(ended) << readFile(dir + "/tidy.log");
  kill(app.pid, SIGINT);  // ends the review
  EXPECT_EQ(waitFor(app.pid), 0) << readFile(app.log);
  ASSERT_FALSE(link.is_null()) << "the room's console never showed the robot's link";
  EXPECT_EQ(link["driver"], "simulated") << link.dump();
  EXPECT_EQ(link["state"], "connected") << link.dump();
  EXPECT_EQ(link["bumper"], false) << link.dump();
}
