// The stop guard zeros its drivers on scope exit, on stopAll and on a signal.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include "fake_driver.hpp"
#include "kinematic_backend.hpp"
#include "robot_io/stop_guard.hpp"

using namespace cp::robot_io;

TEST(StopGuard, ScopeExitStopsEveryDriverAndWaitsForTheZeros) {
  cp::test::RecordingDriver a, b;
  {
    StopGuard guard({&a, &b});
    a.sendVelocity({0.2, 0, 0});
    b.sendVelocity({0, 0, 1});
  }
  EXPECT_TRUE(a.last().isZero());
  EXPECT_TRUE(b.last().isZero());
  EXPECT_GE(a.waitedStops(), 1);
  EXPECT_GE(b.waitedStops(), 1);
}

TEST(StopGuard, StopAllZerosRegisteredDriversOnly) {
  cp::test::RecordingDriver a, b;
  StopGuard guard({&a});
  a.sendVelocity({0.2, 0, 0});
  b.sendVelocity({0.2, 0, 0});
  StopGuard::stopAll();
  EXPECT_TRUE(a.last().isZero());
  EXPECT_FALSE(b.last().isZero());
  guard.remove(a);
  a.sendVelocity({0.2, 0, 0});
  StopGuard::stopAll();
  EXPECT_FALSE(a.last().isZero());
}

TEST(StopGuard, SigtermStopsTheDriversAndRequestsExit) {
  cp::test::RecordingDriver a;
  {
    StopGuardParams p;
    p.exit_grace = 10.0;  // this test leaves the scope itself
    StopGuard guard({&a}, p);
    EXPECT_FALSE(StopGuard::stopRequested());
    a.sendVelocity({0.2, 0, 0});
    ASSERT_EQ(kill(getpid(), SIGTERM), 0);
    ASSERT_TRUE(cp::test::eventually([] { return StopGuard::stopRequested(); }, 5.0));
    EXPECT_EQ(StopGuard::signalNumber(), SIGTERM);
    ASSERT_TRUE(cp::test::eventually([&] { return a.waitedStops() >= 1; }, 5.0));
    EXPECT_TRUE(a.last().isZero());
  }
  // The previous (default) handler is back: no guard is left.
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}
