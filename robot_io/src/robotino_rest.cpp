#include "robot_io/robotino_rest.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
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

/// Health of one channel (commands or polling): consecutive failures, and
/// (command channel) how long requests have gone unanswered.
struct ChannelHealth {
  bool attempted = false;
  bool succeeded_ever = false;
  int consecutive_failures = 0;
  /// Start of the oldest attempt not followed by a success; < 0 when the
  /// last attempt succeeded (or none was made).
  double unanswered_since = -1.0;
  /// Failed after link_timeout without success (the command channel).
  bool timed = false;
  bool timeout_reported = false;

  void attempt(double now) {
    attempted = true;
    if (unanswered_since < 0.0) unanswered_since = now;
  }
  bool timedOut(const RestParams& p, double now) const {
    return timed && unanswered_since >= 0.0 && now - unanswered_since >= p.link_timeout;
  }

  ConnectionState state(const RestParams& p, double now) const {
    if (!attempted) return ConnectionState::Disconnected;
    if (consecutive_failures >= p.failures_failed || timedOut(p, now))
      return ConnectionState::Failed;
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

/// Throws unless lo < v <= hi (lo_inclusive: lo <= v <= hi); NaN fails.
void requireWithin(double v, const char* name, double lo, double hi, bool lo_inclusive = false,
                   const char* why = "") {
  const bool ok = (lo_inclusive ? v >= lo : v > lo) && v <= hi;
  if (!ok) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "robot driver: %s must be within %s%g..%g (got %g)%s", name,
                  lo_inclusive ? "" : "(exclusive) ", lo, hi, v, why);
    throw InputError(msg);
  }
}

}  // namespace

void validate(const RestParams& p) {
  (void)parseRobotinoUrl(p.url);
  using B = RestBounds;
  requireWithin(p.resend_hz, "resend_hz", B::kMinResendHz, B::kMaxRateHz, true,
                "; the Robotino needs >= 10 Hz to keep moving");
  requireWithin(p.connect_timeout, "connect_timeout", 0.0, B::kMaxTimeout);
  requireWithin(p.read_timeout, "read_timeout", 0.0, B::kMaxTimeout);
  requireWithin(p.request_timeout, "request_timeout", 0.0, B::kMaxTimeout);
  requireWithin(p.link_timeout, "link_timeout", 0.0, B::kMaxTimeout);
  requireWithin(p.odometry_hz, "odometry_hz", 0.0, B::kMaxRateHz, true, " (0 = no polling)");
  requireWithin(p.stop_zero_duration, "stop_zero_duration", 0.0, B::kMaxTimeout);
  requireWithin(p.distance_sensor_range, "distance_sensor_range", 0.0, B::kMaxDistanceRange);
  requireWithin(p.power_hz, "power_hz", 0.0, B::kMaxRateHz, true, " (0 = never)");
  requireWithin(p.command_ttl, "command_ttl", 0.0, B::kMaxTimeout);
  requireWithin(p.backoff_initial, "backoff_initial", 0.0, B::kMaxTimeout);
  requireWithin(p.backoff_max, "backoff_max", 0.0, B::kMaxTimeout);
  if (p.backoff_initial > p.backoff_max)
    throw InputError("robot driver: backoff_initial (" + std::to_string(p.backoff_initial) +
                     ") must not exceed backoff_max (" + std::to_string(p.backoff_max) + ")");
  if (p.failures_degraded < 1 || p.failures_failed < p.failures_degraded ||
      p.failures_failed > B::kMaxFailures)
    throw InputError("robot driver: need 1 <= failures_degraded <= failures_failed <= " +
                     std::to_string(B::kMaxFailures) + " (got " +
                     std::to_string(p.failures_degraded) + ", " +
                     std::to_string(p.failures_failed) + ")");
}

struct RobotinoRestDriver::Impl {
  RestParams params;
  RobotinoUrl url;
  ClientParams client_params;
  ClientParams stop_client_params;  // a new connection per request

  mutable std::mutex mutex;
  std::condition_variable wake_sender;
  std::condition_variable wake_poller;
  std::condition_variable wake_stopper;
  std::condition_variable zero_delivered;
  bool shutting_down = false;

