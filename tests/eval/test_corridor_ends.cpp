// [ours] The corridor's round ends at w = 1.0 m in the simulator, on random
// objects of seed 1 (`eval --objects random:200 --object-seed 1`) that `ours`
// delivered with the robot past the edge before corridor_start_room and
// done_stall_time: the same trials (noisy sensing, the sweep's seeds) with
// the two keys off, as before, and on (done_stall_time is on in `ours`,
// corridor_start_room is not: see control/README.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "eval/batch.hpp"
#include "eval/object_choice.hpp"
#include "eval/protocol.hpp"
#include "sim/object_set.hpp"

using namespace cp;
using namespace cp::eval;

namespace {

struct Case {
  const char* object;
  const char* path;
};

std::vector<TrialResult> runCases(const std::vector<Case>& cases, bool keys_on) {
  ObjectChoice choice;
  choice.objects = "random:200";
  choice.object_seed = 1;
  const SweepObjects drawn = chooseSweepObjects(choice, sim::defaultObjectSetPath(CP_SOURCE_DIR), sim::WorldParams{});
  std::vector<std::string> names;
  for (const sim::ObjectSpec& o : drawn.set) names.push_back(o.name);
  std::vector<TrialSpec> specs;
  for (const Case& c : cases) {
    ProtocolOptions proto;
    proto.controllers = {"ours"};
    proto.paths = {c.path};
    proto.widths = {1.0};
    proto.trials = 1;
    proto.objects = {c.object};
    for (const TrialSpec& s : expandTrials(proto, names)) specs.push_back(s);
  }
  TrialConfig cfg;
  cfg.sensing = "noisy";
  // Both keys set either way: corridor_start_room is off in `ours` (a robot
  // beside a narrow corridor along a wall kept its room towards the wall),
  // so this measures the option itself.
  cfg.scene.skill.corridor_start_room = keys_on;
  cfg.scene.skill.done_stall_time = keys_on ? 3.0 : 0.0;
  cfg.scene.skill.explicit_keys = {"corridor_start_room", "done_stall_time"};
  return runBatch(specs, drawn.set, cfg, 2);
}

}  // namespace

TEST(CorridorEndsClosedLoop, TheStartRoomAndTheGoalStallDeliverTheseObjectsInsideTheCorridorAtOneMetre) {
  // Before: every one delivered (or stuck) with the robot's disc past the
  // round start or the round end of the corridor (the sweep's trials.csv).
  // s1_3_box, s1_30_box, s1_21_T: the robot behind the start, pulled in by the
  // guard, pushed from 40 deg off; s1_64_T: round the object at the goal.
  const std::vector<Case> cases = {
      {"s1_3_box", "straight"}, {"s1_30_box", "straight"}, {"s1_64_T", "straight"}, {"s1_21_T", "sine"}};
  const std::vector<TrialResult> before = runCases(cases, false);
  const std::vector<TrialResult> now = runCases(cases, true);
  ASSERT_EQ(before.size(), cases.size());
  ASSERT_EQ(now.size(), cases.size());
  int before_ok = 0, now_ok = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::printf("[measured] %s %s w = 1.0: before %s/%s (%.3f m past), now %s/%s (%.3f m past), %.0f s\n",
                cases[i].object, cases[i].path, before[i].delivered ? "delivered" : "not delivered",
                before[i].corridor_violated ? "violated" : "inside", before[i].max_violation_m,
                now[i].delivered ? "delivered" : "not delivered", now[i].corridor_violated ? "violated" : "inside",
                now[i].max_violation_m, now[i].time_s);
    before_ok += before[i].success();
    now_ok += now[i].success();
    EXPECT_TRUE(now[i].success()) << cases[i].object << " " << cases[i].path;
    EXPECT_FALSE(before[i].success()) << cases[i].object << " " << cases[i].path;
  }
  std::printf("[measured] success %d of %zu before, %d now\n", before_ok, cases.size(), now_ok);
}
