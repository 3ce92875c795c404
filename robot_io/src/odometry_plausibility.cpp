#include "robot_io/odometry_plausibility.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "core/errors.hpp"

namespace cp::robot_io {

namespace {

void requirePositive(double v, const char* name, double cap) {
  if (!(v > 0.0 && v <= cap)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "odometry plausibility: %s must be > 0 and at most %g (got %g)", name, cap, v);
    throw InputError(msg);
  }
}

void requireNonNegative(double v, const char* name, double cap) {
  if (!(v >= 0.0 && v <= cap)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "odometry plausibility: %s must be within 0..%g (got %g)", name, cap, v);
    throw InputError(msg);
  }
}

}  // namespace

PlausibilityParams plausibilityFor(const SafetyParams& safety) {
  PlausibilityParams p;
  p.max_speed = safety.max_speed;
  p.max_angular_speed = safety.max_angular_speed;
  return p;
}

void validate(const PlausibilityParams& p) {
  requirePositive(p.max_speed, "max_speed", 10.0);
  requirePositive(p.max_angular_speed, "max_angular_speed", 30.0);
  requirePositive(p.speed_margin, "speed_margin", 100.0);
  requireNonNegative(p.stamp_slack, "stamp_slack", 10.0);
  requireNonNegative(p.distance_slack, "distance_slack", 10.0);
  requireNonNegative(p.angle_slack, "angle_slack", 10.0);
  requirePositive(p.frozen_time, "frozen_time", 600.0);
  requirePositive(p.command_hold, "command_hold", 10.0);
  requirePositive(p.moving_speed, "moving_speed", 10.0);
  requirePositive(p.moving_angular_speed, "moving_angular_speed", 30.0);
  requireNonNegative(p.still_distance, "still_distance", 1.0);
  requireNonNegative(p.still_angle, "still_angle", 1.0);
  requirePositive(p.violation_window, "violation_window", 600.0);
  if (p.max_violations < 1 || p.max_violations > 1000)
    throw InputError("odometry plausibility: max_violations must be within 1..1000 (got " +
                     std::to_string(p.max_violations) + ")");
}

std::optional<std::string> checkJump(const Odometry& prev, const Odometry& cur, const PlausibilityParams& p) {
  const double dt = cur.stamp - prev.stamp;
  if (!(dt > 0.0)) return std::nullopt;
  const double span = dt + p.stamp_slack;
  const double dist = std::hypot(cur.x - prev.x, cur.y - prev.y);
  const double max_dist = p.speed_margin * p.max_speed * span + p.distance_slack;
  char msg[320];
  if (!(dist <= max_dist)) {
    std::snprintf(msg, sizeof msg,
                  "odometry jumped %.3f m in %.3f s, from (%.3f, %.3f) to (%.3f, %.3f) (%.1f m/s implied; at most "
                  "%.3f m: %g x %.2f m/s over %.3f + %.2f s, + %.2f m)",
                  dist, dt, prev.x, prev.y, cur.x, cur.y, dist / dt, max_dist, p.speed_margin, p.max_speed, dt,
                  p.stamp_slack, p.distance_slack);
    return std::string(msg);
  }
  const double turn = std::abs(angleDiff(cur.phi, prev.phi));
  const double max_turn = p.speed_margin * p.max_angular_speed * span + p.angle_slack;
  if (!(turn <= max_turn)) {
    std::snprintf(msg, sizeof msg,
                  "odometry turned %.3f rad in %.3f s, from %.3f to %.3f rad (%.1f rad/s implied; at most %.3f rad: "
                  "%g x %.2f rad/s over %.3f + %.2f s, + %.2f rad)",
                  turn, dt, prev.phi, cur.phi, turn / dt, max_turn, p.speed_margin, p.max_angular_speed, dt,
                  p.stamp_slack, p.angle_slack);
    return std::string(msg);
  }
  return std::nullopt;
}

std::optional<std::string> checkSeq(const Odometry& prev, const Odometry& cur) {
  if (cur.seq >= prev.seq) return std::nullopt;
  return "odometry seq went backwards: " + std::to_string(cur.seq) + " after " + std::to_string(prev.seq);
}

std::optional<std::string> checkFrozen(double unchanged_for, double commanded_for, const Odometry& pose,
                                       const PlausibilityParams& p) {
  if (!(commanded_for >= p.frozen_time && unchanged_for >= p.frozen_time)) return std::nullopt;
  char msg[240];
  std::snprintf(msg, sizeof msg,
                "odometry frozen at (%.3f, %.3f, %.3f rad) for %.2f s, %.2f s of them commanded to move "
                "(frozen_time %.2f s)",
                pose.x, pose.y, pose.phi, unchanged_for, commanded_for, p.frozen_time);
  return std::string(msg);
}

bool asksForMotion(const Twist2& cmd, const PlausibilityParams& p) {
  return std::hypot(cmd.vx, cmd.vy) >= p.moving_speed || std::abs(cmd.wz) >= p.moving_angular_speed;
}

bool isStill(const Odometry& ref, const Odometry& cur, const PlausibilityParams& p) {
  return std::hypot(cur.x - ref.x, cur.y - ref.y) < p.still_distance &&
         std::abs(angleDiff(cur.phi, ref.phi)) < p.still_angle;
}

OdometryPlausibility::OdometryPlausibility(const PlausibilityParams& params) : params_(params) { validate(params_); }

void OdometryPlausibility::violate(const std::string& what, double t) {
  ++violations_;
  recent_.push_back(t);
  while (!recent_.empty() && recent_.front() < t - params_.violation_window) recent_.pop_front();
  const int count = static_cast<int>(recent_.size());
  if (fault_) return;
  if (count >= params_.max_violations) {
    char tail[96];
    std::snprintf(tail, sizeof tail, " (%d implausible readings within %.1f s)", count, params_.violation_window);
    fault_ = what + tail;
    return;
  }
  spdlog::warn("{} ({} of {} within {:.1f} s stops the push)", what, count, params_.max_violations,
               params_.violation_window);
}

std::optional<std::string> OdometryPlausibility::addSample(const Odometry& s) {
  if (last_seen_ && !(s.stamp > last_seen_->stamp)) return std::nullopt;  // a re-read
  last_seen_ = s;
  if (!still_ref_ || !isStill(*still_ref_, s, params_)) {
    still_ref_ = s;
    still_since_ = s.stamp;
    commanded_for_ = 0.0;
  }
  if (!accepted_) {
    accepted_ = s;
    return std::nullopt;
  }
  std::optional<std::string> v = checkJump(*accepted_, s, params_);
  if (!v) v = checkSeq(*accepted_, s);
  if (v) {
    violate(*v, s.stamp);
    return v;
  }
  accepted_ = s;
  return std::nullopt;
}

std::optional<std::string> OdometryPlausibility::tick(const Twist2& commanded, double now) {
  // The previous tick's command was in force until now.
  if (last_tick_ >= 0.0 && last_moving_ && still_ref_)
    commanded_for_ += std::min(std::max(now - last_tick_, 0.0), params_.command_hold);
  last_tick_ = now;
  last_moving_ = asksForMotion(commanded, params_);
  if (!still_ref_) return std::nullopt;  // no odometry yet: nothing to call frozen
  auto v = checkFrozen(now - still_since_, commanded_for_, *still_ref_, params_);
  if (v) violate(*v, now);
  return v;
}

}  // namespace cp::robot_io
