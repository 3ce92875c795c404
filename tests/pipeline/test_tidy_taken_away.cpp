// A neighbour shoved into a receptacle that takes objects away and taken
// there (as sim-server's room takes what rests inside, and the live room's
// look marks what it last saw inside and sees no more) counts as
// delivered by that shove: the order does not pick it again, no push of
// its own is made, and the run ends with every object delivered (exit 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/tidy_outcomes.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_sensing.hpp"
#include "pipeline/tidy_session.hpp"
#include "pipeline/tidy_sim_world.hpp"
#include "pipeline/tidy_take_away.hpp"
#include "sim/world.hpp"
#include "tidy_scene.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

// The noisy sensing, whose every look at the room first has the room take
// away what lies inside a receptacle that takes objects away (the live
// room's rule; the simulated tidy run takes only what its own push
// delivered).
class TakingAwaySensing : public TidySensing {
 public:
  TakingAwaySensing(const TidyRoom& room, SimTidyWorld& world, std::unique_ptr<TidySensing> inner)
      : room_(room), world_(world), inner_(std::move(inner)) {}
  Vec2 sensed(int j) override {
    for (int k = 0; k < world_.objectCount(); ++k)
      if (!world_.objectRemoved(k) && takenAwayWhenDelivered(room_, k) &&
          insideReceptacle(room_, k, world_.objectCentre(k))) {
        world_.removeObject(k);
        taken.push_back(k);
      }
    return inner_->sensed(j);
  }
  StateSource& pushSource(int k, int pushed) override {
    pushes.push_back(pushed);
    return inner_->pushSource(k, pushed);
  }
  std::vector<int> taken;   ///< the objects the room took away, in turn
  std::vector<int> pushes;  ///< the object of every push

 private:
  const TidyRoom& room_;
  SimTidyWorld& world_;
  std::unique_ptr<TidySensing> inner_;
};

}  // namespace

TEST(TidyTakenAway, ANeighbourShovedIntoTheReceptacleCountsDelivered) {
  const std::string dir = test::tidyDir("taken_away");
  const Scene scene = loadScene(test::writeTidyScene(dir, R"(objects:
  - {tag: 1, name: first, object: large_box, start: [2.0, 2.4, 0.0], goal: [2.0, 3.3]}
  - {tag: 2, name: nudged, object: large_box, start: [2.35, 2.1, 0.5]}
receptacle: {rectangle: [2.42, 0.3, 5.0, 2.35], takes_away: true}
)"));
  const TidyRoom room = tidyRoomOfScene(scene);
  SimTidyWorld world(room, scene.sim.world, scene.sim.seed);
  TakingAwaySensing sensing(room, world, makeTidySensing("noisy", scene, room, world.world()));
  TidyOptions opts;
  opts.push_outputs = false;
  const TidyResult r = runTidyIn(world, sensing, scene, room, opts, dir + "/out");
  // Delivering `first` shoved `nudged` 0.14 m, from 7 cm outside the
  // receptacle's edge (x = 2.42) to inside it, where the room took it away.
  ASSERT_EQ(r.objects.size(), 2u);
  const ObjectOutcome& first = r.objects[0];
  const ObjectOutcome& nudged = r.objects[1];
  EXPECT_FALSE(room.receptacle->contains(room.objects[1].start.position()));
  EXPECT_TRUE(room.receptacle->contains(nudged.final_position))
      << "the first push did not shove it in: (" << nudged.final_position.x() << ", " << nudged.final_position.y()
      << ")";
  EXPECT_EQ(sensing.taken, std::vector<int>{1});
  // Counted delivered by the shove, never pushed itself.
  EXPECT_TRUE(first.delivered) << first.reason;
  EXPECT_EQ(first.order, 0);
  EXPECT_TRUE(nudged.delivered) << nudged.reason;
  EXPECT_TRUE(nudged.shoved_in);
  EXPECT_EQ(nudged.order, 1);
  EXPECT_EQ(nudged.attempts, 0);
  EXPECT_EQ(sensing.pushes, std::vector<int>{0}) << "a push of the object taken away was made";
  EXPECT_EQ(r.delivered, 2);
  EXPECT_FALSE(r.runtime_fault) << r.fault;
  EXPECT_EQ(exitCodeOf(r), 0);
  std::ifstream js(dir + "/out/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["objects_delivered"], 2);
  EXPECT_EQ(j["objects"][1]["shoved_in"], true);
  EXPECT_EQ(j["objects"][0]["shoved_in"], false);
  // tidy.csv says the same in its shoved_in column (the one before reason).
  std::ifstream csv(dir + "/out/tidy.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> cells;
    std::stringstream cellsOf(line);
    for (std::string cell; std::getline(cellsOf, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");  // an empty reason
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 3u);  // header + one row per object
  const auto& header = rows[0];
  const auto column = std::find(header.begin(), header.end(), "shoved_in");
  ASSERT_NE(column, header.end()) << "tidy.csv has no shoved_in column";
  const auto at = static_cast<std::size_t>(column - header.begin());
  ASSERT_EQ(rows[1].size(), header.size());
  ASSERT_EQ(rows[2].size(), header.size());
  EXPECT_EQ(rows[1][0], "first");
  EXPECT_EQ(rows[1][at], "0");
  EXPECT_EQ(rows[2][0], "nudged");
  EXPECT_EQ(rows[2][at], "1");
}
