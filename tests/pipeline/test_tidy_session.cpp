// A room tidied in one run (simulated, lockstep, noisy sensing): every
// object delivered, a shoved object planned from where it lies, an object
// walled in reported while the rest are delivered, the way cleared of an
// object that blocks the only corridor, and a robot that starts wedged
// against a wall backing out.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "pipeline/box_delivery.hpp"
#include "pipeline/tidy_session.hpp"
#include "sim/world.hpp"
#include "tidy_scene.hpp"
#include "tidy_shove.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

TidyOptions quietOptions() {
  TidyOptions o;
  o.push_outputs = false;
  return o;
}

// A 6 x 3 m room (0.05 m cells, walls one cell thick all round) split at
// x = 2.0..2.1 m by a wall whose only gap is y = 1.15..2.05 m. Returns the
// map YAML.
std::string writeGapMap(const std::string& dir) {
  const int w = 120, h = 60;
  std::ofstream pgm(dir + "/gap.pgm", std::ios::binary);
  pgm << "P5\n" << w << " " << h << "\n255\n";
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const double x = (col + 0.5) * 0.05, y = (h - 1 - row + 0.5) * 0.05;  // row 0 is the top
      const bool border = row == 0 || col == 0 || row == h - 1 || col == w - 1;
      const bool wall = x > 2.0 && x < 2.1 && (y < 1.15 || y > 2.05);
      pgm.put(static_cast<char>(border || wall ? 0 : 254));
    }
  const std::string yaml = dir + "/gap.yaml";
  std::ofstream(yaml) << "image: gap.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml;
}

}  // namespace

