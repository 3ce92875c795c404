#pragma once
// A tiny simulated robot for the driver tests: it integrates the commanded
// robot-frame velocity exactly (no dynamics), so that "the robot moved as
// commanded" can be checked against the command history. Thread-safe.
#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <vector>

#include "core/clock.hpp"
#include "sim/robotino_server.hpp"

namespace cp::test {

class KinematicBackend : public cp::sim::RobotBackend {
 public:
  void setVelocity(const cp::Twist2& v) override {
    std::lock_guard lock(mutex_);
    integrate(monotonicNow());
    cmd_ = v;
    ++set_calls_;
  }
  std::array<double, 7> odometry() override {
    std::lock_guard lock(mutex_);
    integrate(monotonicNow());
    return {x_, y_, phi_, cmd_.vx, cmd_.vy, cmd_.wz, static_cast<double>(++seq_)};
  }
  bool bumper() override {
    std::lock_guard lock(mutex_);
    return bumper_;
  }
  std::vector<double> distances() override { return std::vector<double>(9, 0.41); }
  std::vector<unsigned char> cameraJpeg() override { return jpeg_; }
  std::vector<unsigned char> overheadJpeg() override { return jpeg_; }

  void setBumper(bool b) {
    std::lock_guard lock(mutex_);
    bumper_ = b;
  }
  void setJpeg(std::vector<unsigned char> j) { jpeg_ = std::move(j); }
  cp::Twist2 command() {
    std::lock_guard lock(mutex_);
    return cmd_;
  }
  /// Travelled distance (odometry x, y) since construction.
  std::array<double, 3> pose() {
    std::lock_guard lock(mutex_);
    integrate(monotonicNow());
    return {x_, y_, phi_};
  }

 private:
  void integrate(double now) {
    if (last_ < 0.0) last_ = now;
    const double dt = now - last_;
    last_ = now;
    const double c = std::cos(phi_), s = std::sin(phi_);
    x_ += (c * cmd_.vx - s * cmd_.vy) * dt;
    y_ += (s * cmd_.vx + c * cmd_.vy) * dt;
    phi_ += cmd_.wz * dt;
  }
  std::mutex mutex_;
  cp::Twist2 cmd_;
  double x_ = 0, y_ = 0, phi_ = 0, last_ = -1.0;
  long seq_ = 0;
  long set_calls_ = 0;
  bool bumper_ = false;
  std::vector<unsigned char> jpeg_;
};

/// Waits up to timeout_s for pred() to hold, polling every 5 ms.
template <typename Pred>
bool eventually(Pred pred, double timeout_s) {
  const double deadline = monotonicNow() + timeout_s;
  while (monotonicNow() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

}  // namespace cp::test
