// The watchdog every skill consults before it computes a command.
#include <gtest/gtest.h>

#include <cmath>

#include "control/skill_watchdog.hpp"

namespace cp::control {
namespace {

SkillInput seen(double t, Vec2 object) {
  SkillInput in;
  in.t = t;
  in.object = object;
  return in;
}

SkillParams params() {
  SkillParams p;
  p.timeout = 10.0;
  p.object_lost_timeout = 1.0;
  p.goal_tolerance = 0.1;
  p.done_margin = 0.02;
  p.no_progress_window = 3.0;
  p.no_progress_min = 0.05;
  return p;
}

using K = WatchVerdict::Kind;
const Vec2 kGoal(5.0, 0.0);

TEST(SkillWatchdog, TheClockStartsAtTheFirstTickAndTimesOutAfterTimeout) {
  SkillWatchdog w;
  const SkillParams p = params();
  EXPECT_TRUE(w.admit(seen(100.0, Vec2::Zero()), kGoal, p).go());
  EXPECT_TRUE(w.admit(seen(110.0, Vec2::Zero()), kGoal, p).go());
  const WatchVerdict v = w.admit(seen(110.1, Vec2::Zero()), kGoal, p);
  EXPECT_EQ(v.kind, K::Fail);
  EXPECT_EQ(v.reason, "timeout");
}

TEST(SkillWatchdog, AMissingObjectHoldsUntilItIsLost) {
  SkillWatchdog w;
  const SkillParams p = params();
  ASSERT_TRUE(w.admit(seen(0.0, Vec2::Zero()), kGoal, p).go());
  SkillInput gone = seen(0.9, Vec2::Zero());
  gone.object_visible = false;
  WatchVerdict v = w.admit(gone, kGoal, p);
  EXPECT_EQ(v.kind, K::Hold);
  EXPECT_EQ(v.reason, "object not visible");
  gone.t = 1.1;
  v = w.admit(gone, kGoal, p);
  EXPECT_EQ(v.kind, K::Fail);
  EXPECT_EQ(v.reason, "object lost");
  // Seen again, the absence clock restarts from there.
  ASSERT_TRUE(w.admit(seen(1.2, Vec2::Zero()), kGoal, p).go());
  gone.t = 2.1;
  EXPECT_EQ(w.admit(gone, kGoal, p).kind, K::Hold);
}

TEST(SkillWatchdog, BadNumbersHoldWithTheirReason) {
  SkillWatchdog w;
  const SkillParams p = params();
  EXPECT_EQ(w.admit(seen(NAN, Vec2::Zero()), kGoal, p).reason, "invalid input: time is not finite");
  EXPECT_EQ(w.admit(seen(0.0, Vec2(NAN, 0.0)), kGoal, p).reason, "invalid input: object position is not finite");
}

TEST(SkillWatchdog, DeliveredWithinTheToleranceLessTheDoneMargin) {
  SkillWatchdog w;
  const SkillParams p = params();
  EXPECT_TRUE(w.admit(seen(0.0, kGoal - Vec2(0.09, 0.0)), kGoal, p).go());  // inside 0.1, outside 0.08
  const WatchVerdict v = w.admit(seen(0.1, kGoal - Vec2(0.07, 0.0)), kGoal, p);
  EXPECT_EQ(v.kind, K::Done);
  EXPECT_EQ(v.reason, "delivered");
}

TEST(SkillWatchdog, NoProgressWhenTheWayLeftStopsShrinking) {
  SkillWatchdog w;
  const SkillParams p = params();
  EXPECT_TRUE(w.progress(0.0, 2.0, p).go());
  EXPECT_TRUE(w.progress(2.9, 1.97, p).go());   // 3 cm: not progress
  EXPECT_TRUE(w.progress(2.95, 1.94, p).go());  // 6 cm: progress, the window restarts
  EXPECT_TRUE(w.progress(5.9, 1.93, p).go());
  const WatchVerdict v = w.progress(6.0, 1.93, p);
  EXPECT_EQ(v.kind, K::Fail);
  EXPECT_EQ(v.reason, "no progress");
  w.reset();
  EXPECT_TRUE(w.progress(100.0, 1.93, p).go());
}

TEST(SkillWatchdog, HeldStillFromOutsideTheNoProgressClockStops) {
  // A person in the way holds the robot for 20 s, far beyond the 3 s
  // window; the push goes on afterwards and fails only after 3 s more
  // without progress.
  SkillWatchdog w;
  SkillParams p = params();
  p.timeout = 100.0;
  const Vec2 object(1.0, 0.0);
  double t = 0.0;
  for (; t < 1.0; t += 0.1) {
    ASSERT_TRUE(w.admit(seen(t, object), kGoal, p).go());
    ASSERT_TRUE(w.progress(t, 4.0, p).go());
  }
  for (; t < 21.0; t += 0.1) {
    SkillInput in = seen(t, object);
    in.held = true;
    ASSERT_TRUE(w.admit(in, kGoal, p).go()) << t;
    ASSERT_TRUE(w.progress(t, 4.0, p).go()) << t;
  }
  for (; t < 22.85; t += 0.1) {
    ASSERT_TRUE(w.admit(seen(t, object), kGoal, p).go()) << t;
    ASSERT_TRUE(w.progress(t, 4.0, p).go()) << t;
  }
  bool failed = false;
  for (; t < 25.0 && !failed; t += 0.1) {
    if (!w.admit(seen(t, object), kGoal, p).go()) break;
    failed = w.progress(t, 4.0, p).kind == K::Fail;
  }
  EXPECT_TRUE(failed);
  // Not held: the same 20 s fail.
  SkillWatchdog plain;
  EXPECT_TRUE(plain.admit(seen(0.0, object), kGoal, p).go());
  EXPECT_TRUE(plain.progress(0.0, 4.0, p).go());
  EXPECT_TRUE(plain.admit(seen(20.0, object), kGoal, p).go());
  EXPECT_EQ(plain.progress(20.0, 4.0, p).kind, K::Fail);
}

}  // namespace
}  // namespace cp::control
