// The operator's console on a room: `tidy --ui` on the embedded room with
// three objects. While it runs, the console's scene lists the room in queue
// order with the object being pushed first, and its state's `link` names
// the simulated driver, connected, the bumper free (as `run`'s console
// does); at the end every object is delivered, listed in its delivery
// order, and the end message is the room's summary. The pushes are paced at
// 5 simulated seconds per wall second, so each push stands on the page for
// seconds while it is polled every 50 ms.
#include <gtest/gtest.h>

#include <csignal>

#include <set>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"
#include "tidy_console_app.hpp"
// After Eigen-free headers only: httplib pulls in <resolv.h>.
#include <httplib.h>

using namespace cp::test;
using nlohmann::json;

TEST(TidyConsole, TheRoomPanelShowsTheObjectBeingPushedThenEveryObjectInItsDeliveryOrder) {
  const std::string dir = tempDir("tidy_console");
  const std::string scene_file = writeTidyScene(dir, kThreeObjects);
  const TidyConsoleApp app = startTidyConsole(dir, scene_file);
  ASSERT_GT(app.port, 0) << "no 'ui: URL' line: " << readFile(app.log);
  httplib::Client c("127.0.0.1", app.port);
  c.set_connection_timeout(5, 0);
  c.set_read_timeout(10, 0);

  std::set<std::string> seen_pushing;  // every object seen first in the queue as "pushing"
  bool ended = false;
  json room;
  json link;  // the last robot link the page showed
  // Bounded: three pushes of well under 100 simulated seconds each, paced 5x.
  for (int i = 0; i < 6000 && !ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto scene = c.Get("/api/scene");
    const auto state = c.Get("/api/state");
    if (!scene || scene->status != 200 || !state || state->status != 200) continue;
    room = json::parse(scene->body)["room"];
    if (!room.empty() && room[0]["status"] == "pushing") seen_pushing.insert(room[0]["name"].get<std::string>());
    const json s = json::parse(state->body);
    if (s.contains("link") && !s["link"].is_null()) link = s["link"];
    ended = s.value("ended", false);
  }
  ASSERT_TRUE(ended) << readFile(dir + "/tidy.log");
  kill(app.pid, SIGINT);  // ends the review
  EXPECT_EQ(waitFor(app.pid), 0) << readFile(app.log);

  // The robot panel: the first push is the one-object room's of the test
  // this replaces (box from (1.10, 1.0) to (2.3, 1.0)), which ran tidy --ui
  // again for 3.7 s of both ctest slots.
  ASSERT_FALSE(link.is_null()) << "the room's console never showed the robot's link";
  EXPECT_EQ(link["driver"], "simulated") << link.dump();
  EXPECT_EQ(link["state"], "connected") << link.dump();
  EXPECT_EQ(link["bumper"], false) << link.dump();
  EXPECT_EQ(seen_pushing, (std::set<std::string>{"box", "tin", "cube"}))
      << "each object heads the queue while it is pushed";
  ASSERT_EQ(room.size(), 3u) << room.dump();
  const json summary = readJson(dir + "/out/summary.json");
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(room[k]["status"], "delivered") << room.dump();
    EXPECT_EQ(room[k]["order"], static_cast<int>(k) + 1) << room.dump();
    // The queue's k-th is the object summary.json says was delivered k-th.
    for (const json& o : summary["objects"]) {
      if (o["name"] == room[k]["name"]) {
        EXPECT_EQ(o["order"], static_cast<int>(k)) << o.dump();
      }
    }
  }
  std::cout << "[measured] objects seen pushing: " << seen_pushing.size() << ", delivery order:";
  for (const json& o : room) std::cout << " " << o["name"].get<std::string>();
  std::cout << "\n";
}
