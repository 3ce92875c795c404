#include "robot_io/safety_layer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"

namespace cp::robot_io {

const char* toString(SafetyVerdict v) {
  switch (v) {
    case SafetyVerdict::Passed: return "passed";
    case SafetyVerdict::Limited: return "limited";
    case SafetyVerdict::Stopped: return "stopped";
    case SafetyVerdict::StaleCommand: return "stale command";
    case SafetyVerdict::StaleState: return "stale state";
    case SafetyVerdict::Bumper: return "bumper";
    case SafetyVerdict::NotFinite: return "not finite";
    case SafetyVerdict::Halted: return "halted";
  }
  return "unknown";
}

namespace {

void requireLimit(double v, const char* name, double cap, const char* unit) {
  if (!(v > 0.0 && v <= cap)) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "safety: %s must be > 0 and at most %g %s (got %g)", name, cap,
                  unit, v);
    throw InputError(msg);
  }
}

}  // namespace

void validate(const SafetyParams& p) {
  using B = SafetyBounds;
  requireLimit(p.max_speed, "max_speed", B::kMaxSpeed, "m/s (the Robotino's top speed)");
  requireLimit(p.max_angular_speed, "max_angular_speed", B::kMaxAngularSpeed,
               "rad/s (the Robotino's top yaw rate)");
  requireLimit(p.max_linear_accel, "max_linear_accel", B::kMaxLinearAccel, "m/s^2");
  requireLimit(p.max_angular_accel, "max_angular_accel", B::kMaxAngularAccel, "rad/s^2");
  requireLimit(p.command_timeout, "command_timeout", B::kMaxTimeout, "s");
  requireLimit(p.state_timeout, "state_timeout", B::kMaxTimeout, "s");
}

SafetyLayer::SafetyLayer(Driver& driver, const SafetyParams& params)
    : driver_(driver), params_(params) {
  validate(params);
}

SafetyLayer::~SafetyLayer() { driver_.stop(); }

cp::Twist2 SafetyLayer::sendZero(double now, SafetyVerdict why) {
  last_sent_ = cp::Twist2{};
  last_apply_ = now;
  verdict_ = why;
  driver_.sendVelocity(last_sent_);
  return last_sent_;
}

void SafetyLayer::latch(const std::string& reason, bool expected) {
  if (!stopped_) {
    if (expected)
      spdlog::info("safety stop: {}", reason);
    else
      spdlog::warn("safety stop: {}", reason);
  }
  stopped_ = true;
  if (reason_.empty()) reason_ = reason;  // the first reason is the cause
}

cp::Twist2 SafetyLayer::halt(double now) {
  std::lock_guard lock(mutex_);
  return sendZero(now, stopped_ ? SafetyVerdict::Stopped : SafetyVerdict::Halted);
}

cp::Twist2 SafetyLayer::apply(const cp::Twist2& cmd, double now, double state_age) {
  return apply(cmd, now, now, state_age);
}

cp::Twist2 SafetyLayer::apply(const cp::Twist2& cmd, double cmd_stamp, double now,
                              double state_age) {
  std::lock_guard lock(mutex_);
  if (stopped_) return sendZero(now, SafetyVerdict::Stopped);
  if (!isFinite(cmd)) return sendZero(now, SafetyVerdict::NotFinite);
  if (!(now - cmd_stamp <= params_.command_timeout))
    return sendZero(now, SafetyVerdict::StaleCommand);
  if (!(state_age >= 0.0 && state_age <= params_.state_timeout))
    return sendZero(now, SafetyVerdict::StaleState);
  if (params_.stop_on_bumper && driver_.bumper()) {
    if (params_.bumper_latches) latch("bumper", false);
    return sendZero(now, SafetyVerdict::Bumper);
  }

  bool limited = false;
  cp::Twist2 out = cmd;
  const double speed = std::hypot(out.vx, out.vy);
  if (speed > params_.max_speed) {
    const double k = params_.max_speed / speed;
    out.vx *= k;
    out.vy *= k;
    limited = true;
  }
  if (std::abs(out.wz) > params_.max_angular_speed) {
    out.wz = std::copysign(params_.max_angular_speed, out.wz);
    limited = true;
  }

  // Acceleration relative to what was last sent. After a gap longer than the
  // command timeout the robot has stopped (driver TTL, robot watchdog), so
  // ramp from zero.
  double dt = last_apply_ < 0.0 ? 0.0 : now - last_apply_;
  cp::Twist2 base = last_sent_;
  if (last_apply_ < 0.0 || dt > params_.command_timeout) {
    base = cp::Twist2{};
    dt = std::min(std::max(dt, 0.0), params_.command_timeout);
  }
  dt = std::max(dt, 0.0);
  const double max_dv = params_.max_linear_accel * dt;
  const double dvx = out.vx - base.vx, dvy = out.vy - base.vy;
  const double dv = std::hypot(dvx, dvy);
  if (dv > max_dv) {
    const double k = dv > 0.0 ? max_dv / dv : 0.0;
    out.vx = base.vx + dvx * k;
    out.vy = base.vy + dvy * k;
    limited = true;
  }
  const double max_dw = params_.max_angular_accel * dt;
  const double dw = out.wz - base.wz;
  if (std::abs(dw) > max_dw) {
    out.wz = base.wz + std::copysign(max_dw, dw);
    limited = true;
  }

  last_sent_ = out;
  last_apply_ = now;
  verdict_ = limited ? SafetyVerdict::Limited : SafetyVerdict::Passed;
  driver_.sendVelocity(out);
  return out;
}

bool SafetyLayer::watchdog(double now) {
  std::lock_guard lock(mutex_);
  if (last_apply_ < 0.0 || now - last_apply_ <= params_.command_timeout) return false;
  if (last_sent_.isZero()) return false;
  spdlog::warn("safety: no command for {:.3f} s, zeroing", now - last_apply_);
  last_sent_ = cp::Twist2{};
  verdict_ = SafetyVerdict::StaleCommand;
  driver_.stop();
  return true;
}

void SafetyLayer::operatorStop(const std::string& why) {
  std::lock_guard lock(mutex_);
  latch("operator: " + why, false);
  last_sent_ = cp::Twist2{};
  verdict_ = SafetyVerdict::Stopped;
  driver_.stop();
}

void SafetyLayer::stop(const std::string& why) {
  std::lock_guard lock(mutex_);
  latch(why, true);
  last_sent_ = cp::Twist2{};
  verdict_ = SafetyVerdict::Stopped;
  driver_.stop();
}

bool SafetyLayer::stopped() const {
  std::lock_guard lock(mutex_);
  return stopped_;
}

std::string SafetyLayer::stopReason() const {
  std::lock_guard lock(mutex_);
  return reason_;
}

void SafetyLayer::clearStop() {
  std::lock_guard lock(mutex_);
  stopped_ = false;
  reason_.clear();
  last_sent_ = cp::Twist2{};
}

SafetyVerdict SafetyLayer::lastVerdict() const {
  std::lock_guard lock(mutex_);
  return verdict_;
}

}  // namespace cp::robot_io
