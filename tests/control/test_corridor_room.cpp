// [ours] The robot's own corridor margin where it cannot fit beside the
// object (w = 1.0 m in the protocol): guardRoom, the fit test with its share,
// and the stall latch that grants the room only while the push is stuck.
#include <gtest/gtest.h>

#include <cstdio>

#include "checkworld/box2d_push_world.hpp"
#include "control/controller_factory.hpp"
#include "control/stall_latch.hpp"
#include "control/target_point.hpp"
#include "narrow_sine_trial.hpp"

using namespace cp;
using namespace cp::control;

namespace {
constexpr double kRR = 0.23;
}  // namespace

TEST(GuardRoom, NoneWhereTheRobotFitsBesideTheObjectElseItsShare) {
  // w = 1.4 m: 2 r_R + r_O = 0.56 <= 0.7, the robot passes beside a 0.10 m object.
  EXPECT_DOUBLE_EQ(guardRoom(0.7, kRR, 0.10, 1.0), 0.0);
  // w = 1.0 m, r_O 0.20: relocating round it needs 0.16 m past the edge.
  EXPECT_NEAR(guardRoom(0.5, kRR, 0.20, 1.0), 0.16, 1e-12);
  EXPECT_NEAR(guardRoom(0.5, kRR, 0.20, 0.5), 0.08, 1e-12);
  EXPECT_DOUBLE_EQ(guardRoom(0.5, kRR, 0.20, 0.0), 0.0);
  // The share is clamped to [0, 1].
  EXPECT_NEAR(guardRoom(0.5, kRR, 0.20, 3.0), 0.16, 1e-12);
  EXPECT_DOUBLE_EQ(guardRoom(0.5, kRR, 0.20, -1.0), 0.0);
}

TEST(GuardRoom, TheFitTestKeepsTheRobotInsideWithShareZero) {
  // w = 1.0 m, r_O 0.20: an object 0.2 m off the path pushed back to a
  // waypoint 1 m ahead puts the pushing pose 0.28 m out, the robot's disc
  // 0.014 m past the edge: inside the room (0.16 m), outside the corridor.
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 1.0, kRR, 0.20);
  const Vec2 o(1.0, 0.2), t(2.0, 0.0);
  EXPECT_TRUE(straightPushFits(c, o, t, 1.0, 0.0, 1.0));
  EXPECT_FALSE(straightPushFits(c, o, t, 1.0, 0.0, 0.0));
  const double e0 = straightPushExcess(c, o, t, 1.0, 0.0, 0.0);
  EXPECT_NEAR(e0, 0.014, 0.002);
  // Along the path from its centre line the push fits either way.
  EXPECT_TRUE(straightPushFits(c, {1.0, 0.0}, {2.0, 0.0}, 1.0, 0.0, 0.0));
  std::printf("[measured] robot disc past the edge with share 0: %.3f m\n", e0);
}

TEST(StallLatch, ClosesAfterItsTimeWithoutProgressAndOpensAfterTheRelease) {
  StallLatch latch(6.0, 0.02, 0.1);
  // Progress of 5 cm per second: never closes.
  double remaining = 5.0;
  for (int k = 0; k <= 20; ++k) EXPECT_FALSE(latch.update(k, remaining -= 0.05)) << k;
  // Stuck (1 cm over 10 s, below the 2 cm that count): closes just after 6 s.
  const double stuck_from = 20.0;
  bool closed = false;
  double t_closed = -1.0;
  for (double t = stuck_from + 0.5; t <= stuck_from + 10.0; t += 0.5) {
    closed = latch.update(t, remaining - 0.001 * (t - stuck_from));
    if (closed && t_closed < 0.0) t_closed = t;
  }
  EXPECT_TRUE(closed);
  EXPECT_NEAR(t_closed, stuck_from + 6.5, 1e-9);
  remaining -= 0.01;
  // Closed, 5 cm of progress is not enough to open it; 10 cm more is.
  EXPECT_TRUE(latch.update(31.0, remaining - 0.05));
  EXPECT_FALSE(latch.update(32.0, remaining - 0.11));
}

TEST(StallLatch, HeldTimeDoesNotCountAndZeroTimeNeverCloses) {
  StallLatch latch(6.0);
  latch.update(0.0, 3.0);
  latch.hold(5.0);  // a safety function held the robot 5 s
  EXPECT_FALSE(latch.update(8.0, 3.0));  // 8 s, 3 of them free to move
  EXPECT_TRUE(latch.update(11.5, 3.0));  // 6.5 s free
  StallLatch off(0.0);
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(off.update(k, 3.0));
  // reset opens it and restarts the clock.
  latch.reset();
  EXPECT_FALSE(latch.update(20.0, 3.0));
  EXPECT_FALSE(latch.update(25.0, 3.0));
}

// Closed loop in the check world, the sine at w = 1.0 m (the robot never fits
// beside the object there), seed 42. With the whole room past the edge
// (corridor_guard_room 1, no stall_room_time: `ours` before it kept the
// robot inside, test_narrow_room.cpp) the robot left the
// corridor relocating round the offset-mass box (0.041 m past the edge) and
// in 2 more of the 5 objects; with corridor_guard_room 0 and stall_room_time
// 10 s it stays inside in all five.

// (corridor_start_room and done_stall_time off in both, as when this was
// measured: with the start room the offset-mass box is delivered inside
// even with the whole room, 0.105 m inside.)
TEST(GuardRoomClosedLoop, TheRobotStaysInsideTheNarrowSine) {
  SkillParams old_room;
  old_room.corridor_guard_room = 1.0;
  old_room.stall_room_time = 0.0;
  old_room.corridor_start_room = false;
  old_room.done_stall_time = 0.0;
  old_room.explicit_keys = {"corridor_guard_room", "stall_room_time", "corridor_start_room", "done_stall_time"};
  SkillParams inside = old_room;
  inside.corridor_guard_room = 0.0;
  inside.stall_room_time = 10.0;
  int old_ok = 0, new_ok = 0, new_delivered = 0;
  for (const auto& obj : cp::checkworld::standardObjects()) {
    const auto before = cp::control_test::narrowSineTrial(obj, old_room);
    const auto after = cp::control_test::narrowSineTrial(obj, inside);
    std::printf("[measured] %-12s room 1: %s, robot %.3f m past the edge | room 0: %s, robot %.3f m, object %.3f m, %.0f s\n",
                obj.name.c_str(), before.end_state.c_str(), before.max_robot_violation, after.end_state.c_str(),
                after.max_robot_violation, after.max_object_violation, after.time);
    old_ok += before.delivered && !before.violated;
    new_ok += after.delivered && !after.violated;
    new_delivered += after.delivered;
    if (obj.name == "offset_mass") {
      // The case from the failing set: delivered before, but outside the corridor.
      EXPECT_TRUE(before.delivered);
      EXPECT_TRUE(before.violated);
      EXPECT_GT(before.max_robot_violation, 0.01);
      EXPECT_TRUE(after.delivered);
      EXPECT_FALSE(after.violated);
    }
  }
  std::printf("[measured] delivered inside the corridor: %d of 5 before, %d of 5 now\n", old_ok, new_ok);
  EXPECT_EQ(new_delivered, 5);
  EXPECT_GE(new_ok, 4);
  EXPECT_LT(old_ok, new_ok);
}
