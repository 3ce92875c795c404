#include "robot_io/robotino_rest.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "robot_io/robotino_client.hpp"

namespace cp::robot_io {

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point at(double monotonic_seconds) {
  return Clock::time_point(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(monotonic_seconds)));
}

/// Health of one channel (commands or polling), counted in consecutive failures.
struct ChannelHealth {
  bool attempted = false;
  bool succeeded_ever = false;
  int consecutive_failures = 0;

  ConnectionState state(const RestParams& p) const {
    if (!attempted) return ConnectionState::Disconnected;
    if (consecutive_failures >= p.failures_failed) return ConnectionState::Failed;
    if (consecutive_failures >= p.failures_degraded) return ConnectionState::Degraded;
    return succeeded_ever ? ConnectionState::Connected : ConnectionState::Connecting;
  }
};

int severity(ConnectionState s) {
  switch (s) {
    case ConnectionState::Disconnected: return 0;
    case ConnectionState::Connected: return 1;
    case ConnectionState::Connecting: return 2;
    case ConnectionState::Degraded: return 3;
    case ConnectionState::Failed: return 4;
  }
  return 4;
}

void requirePositiveParam(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string("robot driver: ") + name + " must be > 0 (got " +
                     std::to_string(v) + ")");
}

}  // namespace

void validate(const RestParams& p) {
  (void)parseRobotinoUrl(p.url);
  if (!(p.resend_hz >= 1.0) || !std::isfinite(p.resend_hz))
    throw InputError("robot driver: resend_hz must be >= 1 (got " + std::to_string(p.resend_hz) +
                     "); the Robotino needs >= 10 Hz to keep moving");
  requirePositiveParam(p.connect_timeout, "connect_timeout");
  requirePositiveParam(p.read_timeout, "read_timeout");
  if (!(p.odometry_hz >= 0.0) || !std::isfinite(p.odometry_hz))
    throw InputError("robot driver: odometry_hz must be >= 0 (got " +
                     std::to_string(p.odometry_hz) + ")");
  requirePositiveParam(p.stop_zero_duration, "stop_zero_duration");
  requirePositiveParam(p.command_ttl, "command_ttl");
  requirePositiveParam(p.backoff_initial, "backoff_initial");
  requirePositiveParam(p.backoff_max, "backoff_max");
  if (p.failures_degraded < 1 || p.failures_failed < p.failures_degraded)
    throw InputError("robot driver: need 1 <= failures_degraded <= failures_failed (got " +
                     std::to_string(p.failures_degraded) + ", " +
                     std::to_string(p.failures_failed) + ")");
}

struct RobotinoRestDriver::Impl {
  RestParams params;
  RobotinoUrl url;
  ClientParams client_params;

  mutable std::mutex mutex;
  std::condition_variable wake_sender;
  std::condition_variable wake_poller;
  std::condition_variable zero_delivered;
  bool shutting_down = false;

  // Command slot written by the control loop.
  cp::Twist2 command;
  double command_time = 0.0;   // monotonic time of the last sendVelocity()
  bool command_dirty = false;  // a new command waits to be sent
  bool stop_pending = false;   // a stop waits to be sent (bypasses backoff)
  double zeros_until = 0.0;    // keep sending zeros until this time

  // Sender bookkeeping.
  double next_send = 0.0;  // next periodic re-send
  double backoff = 0.0;    // current retry delay, 0 while healthy
  double retry_at = 0.0;   // no (non-stop) attempt before this time
  ChannelHealth send_health, poll_health;
  long zero_acks = 0;

  // Latest readings.
  std::optional<Odometry> odom;
  bool bumper = false;
  std::string last_error;
  RestStats stats;

  std::thread sender, poller;

  explicit Impl(const RestParams& p) : params(p), url(parseRobotinoUrl(p.url)) {
    validate(p);
    client_params.connect_timeout = p.connect_timeout;
    client_params.read_timeout = p.read_timeout;
    client_params.write_timeout = p.read_timeout;
    client_params.sid = p.sid;
  }

