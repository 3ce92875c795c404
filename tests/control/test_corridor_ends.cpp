// [ours] The corridor's two round ends at w = 1.0 m: the robot put behind
// the path's start keeps the room it was put in until it is first inside
// (StartRoom, corridor_start_room), and an object that lies within the
// skill's tolerance of the goal but comes no closer counts as delivered
// (nearGoalStalled, done_stall_time).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/skill_watchdog.hpp"
#include "control/start_room.hpp"

using namespace cp;
using namespace cp::control;

TEST(StartRoom, KeepsTheFirstExcessUntilTheRobotIsInsideOnce) {
  StartRoom r;
  // Put 0.25 m past the edge: that much room, also while it moves further in.
  EXPECT_DOUBLE_EQ(r.update(0.25), 0.25);
  EXPECT_DOUBLE_EQ(r.update(0.10), 0.25);
  EXPECT_DOUBLE_EQ(r.update(0.30), 0.25);  // the room does not grow with the excess
  // Inside once: no room from then on, wherever it goes.
  EXPECT_DOUBLE_EQ(r.update(-0.01), 0.0);
  EXPECT_DOUBLE_EQ(r.update(0.15), 0.0);
  EXPECT_DOUBLE_EQ(r.room(), 0.0);
  // A non-finite excess changes nothing.
  StartRoom q;
  EXPECT_DOUBLE_EQ(q.update(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_DOUBLE_EQ(q.update(0.2), 0.2);
  EXPECT_DOUBLE_EQ(q.update(std::numeric_limits<double>::infinity()), 0.2);
}

TEST(StartRoom, NoneForARobotPutInsideAndAgainAfterReset) {
  StartRoom r;
  EXPECT_DOUBLE_EQ(r.update(-0.05), 0.0);
  EXPECT_DOUBLE_EQ(r.update(0.2), 0.0);
  r.reset();
  EXPECT_DOUBLE_EQ(r.update(0.2), 0.2);
}

TEST(NearGoalStalled, OnlyWithinTheToleranceAndOnlyAfterItsTimeWithoutProgress) {
  double best = std::numeric_limits<double>::infinity(), t_best = 0.0;
  // Outside the tolerance: never, however long.
  EXPECT_FALSE(nearGoalStalled(0.0, 0.08, 0.06, 3.0, best, t_best));
  EXPECT_FALSE(nearGoalStalled(10.0, 0.08, 0.06, 3.0, best, t_best));
  // Inside at t = 10: the clock starts there.
  EXPECT_FALSE(nearGoalStalled(10.0, 0.055, 0.06, 3.0, best, t_best));
  EXPECT_FALSE(nearGoalStalled(12.9, 0.050, 0.06, 3.0, best, t_best));  // 5 mm closer: not progress
  EXPECT_TRUE(nearGoalStalled(13.1, 0.052, 0.06, 3.0, best, t_best));
  // Coming 1 cm closer starts the clock again.
  best = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(nearGoalStalled(20.0, 0.058, 0.06, 3.0, best, t_best));
  EXPECT_FALSE(nearGoalStalled(22.0, 0.045, 0.06, 3.0, best, t_best));
  EXPECT_FALSE(nearGoalStalled(24.5, 0.046, 0.06, 3.0, best, t_best));
  EXPECT_TRUE(nearGoalStalled(25.1, 0.046, 0.06, 3.0, best, t_best));
  // Leaving the tolerance resets it.
  EXPECT_FALSE(nearGoalStalled(26.0, 0.07, 0.06, 3.0, best, t_best));
  EXPECT_FALSE(nearGoalStalled(27.0, 0.05, 0.06, 3.0, best, t_best));
  EXPECT_FALSE(nearGoalStalled(29.9, 0.05, 0.06, 3.0, best, t_best));
  // Off: never.
  double b2 = std::numeric_limits<double>::infinity(), t2 = 0.0;
  for (double t = 0.0; t < 100.0; t += 1.0) EXPECT_FALSE(nearGoalStalled(t, 0.01, 0.06, 0.0, b2, t2));
}

TEST(SkillWatchdog, DoneStallTimeDeliversAnObjectStuckInsideTheTolerance) {
  SkillParams p;
  p.goal_tolerance = 0.06;
  p.done_margin = 0.03;
  p.done_stall_time = 3.0;
  const Vec2 goal(3.0, 0.0);
  auto at = [](double t, Vec2 o) {
    SkillInput in;
    in.t = t;
    in.object = o;
    return in;
  };
  SkillWatchdog w;
  // 5 cm from the goal (outside the stop radius of 3 cm) and no closer.
  for (double t = 0.0; t <= 3.0; t += 0.1) ASSERT_TRUE(w.admit(at(t, {2.95, 0.0}), goal, p).go()) << t;
  const WatchVerdict v = w.admit(at(3.2, {2.951, 0.0}), goal, p);
  EXPECT_EQ(v.kind, WatchVerdict::Kind::Done);
  EXPECT_EQ(v.reason, "delivered");
  // Off (the default): the same ticks go on.
  p.done_stall_time = 0.0;
  SkillWatchdog off;
  for (double t = 0.0; t <= 10.0; t += 0.1) EXPECT_TRUE(off.admit(at(t, {2.95, 0.0}), goal, p).go()) << t;
}
