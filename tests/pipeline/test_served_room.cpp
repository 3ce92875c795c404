// sim-server on a room scene (pipeline::sceneServedRoom with `objects:`),
// served by sim::serveRoom on a loopback port the test asks for: the world
// holds every object, GET /sim/objects gives each one's true pose, the
// overhead frame carries each one's tag (found by perception's detector),
// and a receptacle that takes delivered objects away removes one resting in
// it (the rule tidy judges by, pipeline/tidy_take_away.hpp), also checked in
// lockstep. 127.0.0.1 only, bounded waits.
#include <Eigen/Core>  // before httplib.h (its <resolv.h> `_res` macro breaks Eigen)
#include <httplib.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <thread>

#include "perception/tag_detector.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_server_room.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_take_away.hpp"
#include "sim/room_server.hpp"
#include "served_in_thread.hpp"
#include "tidy_scene.hpp"

using namespace cp;

namespace {

using test::ServedInThread;

nlohmann::json getJson(httplib::Client& c, const std::string& path) {
  const auto r = c.Get(path);
  if (!r || r->status != 200) return {};
  return nlohmann::json::parse(r->body, nullptr, false);
}

// Three boxes, each large enough to carry the scene's 0.16 m object tag
// whole (a 0.12 m tin cannot: its tag is clipped to its top and not found).
const char* kThreeBoxes = R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.3, 1.0]}
  - {tag: 2, name: crate, object: large_box, start: [2.4, 2.6], goal: [1.0, 3.4]}
  - {tag: 3, name: cube, object: large_box, start: [4.2, 3.0], goal: [5.2, 3.9]}
)";

// A fourth object bound for a receptacle that takes delivered ones away,
// starting inside it; the three of kThreeObjects keep goals of their own.
const char* kWithReceptacle = R"(  - {tag: 4, name: in_bin, object: small_cylinder, start: [5.0, 1.0]}
receptacle: {rectangle: [4.6, 0.6, 5.4, 1.4], takes_away: true}
)";

}  // namespace

TEST(ServedRoom, ARoomOfThreeObjectsAnswersEveryPoseAndShowsEveryTag) {
  const std::string dir = test::tidyDir("served_three");
  const std::string file = test::writeTidyScene(dir, kThreeBoxes);
  const auto room = pipeline::sceneServedRoom(file, true);
  ASSERT_TRUE(room->world);
  ASSERT_EQ(room->world->objectCount(), 3);
  ASSERT_TRUE(room->renderer);
  EXPECT_FALSE(room->after_step) << "no receptacle: nothing is ever taken away";
  ServedInThread served(*room);
  const int port = served.port();
  ASSERT_GT(port, 0) << "serveRoom did not report its URL";
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5);
  c.set_read_timeout(10);

  const nlohmann::json truth = getJson(c, "/sim/objects");
  ASSERT_TRUE(truth.contains("objects")) << truth.dump();
  ASSERT_EQ(truth["objects"].size(), 3u) << truth.dump();
  const double starts[3][2] = {{1.10, 1.0}, {2.4, 2.6}, {4.2, 3.0}};
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& o = truth["objects"][static_cast<std::size_t>(i)];
    EXPECT_EQ(o["index"].get<int>(), i);
    EXPECT_NEAR(o["centre"][0].get<double>(), starts[i][0], 0.01) << o.dump();
    EXPECT_NEAR(o["centre"][1].get<double>(), starts[i][1], 0.01) << o.dump();
    EXPECT_GT(o["radius"].get<double>(), 0.0);
    EXPECT_FALSE(o["removed"].get<bool>());
  }

  const auto jpeg = c.Get("/overhead.jpg");
  ASSERT_TRUE(jpeg);
  ASSERT_EQ(jpeg->status, 200);
  const std::vector<unsigned char> bytes(jpeg->body.begin(), jpeg->body.end());
  const cv::Mat frame = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_FALSE(frame.empty());
  perception::DetectorParams dp;
  dp.decimate = 1.0f;
  std::set<int> ids;
  for (const perception::TagDetection& d : perception::TagDetector(dp).detect(frame)) ids.insert(d.id);
  for (const int tag : {1, 2, 3}) EXPECT_TRUE(ids.count(tag)) << "tag " << tag << " not on the overhead frame";
}

TEST(ServedRoom, AReceptacleThatTakesObjectsAwayRemovesOneRestingInIt) {
  const std::string dir = test::tidyDir("served_take_away");
  const std::string file = test::writeTidyScene(dir, std::string(test::kThreeObjects) + kWithReceptacle);
  const auto room = pipeline::sceneServedRoom(file, false);
  ASSERT_EQ(room->world->objectCount(), 4);
  ASSERT_TRUE(room->after_step);
  ServedInThread served(*room);
  const int port = served.port();
  ASSERT_GT(port, 0);
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5);
  c.set_read_timeout(5);
  // Bounded: 0.5 s of simulated rest; up to 30 s of wall time on a loaded machine.
  nlohmann::json truth;
  for (int k = 0; k < 300; ++k) {
    truth = getJson(c, "/sim/objects");
    if (truth.contains("objects") && truth["objects"].size() == 4u && truth["objects"][3]["removed"].get<bool>()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(truth.contains("objects")) << truth.dump();
  EXPECT_TRUE(truth["objects"][3]["removed"].get<bool>()) << truth.dump();
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(truth["objects"][static_cast<std::size_t>(i)]["removed"].get<bool>()) << "objects with goals stay";
}

TEST(ServedRoom, AnObjectIsTakenAwayOnlyOnceItRestsInsideTheReceptacle) {
  const std::string dir = test::tidyDir("take_away_rest");
  const pipeline::Scene scene =
      pipeline::loadScene(test::writeTidyScene(dir, std::string(test::kThreeObjects) + kWithReceptacle));
  const pipeline::TidyRoom room = pipeline::tidyRoomOfScene(scene);
  EXPECT_FALSE(pipeline::takenAwayWhenDelivered(room, 0)) << "a goal of its own";
  EXPECT_TRUE(pipeline::takenAwayWhenDelivered(room, 3));
  auto world = pipeline::makeTidyWorld(room, scene.sim.world, scene.sim.seed);
  const auto rule = pipeline::takeAwayDelivered(room, 0.5);
  ASSERT_TRUE(rule);
  // Shoved through the receptacle (0.2 m/s for 1 s): never at rest inside, never taken.
  world->setPushedObject(3);
  const Pose2 start = world->objectPose(3);
  const double dt = 0.01;
  for (int k = 0; k < 100; ++k) {
    world->setObjectPose({start.x - 0.2 + 0.004 * k, start.y, start.yaw});
    world->step(dt);
    rule(*world);
    ASSERT_FALSE(world->objectRemoved(3)) << "taken while moving, at step " << k;
  }
  // Left lying inside: taken once it has rested 0.5 s, not before.
  double taken_at = -1.0;
  const double t0 = world->time();
  for (int k = 0; k < 200 && taken_at < 0.0; ++k) {
    world->step(dt);
    rule(*world);
    if (world->objectRemoved(3)) taken_at = world->time() - t0;
  }
  ASSERT_GT(taken_at, 0.0) << "never taken away";
  EXPECT_GE(taken_at, 0.5 - 1e-9);
  EXPECT_LT(taken_at, 0.7);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(world->objectRemoved(i));
  EXPECT_EQ(world->pushedObject(), 0) << "the pushed object taken: the first one still in the room is";
}