  void recordFailure(ChannelHealth& h, const std::string& error) {
    const ConnectionState before = combinedState();
    h.attempted = true;
    ++h.consecutive_failures;
    last_error = error;
    const ConnectionState after = combinedState();
    if (after != before) spdlog::warn("robot {}: {} ({})", url.str(), toString(after), error);
  }

  void recordSuccess(ChannelHealth& h) {
    const ConnectionState before = combinedState();
    h.attempted = true;
    h.succeeded_ever = true;
    h.consecutive_failures = 0;
    const ConnectionState after = combinedState();
    if (after != before && before != ConnectionState::Disconnected &&
        before != ConnectionState::Connecting)
      spdlog::info("robot {}: {}", url.str(), toString(after));
  }

  ConnectionState combinedState() const {
    const ConnectionState a = send_health.state(params), b = poll_health.state(params);
    if (a == ConnectionState::Disconnected) return b;
    if (b == ConnectionState::Disconnected) return a;
    return severity(a) >= severity(b) ? a : b;
  }

  /// What the robot should be doing now (under the lock).
  cp::Twist2 desiredCommand(double now) {
    if (!command.isZero() && now - command_time > params.command_ttl) {
      spdlog::warn("robot driver: no command for {:.2f} s, sending zeros", now - command_time);
      command = cp::Twist2{};
      zeros_until = now + params.stop_zero_duration;
    }
    return command;
  }

  void senderLoop() {
    RobotinoClient client(url, client_params);
    std::unique_lock lock(mutex);
    const double period = 1.0 / params.resend_hz;
    while (!shutting_down) {
      const double now = monotonicNow();
      const cp::Twist2 desired = desiredCommand(now);
      const bool active = !desired.isZero() || now < zeros_until;
      const double periodic_at = std::max(next_send, retry_at);
      // A stop never waits for the backoff; a new command waits for it, so a
      // fast control loop cannot hammer a failing robot.
      const bool due = stop_pending || (command_dirty && now >= retry_at) ||
                       (active && now >= periodic_at);
      if (!due) {
        if (active)
          wake_sender.wait_until(lock, at(periodic_at));
        else if (command_dirty)
          wake_sender.wait_until(lock, at(retry_at));
        else
          wake_sender.wait(lock);
        continue;
      }
      const bool sending_zero = desired.isZero();
      command_dirty = false;
      stop_pending = false;
      lock.unlock();
      std::string error;
      const bool ok = client.postOmnidrive(desired, error);
      lock.lock();
      const double after = monotonicNow();
      if (ok) {
        recordSuccess(send_health);
        ++stats.commands_ok;
        backoff = 0.0;
        retry_at = 0.0;
        next_send = after + period;
        if (sending_zero) {
          ++stats.zeros_ok;
          ++zero_acks;
          zero_delivered.notify_all();
        }
      } else {
        recordFailure(send_health, error);
        ++stats.commands_failed;
        backoff = backoff <= 0.0 ? params.backoff_initial
                                 : std::min(backoff * 2.0, params.backoff_max);
        retry_at = after + backoff;
        next_send = retry_at;
        // An undelivered stop is retried until it gets through.
        if (sending_zero) zeros_until = std::max(zeros_until, after + params.stop_zero_duration);
      }
    }
  }

  void pollerLoop() {
    if (params.odometry_hz <= 0.0) return;
    RobotinoClient client(url, client_params);
    const double period = 1.0 / params.odometry_hz;
    double poll_backoff = 0.0;
    std::unique_lock lock(mutex);
    double next = monotonicNow();
    while (!shutting_down) {
      wake_poller.wait_until(lock, at(next), [&] { return shutting_down; });
      if (shutting_down) break;
      lock.unlock();
      std::string error;
      auto o = client.getOdometry(error);
      std::optional<bool> b;
      if (o && params.poll_bumper) b = client.getBumper(error);
      lock.lock();
      const bool ok = o && (!params.poll_bumper || b);
      if (o) {
        odom = *o;
        ++stats.polls_ok;
      }
      if (b) bumper = *b;
      if (ok) {
        recordSuccess(poll_health);
        poll_backoff = 0.0;
        next = std::max(next + period, monotonicNow());
      } else {
        if (!o) ++stats.polls_failed;
        recordFailure(poll_health, error);
        poll_backoff = poll_backoff <= 0.0 ? params.backoff_initial
                                           : std::min(poll_backoff * 2.0, params.backoff_max);
        next = monotonicNow() + std::max(poll_backoff, period);
      }
    }
  }
};

