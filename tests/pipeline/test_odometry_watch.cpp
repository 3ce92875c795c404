// The session's odometry watch: what it feeds the plausibility checker (each
// recorded sample once, up to its tick; the driver's latest only when new)
// and that its fault comes from the samples and the commands of the ticks.
#include <gtest/gtest.h>

#include "pipeline/odometry_watch.hpp"
#include "robot_io/sim_driver.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

std::pair<double, std::array<double, 7>> row(double t, double x, double seq) {
  return {t, {x, 0.0, 0.0, 0.0, 0.0, 0.0, seq}};
}

/// One tick through the watch at `t` with `sent` as the command.
void tickAt(OdometryWatch& w, double t, const Twist2& sent) {
  TickState st;
  st.t = t;
  const TickRecord rec{st, nullptr, sent, TelemetryRow{}};
  w.onTick(rec);
}

}  // namespace

TEST(OdometryWatchFeed, RecordedSamplesComeOnceEachUpToTheirTick) {
  auto feed = recordedOdometryFeed({row(0.0, 1.0, 1), row(0.05, 1.01, 2), row(0.1, 1.02, 3), row(0.3, 1.05, 4)});
  EXPECT_EQ(feed(0.0).size(), 1u);
  EXPECT_EQ(feed(0.0).size(), 0u);  // not again
  const auto two = feed(0.1000004);  // the tick of a %.6f stamp
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].seq, 3);
  EXPECT_DOUBLE_EQ(two[1].x, 1.02);
  EXPECT_EQ(feed(0.2).size(), 0u);
  EXPECT_EQ(feed(1.0).size(), 1u);
}

TEST(OdometryWatchFeed, TheDriversLatestSampleOnlyWhenNew) {
  robot_io::Odometry o;
  o.stamp = 1.0;
  auto driver = robot_io::makeCallbackDriver([](const Twist2&) {}, [&] { return std::optional<robot_io::Odometry>(o); },
                                             [] { return false; });
  auto feed = driverOdometryFeed(*driver);
  EXPECT_EQ(feed(1.0).size(), 1u);
  EXPECT_EQ(feed(1.1).size(), 0u);  // the same sample, read again
  o.stamp = 1.05;
  EXPECT_EQ(feed(1.2).size(), 1u);
}

TEST(OdometryWatch, AReplayedJumpIsTheSessionsFaultNamingIt) {
  std::vector<std::pair<double, std::array<double, 7>>> rows;
  for (int i = 0; i < 40; ++i) rows.push_back(row(0.05 * i, i < 20 ? 1.0 : 11.0, i));
  OdometryWatch w(robot_io::PlausibilityParams{}, recordedOdometryFeed(rows));
  for (int i = 0; i < 20; ++i) tickAt(w, 0.05 * i, {});
  EXPECT_FALSE(w.fault());
  for (int i = 20; i < 40 && !w.fault(); ++i) tickAt(w, 0.05 * i, {});
  ASSERT_TRUE(w.fault());
  EXPECT_NE(w.fault()->find("odometry jumped 10.000 m"), std::string::npos) << *w.fault();
}

TEST(OdometryWatch, FrozenOnlyWhileTheTicksCommandMotion) {
  std::vector<std::pair<double, std::array<double, 7>>> rows;
  for (int i = 0; i < 200; ++i) rows.push_back(row(0.05 * i, 1.0, i));  // never moves
  OdometryWatch held(robot_io::PlausibilityParams{}, recordedOdometryFeed(rows));
  for (int i = 0; i < 200; ++i) tickAt(held, 0.05 * i, {});
  EXPECT_FALSE(held.fault());
  OdometryWatch driven(robot_io::PlausibilityParams{}, recordedOdometryFeed(rows));
  for (int i = 0; i < 200 && !driven.fault(); ++i) tickAt(driven, 0.05 * i, {0.2, 0.0, 0.0});
  ASSERT_TRUE(driven.fault());
  EXPECT_NE(driven.fault()->find("odometry frozen"), std::string::npos) << *driven.fault();
}