  // Command slot written by the control loop.
  cp::Twist2 command;
  double command_time = 0.0;   // monotonic time of the last sendVelocity()
  bool command_dirty = false;  // a new command waits to be sent
  bool stop_pending = false;   // a stop waits to be sent (bypasses backoff)
  double zeros_until = 0.0;    // keep sending zeros until this time
  long stop_seq = 0;           // stops asked for (stop())
  double stop_time = 0.0;      // when the latest stop was asked for

  // Sender bookkeeping.
  double next_send = 0.0;  // next periodic re-send
  double backoff = 0.0;    // current retry delay, 0 while healthy
  double retry_at = 0.0;   // no (non-stop) attempt before this time
  bool in_flight = false;  // the sender is inside a request
  double in_flight_since = 0.0;
  ChannelHealth send_health, poll_health;
  long zero_acks = 0;      // zeros delivered, by the sender or the stopper
  double sender_zero_ack_time = -1.0;  // when the sender last delivered a zero

  // Latest readings.
  std::optional<Odometry> odom;
  bool bumper = false;
  RangeScan ranges;
  std::optional<PowerState> power;
  std::string last_error;
  RestStats stats;

  std::thread sender, poller, stopper;

  explicit Impl(const RestParams& p) : params(p), url(parseRobotinoUrl(p.url)) {
    validate(p);
    client_params.connect_timeout = p.connect_timeout;
    client_params.read_timeout = p.read_timeout;
    client_params.write_timeout = p.read_timeout;
    client_params.request_timeout = p.request_timeout;
    client_params.sid = p.sid;
    stop_client_params = client_params;
    stop_client_params.keep_alive = false;
    send_health.timed = true;
  }

  void recordFailure(ChannelHealth& h, const std::string& error, double now) {
    const ConnectionState before = combinedState(now);
    h.attempted = true;
    ++h.consecutive_failures;
    last_error = error;
    const ConnectionState after = combinedState(now);
    if (after != before) spdlog::warn("robot {}: {} ({})", url.str(), toString(after), error);
    if (h.timedOut(params, now) && !h.timeout_reported) {
      h.timeout_reported = true;
      spdlog::warn("robot {}: no command delivered for {:.2f} s (link_timeout {:.2f} s): {}",
                   url.str(), now - h.unanswered_since, params.link_timeout, error);
    }
  }

  void recordSuccess(ChannelHealth& h, double now) {
    const ConnectionState before = combinedState(now);
    h.attempted = true;
    h.succeeded_ever = true;
    h.consecutive_failures = 0;
    h.unanswered_since = -1.0;
    h.timeout_reported = false;
    const ConnectionState after = combinedState(now);
    if (after != before && before != ConnectionState::Disconnected &&
        before != ConnectionState::Connecting)
      spdlog::info("robot {}: {}", url.str(), toString(after));
  }