RobotinoRestDriver::RobotinoRestDriver(const RestParams& params)
    : impl_(std::make_unique<Impl>(params)) {
  // Start with zeros: whatever moved the robot before us, it stops now.
  impl_->zeros_until = monotonicNow() + params.stop_zero_duration;
  impl_->stop_pending = true;
  impl_->sender = std::thread([this] { impl_->senderLoop(); });
  impl_->poller = std::thread([this] { impl_->pollerLoop(); });
}

RobotinoRestDriver::~RobotinoRestDriver() {
  stopAndWait(impl_->params.connect_timeout + impl_->params.read_timeout + 0.05);
  {
    std::lock_guard lock(impl_->mutex);
    impl_->shutting_down = true;
  }
  impl_->wake_sender.notify_all();
  impl_->wake_poller.notify_all();
  impl_->zero_delivered.notify_all();
  if (impl_->sender.joinable()) impl_->sender.join();
  if (impl_->poller.joinable()) impl_->poller.join();
}

void RobotinoRestDriver::sendVelocity(const cp::Twist2& v) {
  const double now = monotonicNow();
  {
    std::lock_guard lock(impl_->mutex);
    const cp::Twist2 safe = isFinite(v) ? v : cp::Twist2{};
    const bool changed =
        safe.vx != impl_->command.vx || safe.vy != impl_->command.vy || safe.wz != impl_->command.wz;
    if (safe.isZero() && !impl_->command.isZero())
      impl_->zeros_until = now + impl_->params.stop_zero_duration;
    impl_->command = safe;
    impl_->command_time = now;
    if (!changed) return;  // the sender re-sends at resend_hz anyway
    impl_->command_dirty = true;
  }
  impl_->wake_sender.notify_one();
}

void RobotinoRestDriver::stop() {
  const double now = monotonicNow();
  {
    std::lock_guard lock(impl_->mutex);
    impl_->command = cp::Twist2{};
    impl_->command_time = now;
    impl_->zeros_until = now + impl_->params.stop_zero_duration;
    impl_->stop_pending = true;
  }
  impl_->wake_sender.notify_one();
}

bool RobotinoRestDriver::stopAndWait(double timeout_s) {
  long target;
  {
    std::lock_guard lock(impl_->mutex);
    target = impl_->zero_acks + 1;
  }
  stop();
  std::unique_lock lock(impl_->mutex);
  return impl_->zero_delivered.wait_for(
      lock, std::chrono::duration<double>(std::max(0.0, timeout_s)),
      [&] { return impl_->zero_acks >= target || impl_->shutting_down; }) &&
         impl_->zero_acks >= target;
}

std::optional<Odometry> RobotinoRestDriver::odometry() {
  std::lock_guard lock(impl_->mutex);
  return impl_->odom;
}

bool RobotinoRestDriver::bumper() {
  std::lock_guard lock(impl_->mutex);
  return impl_->bumper;
}

ConnectionState RobotinoRestDriver::state() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->combinedState();
}

std::string RobotinoRestDriver::lastError() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->last_error;
}

RestStats RobotinoRestDriver::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

bool RobotinoRestDriver::waitConnected(double timeout_s) {
  const double deadline = monotonicNow() + timeout_s;
  while (monotonicNow() < deadline) {
    const ConnectionState s = state();
    if (s == ConnectionState::Connected) return true;
    if (s == ConnectionState::Failed) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return state() == ConnectionState::Connected;
}

std::unique_ptr<Driver> makeRobotinoRest(const RestParams& params) {
  return std::make_unique<RobotinoRestDriver>(params);
}

}  // namespace cp::robot_io
