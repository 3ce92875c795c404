// The room figure's tracks: a point per `spacing` of motion, a break (NaN)
// before each push's first point, and nothing from a stale estimate.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/tidy_tracks.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

void tick(TidyTrackRecorder& rec, TickState& s, const Vec2& robot, const Vec2& object) {
  s.robot = Pose2{robot.x(), robot.y(), 0.0};
  s.object = object;
  rec.onTick(TickRecord{s, nullptr, Twist2{}, TelemetryRow{}, nullptr});
}

}  // namespace

TEST(TidyTracks, APointPerSpacingOfMotionAndABreakBeforeTheNextPush) {
  std::vector<Vec2> robot, object;
  TickState s;
  s.robot_age = 0.0;
  s.object_age = 0.0;
  {
    TidyTrackRecorder push1(robot, object, 0.1);
    for (int k = 0; k <= 100; ++k) tick(push1, s, Vec2(0.03 * k, 0.0), Vec2(0.5 + 0.015 * k, 0.0));
  }
  // The robot moves 0.03 m a tick: the first point, then one every fourth
  // tick (0.12 m); the object 0.015 m a tick: one every seventh (0.105 m).
  EXPECT_EQ(robot.size(), 26u);
  EXPECT_EQ(object.size(), 15u);
  {
    TidyTrackRecorder push2(robot, object, 0.1);
    tick(push2, s, Vec2(3.0, 1.0), Vec2(3.5, 1.0));
  }
  ASSERT_EQ(robot.size(), 28u);
  EXPECT_TRUE(std::isnan(robot[26].x())) << "the drive between pushes is not drawn";
  EXPECT_DOUBLE_EQ(robot[27].x(), 3.0);
  EXPECT_TRUE(std::isnan(object[15].x()));
}

TEST(TidyTracks, AStaleOrUnknownEstimateAddsNothing) {
  std::vector<Vec2> robot, object;
  TickState s;
  s.robot_age = 0.0;
  s.object_age = 2.0;  // the object last seen 2 s ago
  TidyTrackRecorder rec(robot, object, 0.01);
  tick(rec, s, Vec2(1.0, 1.0), Vec2(2.0, 2.0));
  tick(rec, s, Vec2(std::nan(""), 1.0), Vec2(2.5, 2.0));
  EXPECT_EQ(robot.size(), 1u);
  EXPECT_TRUE(object.empty());
}