  ConnectionState combinedState(double now) const {
    const ConnectionState a = send_health.state(params, now), b = poll_health.state(params, now);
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

  void noteZeroDelivered() {
    ++zero_acks;
    zero_delivered.notify_all();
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
      send_health.attempt(now);
      in_flight = true;
      in_flight_since = now;
      lock.unlock();
      std::string error;
      const bool ok = client.postOmnidrive(desired, error);
      lock.lock();
      in_flight = false;
      wake_stopper.notify_all();
      const double after = monotonicNow();
      if (ok) {
        recordSuccess(send_health, after);
        ++stats.commands_ok;
        backoff = 0.0;
        retry_at = 0.0;
        next_send = after + period;
        if (sending_zero) {
          ++stats.zeros_ok;
          sender_zero_ack_time = after;
          noteZeroDelivered();
        }
      } else {
        recordFailure(send_health, error, after);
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

  /// The sender is inside a request that began before the stop at `t` and
  /// has taken longer than a healthy round trip: the stop must not wait for it.
  static constexpr double kStuckAfter = 0.03;  // s; loopback round trips are ~0.2 ms

  /// Sends stops on a fresh connection while the sender is stuck in a
  /// request that began before the stop: zeros at resend_hz until that
  /// request ends (then the sender delivers the stop itself), a new
  /// non-zero command arrives, or stop_zero_duration has passed.
  void stopperLoop() {
    RobotinoClient client(url, stop_client_params);
    const double period = 1.0 / params.resend_hz;
    long handled = 0;
    std::unique_lock lock(mutex);
    while (!shutting_down) {
      wake_stopper.wait(lock, [&] { return shutting_down || stop_seq != handled; });
      if (shutting_down) break;
      handled = stop_seq;
      const double stop_at = stop_time;
      double next_try = 0.0;
      while (!shutting_down && stop_seq == handled) {
        const double now = monotonicNow();
        const bool sender_stuck = in_flight && in_flight_since < stop_at;
        if (!command.isZero() || now >= zeros_until || !sender_stuck ||
            sender_zero_ack_time >= stop_at)
          break;
        const double act_at = std::max(in_flight_since + kStuckAfter, next_try);
        if (now < act_at) {
          wake_stopper.wait_until(lock, at(act_at));
          continue;
        }
        lock.unlock();
        std::string error;
        const bool ok = client.postOmnidrive(cp::Twist2{}, error);
        lock.lock();
        if (ok) {
          ++stats.fresh_stops_ok;
          noteZeroDelivered();
        } else {
          ++stats.fresh_stops_failed;
          last_error = error;
        }
        next_try = monotonicNow() + period;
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
    double next_power = next;
    while (!shutting_down) {
      wake_poller.wait_until(lock, at(next), [&] { return shutting_down; });
      if (shutting_down) break;
      lock.unlock();
      std::string error;
      auto o = client.getOdometry(error);
      std::optional<bool> b;
      if (o && params.poll_bumper) b = client.getBumper(error);
      std::optional<std::vector<double>> d;
      double d_stamp = -1.0;
      if (o && (!params.poll_bumper || b) && params.poll_distance_sensors) {
        d = client.getDistances(error);
        d_stamp = monotonicNow();
      }
      lock.lock();
      const double now = monotonicNow();
      const bool ok = o && (!params.poll_bumper || b) && (!params.poll_distance_sensors || d);
      if (o) {
        odom = *o;
        ++stats.polls_ok;
      }
      if (b) bumper = *b;
      if (d) ranges = RangeScan{rangeReadingsOf(*d, params.distance_sensor_range), d_stamp};
      if (o && params.power_hz > 0.0 && now >= next_power) {
        next_power = now + 1.0 / params.power_hz;
        lock.unlock();
        std::string power_error;  // not the link's: a missing endpoint is no fault
        auto p = client.getPower(power_error);
        lock.lock();
        if (p) power = PowerState{p->voltage, p->current, p->battery_low, monotonicNow()};
      }
      if (ok) {
        recordSuccess(poll_health, now);
        poll_backoff = 0.0;
        next = std::max(next + period, now);
      } else {
        if (!o) ++stats.polls_failed;
        recordFailure(poll_health, error, now);
        poll_backoff = poll_backoff <= 0.0 ? params.backoff_initial
                                           : std::min(poll_backoff * 2.0, params.backoff_max);
        next = now + std::max(poll_backoff, period);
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
  impl_->stopper = std::thread([this] { impl_->stopperLoop(); });
}

RobotinoRestDriver::~RobotinoRestDriver() {
  stopAndWait(impl_->params.request_timeout + 0.05);
  {
    std::lock_guard lock(impl_->mutex);
    impl_->shutting_down = true;
  }
  impl_->wake_sender.notify_all();
  impl_->wake_poller.notify_all();
  impl_->wake_stopper.notify_all();
  impl_->zero_delivered.notify_all();
  for (std::thread* t : {&impl_->sender, &impl_->poller, &impl_->stopper})
    if (t->joinable()) t->join();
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
  impl_->wake_stopper.notify_all();  // a new command ends the stopper's zeros
}

void RobotinoRestDriver::stop() {
  const double now = monotonicNow();
  {
    std::lock_guard lock(impl_->mutex);
    impl_->command = cp::Twist2{};
    impl_->command_time = now;
    impl_->zeros_until = now + impl_->params.stop_zero_duration;
    impl_->stop_pending = true;
    impl_->stop_time = now;
    ++impl_->stop_seq;
  }
  impl_->wake_sender.notify_one();
  impl_->wake_stopper.notify_all();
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

RangeScan RobotinoRestDriver::rangeScan() {
  std::lock_guard lock(impl_->mutex);
  return impl_->ranges;
}

std::optional<PowerState> RobotinoRestDriver::power() {
  std::lock_guard lock(impl_->mutex);
  return impl_->power;
}

ConnectionState RobotinoRestDriver::state() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->combinedState(monotonicNow());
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
