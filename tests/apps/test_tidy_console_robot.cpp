// The room's console shows the robot's link as `run`'s does: `tidy --ui`
// on the embedded room with one object; while its push runs the state's
// `link` names the simulated driver, connected, the bumper free.
#include <gtest/gtest.h>

#include <csignal>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"
#include "room_link_watch.hpp"
#include "tidy_console_app.hpp"

using namespace cp::test;

TEST(TidyConsole, TheRobotPanelShowsTheLinkDuringTheRoomsPushes) {
  const std::string dir = tempDir("tidy_console_robot");
  const std::string scene_file = writeTidyScene(
      dir, "objects:\n  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.3, 1.0]}\n");
  const TidyConsoleApp app = startTidyConsole(dir, scene_file);
  ASSERT_GT(app.port, 0) << "no 'ui: URL' line: " << readFile(app.log);
  const RoomLinkWatch w = watchRoomLink(app.port);
  ASSERT_TRUE(w.ended) << readFile(dir + "/tidy.log");
  kill(app.pid, SIGINT);  // ends the review
  EXPECT_EQ(waitFor(app.pid), 0) << readFile(app.log);
  ASSERT_FALSE(w.link.is_null()) << "the room's console never showed the robot's link";
  EXPECT_EQ(w.link["driver"], "simulated") << w.link.dump();
  EXPECT_EQ(w.link["state"], "connected") << w.link.dump();
  EXPECT_EQ(w.link["bumper"], false) << w.link.dump();
}
