#include "robot_io/sim_driver.hpp"

#include <mutex>

#include "core/clock.hpp"

namespace cp::robot_io {

namespace {

class CallbackDriver : public Driver {
 public:
  CallbackDriver(std::function<void(const cp::Twist2&)> send,
                 std::function<std::optional<Odometry>()> odom, std::function<bool()> bumper,
                 std::function<RangeScan()> ranges)
      : send_(std::move(send)), odom_(std::move(odom)), bumper_(std::move(bumper)), ranges_(std::move(ranges)) {}

  ~CallbackDriver() override { stop(); }

  void sendVelocity(const cp::Twist2& v) override {
    // Serialised so that a StopGuard on another thread cannot interleave.
    std::lock_guard lock(mutex_);
    if (send_) send_(isFinite(v) ? v : cp::Twist2{});
  }
  void stop() override { sendVelocity(cp::Twist2{}); }
  std::optional<Odometry> odometry() override {
    if (!odom_) return std::nullopt;
    auto o = odom_();
    if (o && o->stamp < 0.0) o->stamp = monotonicNow();
    return o;
  }
  bool bumper() override { return bumper_ ? bumper_() : false; }
  RangeScan rangeScan() override {
    if (!ranges_) return {};
    RangeScan s = ranges_();
    if (s.stamp < 0.0 && !s.readings.empty()) s.stamp = monotonicNow();
    return s;
  }
  ConnectionState state() const override { return ConnectionState::Connected; }
  std::string lastError() const override { return {}; }

 private:
  std::mutex mutex_;
  std::function<void(const cp::Twist2&)> send_;
  std::function<std::optional<Odometry>()> odom_;
  std::function<bool()> bumper_;
  std::function<RangeScan()> ranges_;
};

}  // namespace

std::unique_ptr<Driver> makeCallbackDriver(std::function<void(const cp::Twist2&)> send,
                                           std::function<std::optional<Odometry>()> odom,
                                           std::function<bool()> bumper,
                                           std::function<RangeScan()> ranges) {
  return std::make_unique<CallbackDriver>(std::move(send), std::move(odom), std::move(bumper), std::move(ranges));
}

}  // namespace cp::robot_io
