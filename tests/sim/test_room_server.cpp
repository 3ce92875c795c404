// sim::serveRoom, the loop behind `corridor_push sim-server`, without a
// process: the empty floor served on a loopback port the test asks for
// (port 0, learnt through on_serving), answering the Robotino paths until
// the caller's stop request or the duration ends. 127.0.0.1 only, bounded
// waits (generous: a loaded 2-core machine may be slow to start a server).
#include <Eigen/Core>  // before httplib.h (its <resolv.h> `_res` macro breaks Eigen)
#include <httplib.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/room_server.hpp"
#include "sim/served_room.hpp"
#include "served_in_thread.hpp"

using namespace cp;

namespace {

using test::ServedInThread;
int portOf(const std::string& url) { return ServedInThread::portOf(url); }

}  // namespace

TEST(RoomServer, TheEmptyFloorAnswersTheRobotPathsUntilStopped) {
  const auto room = sim::emptyFloorRoom();
  ASSERT_TRUE(room->world);
  EXPECT_FALSE(room->has_map);
  EXPECT_FALSE(room->renderer);
  EXPECT_NEAR(room->world->robotPose().x, 0.0, 1e-9);
  ServedInThread served(*room, sim::RoomServerParams{});
  const std::string url = served.url();
  ASSERT_FALSE(url.empty()) << "serveRoom did not report its URL";
  EXPECT_EQ(url.rfind("http://127.0.0.1:", 0), 0u) << url;

  httplib::Client c("127.0.0.1", portOf(url));
  c.set_connection_timeout(5);
  c.set_read_timeout(5);
  const auto odom = c.Get("/data/odometry");
  ASSERT_TRUE(odom);
  EXPECT_EQ(odom->status, 200);
  EXPECT_EQ(nlohmann::json::parse(odom->body).size(), 7u) << odom->body;
  // No camera on the empty floor: the list is empty and the still image absent.
  const auto cameras = c.Get("/sim/cameras");
  ASSERT_TRUE(cameras);
  EXPECT_TRUE(nlohmann::json::parse(cameras->body).at("cameras").empty()) << cameras->body;
  const auto still = c.Get("/overhead.jpg");
  ASSERT_TRUE(still);
  EXPECT_EQ(still->status, 404);

  EXPECT_FALSE(served.endsWithin(0.1)) << "serving ended before the stop request";
  served.requestStop();
  EXPECT_TRUE(served.endsWithin(30.0)) << "serveRoom did not return after the stop request";
}

TEST(RoomServer, ServingEndsByItselfAfterTheDuration) {
  const auto room = sim::emptyFloorRoom();
  sim::RoomServerParams p;
  p.duration = 0.2;
  ServedInThread served(*room, p);
  ASSERT_FALSE(served.url().empty());
  EXPECT_TRUE(served.endsWithin(30.0)) << "serveRoom did not return after --for 0.2 s";
}
