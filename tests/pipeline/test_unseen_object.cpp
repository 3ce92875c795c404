// The live room's rule for an object a look did not see: beside the robot
// (its body may hide the tag from the overhead camera) it is kept where it
// was last seen, with a warning; anywhere else its loss is a runtime fault
// naming it. Pure geometry: no camera, no process, no clock.
#include <gtest/gtest.h>

#include "pipeline/unseen_object.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

constexpr double kRobot = 0.23;
// The cushion of the three-object room, delivered at its goal (1.2, 0.9).
const UnseenObject kCushion{"cushion", 3, 0.15, Vec2(1.2, 0.9)};

}  // namespace

TEST(UnseenObject, BesideTheRobotItIsKeptWithAWarning) {
  // The push left the robot behind the cushion it delivered, 0.40 m from
  // its centre (5 cm past touching): its body hides the tag.
  const UnseenVerdict v = judgeUnseen(kCushion, Vec2(0.8, 0.9), kRobot, "http://127.0.0.1:8080/camera", 3.0, 42.0);
  EXPECT_TRUE(v.kept);
  EXPECT_NEAR(v.apart, 0.40, 1e-9);
  EXPECT_NE(v.message.find("'cushion' unseen beside the robot"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("kept where it was last seen"), std::string::npos) << v.message;
}

TEST(UnseenObject, FarFromTheRobotItIsARuntimeFaultNamingIt) {
  // The robot 2 m away: nothing hides the tag, so the object is lost.
  const UnseenVerdict v = judgeUnseen(kCushion, Vec2(3.2, 0.9), kRobot, "http://127.0.0.1:8080/camera", 3.0, 42.0);
  EXPECT_FALSE(v.kept);
  EXPECT_NE(v.message.find("object 'cushion' (tag 3) not seen by the overhead camera"), std::string::npos)
      << v.message;
  EXPECT_NE(v.message.find("127.0.0.1:8080/camera"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("for 3.0 s at t=42.0 s"), std::string::npos) << v.message;
}

TEST(UnseenObject, TheCushionIsTenCentimetresPastTouching) {
  // Touching: 0.23 + 0.15 = 0.38 m apart; kept up to 0.48 m, lost beyond.
  EXPECT_TRUE(judgeUnseen(kCushion, Vec2(1.2, 0.9 + 0.47), kRobot, "cam", 3.0, 0.0).kept);
  EXPECT_FALSE(judgeUnseen(kCushion, Vec2(1.2, 0.9 + 0.49), kRobot, "cam", 3.0, 0.0).kept);
}