TEST(TidySession, ThreeObjectsWithGoalsAreDeliveredInOneRun) {
  const std::string dir = test::tidyDir("three");
  const Scene scene = loadScene(test::writeTidyScene(dir, test::kThreeObjects));
  const TidyRoom room = tidyRoomOfScene(scene);
  ASSERT_EQ(room.objects.size(), 3u);
  const TidyResult r = runTidy(scene, room, quietOptions(), dir + "/out");
  EXPECT_EQ(r.delivered, 3);
  EXPECT_EQ(exitCodeOf(r), 0);
  std::vector<int> orders;
  for (const ObjectOutcome& o : r.objects) {
    EXPECT_TRUE(o.delivered) << o.name << ": " << o.reason;
    EXPECT_EQ(o.attempts, 1) << o.name;
    EXPECT_LT((o.final_position - o.goal).norm(), scene.goal_tolerance) << o.name;
    EXPECT_GT(o.path_m, 0.5) << o.name;
    orders.push_back(o.order);
  }
  std::sort(orders.begin(), orders.end());
  EXPECT_EQ(orders, (std::vector<int>{0, 1, 2}));
  // Nearest first from the robot at (0.38, 1.0): the box beside it, then the tin, then the cube.
  EXPECT_EQ(r.objects[0].order, 0);
  EXPECT_EQ(r.objects[2].order, 2);
  EXPECT_LT(r.objects[0].delivered_at_s, r.objects[2].delivered_at_s);
  EXPECT_GT(r.robot_path_m, 3.0);
  EXPECT_GT(r.effort, 0.5);
  EXPECT_LT(r.effort, 1.0);

  std::ifstream js(dir + "/out/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["objects_total"], 3);
  EXPECT_EQ(j["objects_delivered"], 3);
  EXPECT_EQ(j["delivery_times_s"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["effort"].get<double>(), r.effort);
  std::ifstream csv(dir + "/out/tidy.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 4);  // header + one row per object
}

TEST(TidySession, AShovedObjectIsPlannedFromWhereItNowLies) {
  // Delivering `first` shoves `nudged` (measured: 0.14 m; the robot may
  // shove a room object: room_range_filter.hpp). The plan of `nudged` must
  // start where it lies after that push, not where the room began.
  const test::Shove s = test::tidyWithAShove("nudge", "[5.0, 3.8]", quietOptions());
  EXPECT_GT(s.shoved_m, 0.1) << "the first push did not shove the second object";
  // The plan starts where the object lies (the sensing's noise: 5 mm).
  EXPECT_LT(s.plan_from_lay_m, 0.03);
  EXPECT_GT(s.plan_from_start_m, 0.07);
}

TEST(TidySession, AWalledInObjectIsReportedAndTheRestDelivered) {
  const std::string dir = test::tidyDir("pocket");
  const std::string map = test::writePocketMap(dir);
  std::string tail = test::kPocketObjects;
  const Scene scene = loadScene(test::writeTidyScene(dir, tail, map));
  const TidyRoom room = tidyRoomOfScene(scene);
  const TidyResult r = runTidy(scene, room, quietOptions(), dir + "/out");
  EXPECT_EQ(r.delivered, 1);
  EXPECT_EQ(exitCodeOf(r), 1);
  EXPECT_TRUE(r.objects[0].delivered) << r.objects[0].reason;
  const ObjectOutcome& tin = r.objects[1];
  EXPECT_FALSE(tin.delivered);
  EXPECT_EQ(tin.attempts, 2);  // skipped, tried once more after the others
  EXPECT_NE(tin.reason.find("no corridor"), std::string::npos) << tin.reason;
  EXPECT_LT((tin.final_position - room.objects[1].start.position()).norm(), 0.01);  // never touched
}

TEST(TidySession, AnObjectBlockingTheOnlyCorridorIsPushedAsideAndBothDelivered) {
  // `through` must pass the wall's gap; `blocker` stands just past it, its
  // disc and the corridor's margins closing the gap's mouth (no corridor for
  // `through` among the others). The robot starts on the blocker's side
  // (nothing bigger than an object passes where an object cannot), nearer
  // the short push of `through`, which is chosen first. One attempt per
  // object: without clearing the way `through` is given up at once.
  // `through` lies 0.7 m short of the gap: at 0.3 m (x = 1.7) its own disc
  // closed the gap to the robot, which then never got behind it (its push
  // timed out 1.80 m from the goal).
  const std::string dir = test::tidyDir("clear_way");
  const std::string map = writeGapMap(dir);
  const Scene scene = loadScene(test::writeTidyScene(dir, R"(objects:
  - {tag: 1, name: through, object: large_box, start: [1.3, 1.6, 0.0], goal: [3.4, 1.0]}
  - {tag: 2, name: blocker, object: large_box, start: [2.45, 1.6, 0.0], goal: [5.6, 2.6]}
)", map));
  TidyRoom room = tidyRoomOfScene(scene);
  room.robot_start = Pose2{3.0, 0.5, 0.0};
  TidyOptions opts = quietOptions();
  opts.attempts = 1;
  const TidyResult r = runTidy(scene, room, opts, dir + "/out");
  EXPECT_GE(r.ways_cleared, 1);
  EXPECT_EQ(r.delivered, 2) << r.objects[0].reason << " / " << r.objects[1].reason;
  EXPECT_TRUE(r.objects[0].delivered) << r.objects[0].reason;
  EXPECT_TRUE(r.objects[1].delivered) << r.objects[1].reason;
  EXPECT_EQ(exitCodeOf(r), 0);
}

TEST(TidySession, ARobotWedgedAgainstAWallBacksOutAndDelivers) {
  // The robot starts pressed 3 mm into the room's left wall (bumper
  // pressed): the safety layer zeros every command while it is, so the
  // travel and the push stopped at once; backing out frees it.
  const std::string dir = test::tidyDir("wedged");
  const std::string map = writeGapMap(dir);
  const Scene scene = loadScene(test::writeTidyScene(dir, R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.2, 1.8, 0.0], goal: [1.2, 0.6]}
)", map));
  TidyRoom room = tidyRoomOfScene(scene);
  room.robot_start = Pose2{0.05 + scene.robot_radius - 0.003, 1.8, 0.0};
  {
    // The start as the tidy run's world makes it: the bumper is pressed.
    const auto world = makeTidyWorld(room, scene.sim.world, scene.sim.seed);
    world->step(1.0 / scene.sim.control_rate);
    ASSERT_TRUE(world->bumperPressed());
  }
  const TidyResult r = runTidy(scene, room, quietOptions(), dir + "/out");
  EXPECT_GE(r.backouts, 1);
  EXPECT_EQ(r.delivered, 1) << r.objects[0].reason;
  EXPECT_EQ(r.objects[0].attempts, 1);
}

TEST(TidySession, ABoxBesideAWallIsReachedFromCloserBehindIt) {
  // Box-Delivery's small_columns room of seed 7 with its box0 alone, 0.83 m
  // from the left wall, and the robot where it stood after the episode's
  // other boxes (in the receptacle's corner). The push goes east, past a
  // column: 0.15 m behind the box's disc the robot's disc would reach into
  // the wall; 0.03 m behind it fits. Without a reachable staging point the
  // skill's own approach drove straight at the box, towards the column
  // between them, and was held there until the push's timeout.
  const std::string dir = test::tidyDir("beside_wall");
  Scene scene = loadScene(test::writeTidyScene(dir, ""));
  scene.sim.seed = scene.planner.seed = 7;
  scene.planner.length_slack = 0.5;  // as tidy --benchmark
  BoxDeliveryRoom bench = makeBoxDelivery(BoxDeliveryLayout::SmallColumns, false, 7);
  TidyRoom room = bench.room;
  room.objects.resize(1);
  room.robot_start = Pose2{8.62, 4.26, 0.34};
  const Vec2 at = room.objects[0].start.position();
  const double r_o = room.objects[0].radius();
  // The test's premise: 0.15 m behind, the robot's disc is in the wall; 0.03 m behind, it is not.
  ASSERT_LT(at.x() - (r_o + scene.robot_radius + 0.15), scene.robot_radius);
  ASSERT_GT(at.x() - (r_o + scene.robot_radius + 0.03), scene.robot_radius + 0.01);
  TidyOptions opts = quietOptions();
  opts.attempts = 1;
  const TidyResult r = runTidy(scene, room, opts, dir + "/out");
  EXPECT_EQ(r.delivered, 1) << r.objects[0].reason;
}
