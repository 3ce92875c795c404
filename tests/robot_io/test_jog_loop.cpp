// The jog's control loop (robot_io::runJogLoop) without a process or a
// network: a fake driver whose odometry is stamped on a simulated clock that
// advances only when the loop sleeps, so every count below is exact.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "robot_io/jog_loop.hpp"

using namespace cp;
using namespace cp::robot_io;

namespace {

/// Records every command; odometry stamped `odometry_age` s before the
/// clock's now (nullopt: no odometry); its link fails from `fail_at` on.
class FakeJogDriver : public Driver {
 public:
  explicit FakeJogDriver(const double& clock) : clock_(clock) {}
  void sendVelocity(const Twist2& v) override { sent.push_back({clock_, v}); }
  void stop() override { sent.push_back({clock_, Twist2{}}); }
  std::optional<Odometry> odometry() override {
    if (!odometry_age) return std::nullopt;
    Odometry o;
    o.stamp = clock_ - *odometry_age;
    return o;
  }
  bool bumper() override { return false; }
  ConnectionState state() const override {
    return clock_ >= fail_at ? ConnectionState::Failed : ConnectionState::Connected;
  }
  std::string lastError() const override { return "fake"; }

  struct Sent {
    double t;
    Twist2 v;
  };
  std::vector<Sent> sent;
  std::optional<double> odometry_age = 0.02;
  double fail_at = 1e9;

 private:
  const double& clock_;
};

struct Rig {
  double clock = 100.0;
  FakeJogDriver driver{clock};
  SafetyParams safety_params;
  std::optional<double> stop_at;        ///< stop_requested() from this time on
  std::optional<double> supervisor_at;  ///< supervisor lost from this time on
  JogLoopHooks hooks() {
    JogLoopHooks h;
    h.now = [this] { return clock; };
    h.sleep_until = [this](double until) { clock = std::max(clock, until); };
    h.stop_requested = [this] { return stop_at && clock >= *stop_at; };
    h.supervisor_lost = [this]() -> std::optional<std::string> {
      if (supervisor_at && clock >= *supervisor_at) return std::string("supervisor lost: no heartbeat");
      return std::nullopt;
    };
    return h;
  }
  JogOutcome jog(double duration, const Twist2& cmd = {0.1, 0.0, 0.0}) {
    SafetyLayer safety(driver, safety_params);
    const JogOutcome o = runJogLoop(driver, safety, {cmd, duration, 50.0}, hooks());
    EXPECT_TRUE(safety.stopped()) << "the loop returned without a latched stop";
    return o;
  }
  /// Commands sent with a non-zero velocity.
  int moving() const {
    int n = 0;
    for (const auto& s : driver.sent) n += (std::abs(s.v.vx) + std::abs(s.v.vy) + std::abs(s.v.wz)) > 0.0;
    return n;
  }
  bool lastIsZero() const {
    return !driver.sent.empty() && driver.sent.back().v.vx == 0.0 && driver.sent.back().v.vy == 0.0 &&
           driver.sent.back().v.wz == 0.0;
  }
};

}  // namespace

TEST(JogLoop, DrivesForTheDurationAtTheRateThenZeros) {
  Rig rig;
  const JogOutcome o = rig.jog(1.0);
  EXPECT_EQ(o.end, JogEnd::Finished);
  EXPECT_EQ(o.reason, "jog finished");
  EXPECT_NEAR(rig.clock, 101.0, 0.021) << "50 Hz for 1 s on the simulated clock";
  EXPECT_GE(rig.moving(), 45) << "about 50 commands at 50 Hz (the first ramp up from zero)";
  EXPECT_LE(static_cast<int>(rig.driver.sent.size()), 55);
  EXPECT_TRUE(rig.lastIsZero()) << "the robot was left moving";
}

TEST(JogLoop, AStopRequestEndsItAtOnceWithZeros) {
  Rig rig;
  rig.stop_at = 100.3;
  const JogOutcome o = rig.jog(5.0);
  EXPECT_EQ(o.end, JogEnd::Interrupted);
  EXPECT_LT(rig.clock, 100.35) << "the jog went on after the stop request";
  EXPECT_TRUE(rig.lastIsZero());
}

TEST(JogLoop, StaleOdometrySendsNoMotion) {
  Rig rig;
  rig.driver.odometry_age = 1.0;  // beyond state_timeout (0.3 s)
  const JogOutcome o = rig.jog(0.5);
  EXPECT_EQ(o.end, JogEnd::Finished);
  EXPECT_EQ(rig.moving(), 0) << "a command on a stale state moved the robot";
  Rig none;
  none.driver.odometry_age.reset();  // no odometry at all
  none.jog(0.5);
  EXPECT_EQ(none.moving(), 0);
}

TEST(JogLoop, AFailedLinkEndsItAsAConnectionFault) {
  Rig rig;
  rig.driver.fail_at = 100.2;
  const JogOutcome o = rig.jog(5.0);
  EXPECT_EQ(o.end, JogEnd::ConnectionFailed);
  EXPECT_EQ(o.reason, "connection failed");
  EXPECT_LT(rig.clock, 100.25);
  EXPECT_TRUE(rig.lastIsZero());
}

TEST(JogLoop, ALostSupervisorEndsItNamingWhy) {
  Rig rig;
  rig.supervisor_at = 100.4;
  const JogOutcome o = rig.jog(5.0);
  EXPECT_EQ(o.end, JogEnd::SupervisorLost);
  EXPECT_EQ(o.reason, "supervisor lost: no heartbeat");
  EXPECT_LT(rig.clock, 100.45);
  EXPECT_TRUE(rig.lastIsZero());
}
