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
  EXPECT_TRUE(d->ranges().empty());
  EXPECT_LT(d->rangesStamp(), 0.0);
}

TEST(CallbackDriver, ForwardsTheDistanceSensorsWithTheirStamp) {
  cp::RangeReading near;
  near.bearing = 0.7;
  near.distance = 0.12;
  auto d = makeCallbackDriver(nullptr, nullptr, nullptr, [&] { return RangeScan{{near}, 4.5}; });
  const RangeScan s = d->rangeScan();
  ASSERT_EQ(s.readings.size(), 1u);
  EXPECT_DOUBLE_EQ(s.readings[0].distance, 0.12);
  EXPECT_DOUBLE_EQ(s.readings[0].bearing, 0.7);
  EXPECT_DOUBLE_EQ(d->rangesStamp(), 4.5);
}
