// sim --speed and --ui-linger: the pacer's schedule on a fake clock (no
// wall-clock timing in the test): the wait before each tick, the speed
// factor, unpaced speed 0, a loop that fell behind paced from where it is;
// and the console's linger default.
#include <gtest/gtest.h>

#include <vector>

#include "pipeline/console.hpp"
#include "pipeline/wall_clock_pacer.hpp"

using namespace cp::pipeline;

TEST(PacingDelay, WaitsUntilTheWallReachesTheSimulatedTimeOverTheSpeed) {
  EXPECT_DOUBLE_EQ(pacingDelay(0.0, 100.0, 1.0, 100.25, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(pacingDelay(0.0, 100.0, 1.0, 100.25, 2.0), 0.25);   // 1 s simulated = 0.5 s wall
  EXPECT_DOUBLE_EQ(pacingDelay(10.0, 100.0, 11.0, 100.0, 0.5), 2.0);  // slower than real time
  EXPECT_DOUBLE_EQ(pacingDelay(0.0, 100.0, 1.0, 101.5, 1.0), 0.0);    // behind: no wait
  EXPECT_DOUBLE_EQ(pacingDelay(0.0, 100.0, 1.0, 100.0, 0.0), 0.0);    // 0: as fast as possible
}

namespace {
// A fake wall clock that the pacer's sleeps advance; `work` is what each
// tick itself costs on the wall.
struct FakeWall {
  double now = 50.0;
  std::vector<double> sleeps;
};

double runTicks(WallClockPacer& pacer, FakeWall& wall, int n, double dt, double work) {
  cp::pipeline::TickState st;
  for (int i = 0; i < n; ++i) {
    st.t = 7.0 + i * dt;  // the session's clock need not start at 0
    wall.now += work;
    pacer.onTick(TickRecord{st, nullptr, {}, {}});
  }
  return wall.now;
}
}  // namespace

TEST(WallClockPacer, RealTimeTakesTheSimulatedDurationOnTheWall) {
  FakeWall wall;
  WallClockPacer pacer(1.0, [&] { return wall.now; }, [&](double s) { wall.sleeps.push_back(s), wall.now += s; });
  const double start = wall.now;
  // 501 ticks of 20 ms = 10 s simulated, each tick costing 2 ms of wall time.
  const double end = runTicks(pacer, wall, 501, 0.02, 0.002);
  EXPECT_NEAR(end - start, 10.0 + 0.002, 1e-9);
  EXPECT_EQ(wall.sleeps.size(), 500u);
  for (double s : wall.sleeps) EXPECT_NEAR(s, 0.018, 1e-9);
}

TEST(WallClockPacer, SpeedFourTakesAQuarterAndSpeedZeroNeverSleeps) {
  FakeWall wall;
  WallClockPacer fast(4.0, [&] { return wall.now; }, [&](double s) { wall.sleeps.push_back(s), wall.now += s; });
  double start = wall.now;
  EXPECT_NEAR(runTicks(fast, wall, 401, 0.02, 0.001) - start, 2.0 + 0.001, 1e-9);

  FakeWall wall0;
  WallClockPacer unpaced(0.0, [&] { return wall0.now; }, [&](double s) { wall0.sleeps.push_back(s); });
  start = wall0.now;
  EXPECT_NEAR(runTicks(unpaced, wall0, 400, 0.02, 0.001) - start, 0.4, 1e-9);
  EXPECT_TRUE(wall0.sleeps.empty());
}

TEST(WallClockPacer, ALoopThatFellBehindIsPacedFromWhereItIsWithoutABurst) {
  FakeWall wall;
  WallClockPacer pacer(1.0, [&] { return wall.now; }, [&](double s) { wall.sleeps.push_back(s), wall.now += s; });
  cp::pipeline::TickState st;
  st.t = 0.0;
  pacer.onTick(TickRecord{st, nullptr, {}, {}});
  st.t = 0.02;
  wall.now += 2.0;  // one tick took 2 s (the machine was busy)
  pacer.onTick(TickRecord{st, nullptr, {}, {}});
  EXPECT_TRUE(wall.sleeps.empty());
  // The next ticks are paced at 20 ms again, not run back to back to catch up.
  for (int i = 2; i < 10; ++i) {
    st.t = 0.02 * i;
    pacer.onTick(TickRecord{st, nullptr, {}, {}});
  }
  ASSERT_EQ(wall.sleeps.size(), 8u);
  for (double s : wall.sleeps) EXPECT_NEAR(s, 0.02, 1e-9);
}

// --ui-linger's default: an operator at a terminal gets a minute of review;
// a script or a test (no terminal to press Ctrl-C at) is not held up.
TEST(ConsoleLinger, SixtySecondsAtATerminalNoneOtherwiseAndAGivenValueKept) {
  ConsoleSetup setup;
  EXPECT_DOUBLE_EQ(consoleLinger(setup, true), 60.0);
  EXPECT_DOUBLE_EQ(consoleLinger(setup, false), 0.0);
  setup.linger_s = 5.0;
  EXPECT_DOUBLE_EQ(consoleLinger(setup, false), 5.0);
  setup.linger_s = 0.0;
  EXPECT_DOUBLE_EQ(consoleLinger(setup, true), 0.0);
}
