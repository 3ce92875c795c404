#pragma once
// What the robot_io benchmarks share: a simulated Robotino on loopback
// whose backend remembers the last command and wakes a waiter on each new
// one, and the percentiles of per-iteration samples.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "sim/robotino_server.hpp"

namespace cp::bench {

class SignallingBackend : public cp::sim::RobotBackend {
 public:
  void setVelocity(const cp::Twist2& v) override {
    {
      std::lock_guard lock(m_);
      last_ = v;
      ++count_;
    }
    cv_.notify_all();
  }
  std::array<double, 7> odometry() override { return {0, 0, 0, 0, 0, 0, 1}; }
  bool bumper() override { return false; }
  std::vector<double> distances() override { return std::vector<double>(9, 0.3); }
  std::vector<unsigned char> cameraJpeg() override { return {}; }
  /// A minimal JPEG (start and end markers): enough for /overhead.mjpg to stream.
  std::vector<unsigned char> overheadJpeg() override {
    return std::vector<unsigned char>{0xFF, 0xD8, 0xFF, 0xE0, 0, 0, 0, 0, 0xFF, 0xD9};
  }

  long count() {
    std::lock_guard lock(m_);
    return count_;
  }
  /// Waits until a zero command arrives after the `after`-th command.
  bool waitZeroAfter(long after, double timeout_s) {
    std::unique_lock lock(m_);
    return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                        [&] { return count_ > after && last_.isZero(); });
  }
  /// Waits until a command with this vx arrived (the wire carries 6
  /// significant digits); false after a second without it.
  bool waitFor(double vx) {
    std::unique_lock lock(m_);
    return cv_.wait_for(lock, std::chrono::seconds(1), [&] { return std::abs(last_.vx - vx) < 1e-9; });
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  cp::Twist2 last_;
  long count_ = 0;
};

/// The simulated Robotino server on loopback, started, with that backend.
struct BenchServer {
  explicit BenchServer(const cp::sim::RobotinoServerParams& params = {}) : server(backend, params) { server.start(); }
  SignallingBackend backend;  // before `server`, which holds a reference to it
  cp::sim::RobotinoServer server;
};

struct Percentiles {
  double p50 = 0, p99 = 0, max = 0;
};

/// Sorts `samples`; zeros when there are none.
inline Percentiles percentiles(std::vector<double>& samples) {
  if (samples.empty()) return {};
  std::sort(samples.begin(), samples.end());
  return {samples[samples.size() / 2], samples[std::min(samples.size() - 1, samples.size() * 99 / 100)],
          samples.back()};
}

}  // namespace cp::bench
