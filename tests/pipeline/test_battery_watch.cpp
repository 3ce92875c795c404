// The battery watch: the operator is told once when the robot says its
// battery is low, and not at all while it is not.
#include <gtest/gtest.h>

#include "pipeline/battery_watch.hpp"

namespace cp::pipeline {
namespace {

class BatteryDriver : public robot_io::Driver {
 public:
  std::optional<robot_io::PowerState> reading;
  int reads = 0;
  void sendVelocity(const Twist2&) override {}
  void stop() override {}
  std::optional<robot_io::Odometry> odometry() override { return std::nullopt; }
  bool bumper() override { return false; }
  std::optional<robot_io::PowerState> power() override {
    ++reads;
    return reading;
  }
  robot_io::ConnectionState state() const override { return robot_io::ConnectionState::Connected; }
  std::string lastError() const override { return {}; }
};

TEST(BatteryWarning, OnlyALowBatteryWarnsAndTheWarningGivesTheVoltage) {
  EXPECT_FALSE(batteryWarning(std::nullopt));
  EXPECT_FALSE(batteryWarning(robot_io::PowerState{24.1, 1.0, false, 0.0}));
  const auto w = batteryWarning(robot_io::PowerState{21.4, 1.0, true, 0.0});
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("21.4 V"), std::string::npos) << *w;
}

TEST(BatteryWatch, WarnsOnceWhenTheBatteryTurnsLowDuringThePush) {
  BatteryDriver driver;
  BatteryWatch watch(driver);
  const TickState st;
  const TickRecord tick{st, nullptr, {}, {}};
  driver.reading = robot_io::PowerState{23.0, 1.0, false, 0.0};
  for (int i = 0; i < 3; ++i) watch.onTick(tick);
  EXPECT_FALSE(watch.warned());
  driver.reading->battery_low = true;
  watch.onTick(tick);
  ASSERT_TRUE(watch.warned());
  const int reads = driver.reads;
  watch.onTick(tick);
  EXPECT_EQ(driver.reads, reads) << "once warned, the watch asks no more";
}

}  // namespace
}  // namespace cp::pipeline
