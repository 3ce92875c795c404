#include "request_deadline.hpp"

#include <algorithm>
#include <chrono>

#include "core/clock.hpp"

namespace cp::robot_io {

namespace {

std::chrono::steady_clock::time_point at(double monotonic_seconds) {
  using namespace std::chrono;
  return steady_clock::time_point(
      duration_cast<steady_clock::duration>(duration<double>(monotonic_seconds)));
}

// How often an expired request is aborted again until it has ended.
constexpr double kReabortPeriod = 0.005;

}  // namespace

RequestDeadline::RequestDeadline(std::function<void()> abort, std::function<bool()> overrun, double poll_period)
    : abort_(std::move(abort)), overrun_(std::move(overrun)), poll_period_(poll_period) {
  thread_ = std::thread([this] { loop(); });
}

RequestDeadline::~RequestDeadline() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void RequestDeadline::arm(double deadline) {
  {
    std::lock_guard lock(mutex_);
    armed_ = true;
    fired_ = false;
    overran_ = false;
    ++seq_;
    deadline_ = deadline;
  }
  wake_.notify_all();
}

bool RequestDeadline::disarm() {
  std::unique_lock lock(mutex_);
  armed_ = false;
  wake_.wait(lock, [&] { return !aborting_; });
  return fired_;
}

void RequestDeadline::loop() {
  std::unique_lock lock(mutex_);
  while (!quit_) {
    if (!armed_) {
      wake_.wait(lock, [&] { return quit_ || armed_; });
      continue;
    }
    const double now = monotonicNow();
    if (now < deadline_ && !fired_) {
      if (!overrun_) {
        wake_.wait_until(lock, at(deadline_));
        continue;
      }
      // Unlocked: overrun() asks the kernel about the socket.
      const unsigned long asked = seq_;
      lock.unlock();
      const bool too_large = overrun_();
      lock.lock();
      if (!too_large || !armed_ || seq_ != asked) {
        if (armed_) wake_.wait_until(lock, at(std::min(deadline_, monotonicNow() + poll_period_)));
        continue;
      }
      overran_ = true;
    }
    fired_ = true;
    aborting_ = true;
    // Unlocked: abort() may block briefly (httplib's stop() waits for a
    // connect in progress) and must not hold up arm().
    lock.unlock();
    abort_();
    lock.lock();
    aborting_ = false;
    wake_.notify_all();
    if (armed_) wake_.wait_until(lock, at(monotonicNow() + kReabortPeriod));
  }
}

}  // namespace cp::robot_io
