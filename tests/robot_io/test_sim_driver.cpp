// The in-process driver passes commands straight to its callbacks.
#include <gtest/gtest.h>

#include <limits>

#include "robot_io/sim_driver.hpp"

using namespace cp::robot_io;

TEST(CallbackDriver, ForwardsCommandsAndReadings) {
  std::vector<cp::Twist2> sent;
  bool bump = false;
  auto d = makeCallbackDriver([&](const cp::Twist2& t) { sent.push_back(t); },
                              [] {
                                Odometry o;
                                o.x = 2.0;
                                o.seq = 7;
                                return std::optional<Odometry>(o);
                              },
                              [&] { return bump; });
  d->sendVelocity({0.1, 0.0, 0.5});
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_DOUBLE_EQ(sent[0].wz, 0.5);
  d->sendVelocity({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  EXPECT_TRUE(sent.back().isZero());
  d->stop();
  EXPECT_TRUE(sent.back().isZero());
  auto o = d->odometry();
  ASSERT_TRUE(o);
  EXPECT_DOUBLE_EQ(o->x, 2.0);
  EXPECT_GE(o->stamp, 0.0);  // stamped when the callee left it unset
  EXPECT_FALSE(d->bumper());
  bump = true;
  EXPECT_TRUE(d->bumper());
  EXPECT_EQ(d->state(), ConnectionState::Connected);
  const std::size_t before = sent.size();
  d.reset();  // destruction zeros
  ASSERT_EQ(sent.size(), before + 1);
  EXPECT_TRUE(sent.back().isZero());
}

TEST(CallbackDriver, NullCallbacksAreSafe) {
  auto d = makeCallbackDriver(nullptr, nullptr, nullptr);
  d->sendVelocity({0.1, 0, 0});
  EXPECT_FALSE(d->odometry());
  EXPECT_FALSE(d->bumper());
}
