#pragma once
// A simulated Robotino (kinematic backend behind the real REST server on a
// loopback port) and helpers to drive it like a control loop would.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>

#include "kinematic_backend.hpp"
#include "robot_io/robotino_rest.hpp"
#include "sim/robotino_server.hpp"

namespace cp::test {

class RestFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    cp::sim::RobotinoServerParams sp;
    sp.command_timeout = 0.3;
    sp.slow_delay = 0.5;
    server_ = std::make_unique<cp::sim::RobotinoServer>(backend_, sp);
    server_->start();
  }
  void TearDown() override {
    server_->setFault(cp::sim::ServerFault::None);
    server_->stop();
  }

  cp::robot_io::RestParams restParams() const {
    cp::robot_io::RestParams p;
    p.url = server_->url();
    p.sid = "test-sid";
    p.resend_hz = 20;
    p.odometry_hz = 20;
    p.connect_timeout = 0.2;
    p.read_timeout = 0.2;
    return p;
  }


 public:
  /// Calls sendVelocity at `hz` for `seconds`, like a control loop; returns
  /// the longest time one call took (the loop must never be blocked).
  static double controlLoop(cp::robot_io::Driver& d, const cp::Twist2& cmd, double seconds,
                            double hz = 50.0) {
    double worst = 0.0;
    const double end = monotonicNow() + seconds;
    while (monotonicNow() < end) {
      const double t0 = monotonicNow();
      d.sendVelocity(cmd);
      worst = std::max(worst, monotonicNow() - t0);
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / hz));
    }
    return worst;
  }

 protected:
  KinematicBackend backend_;
  std::unique_ptr<cp::sim::RobotinoServer> server_;
};

}  // namespace cp::test
