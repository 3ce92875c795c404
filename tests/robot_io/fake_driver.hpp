#pragma once
// A Driver that records what it was told, for the safety layer and stop
// guard tests.
#include <atomic>
#include <mutex>
#include <vector>

#include "robot_io/driver.hpp"

namespace cp::test {

class RecordingDriver : public cp::robot_io::Driver {
 public:
  void sendVelocity(const cp::Twist2& v) override {
    std::lock_guard lock(mutex_);
    sent_.push_back(v);
  }
  void stop() override {
    std::lock_guard lock(mutex_);
    sent_.push_back({});
    ++stops_;
  }
  bool stopAndWait(double) override {
    stop();
    ++waited_stops_;
    return true;
  }
  std::optional<cp::robot_io::Odometry> odometry() override { return std::nullopt; }
  bool bumper() override { return bumper_; }
  cp::robot_io::ConnectionState state() const override {
    return cp::robot_io::ConnectionState::Connected;
  }
  std::string lastError() const override { return {}; }

  std::vector<cp::Twist2> sent() {
    std::lock_guard lock(mutex_);
    return sent_;
  }
  cp::Twist2 last() {
    std::lock_guard lock(mutex_);
    return sent_.empty() ? cp::Twist2{} : sent_.back();
  }
  int stops() const { return stops_; }
  int waitedStops() const { return waited_stops_; }
  std::atomic<bool> bumper_{false};

 private:
  std::mutex mutex_;
  std::vector<cp::Twist2> sent_;
  std::atomic<int> stops_{0}, waited_stops_{0};
};

}  // namespace cp::test
