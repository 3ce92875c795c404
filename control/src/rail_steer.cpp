#include "control/rail_steer.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

void RollingAxis::reset(const RollingAxisConfig& c) {
  c_ = c;
  n_ = 0.0;
  doubled_ = Vec2::Zero();
  slip_sum_ = 0.0;
}

void RollingAxis::observe(const Vec2& push, const Vec2& motion) {
  const double np = push.norm(), nm = motion.norm();
  if (!(np > 1e-12) || !(nm > 1e-12) || !std::isfinite(np) || !std::isfinite(nm)) return;
  const double a = std::atan2(motion.y(), motion.x());
  // The motion's angle off the push's line (an axis: a rail pushed either
  // way along its axis goes with the push).
  const double off = std::abs(angleDiff(a, std::atan2(push.y(), push.x())));
  const double slip = std::min(off, kPi - off);
  const double keep = c_.memory > 1.0 ? 1.0 - 1.0 / c_.memory : 0.0;
  n_ = keep * n_ + 1.0;
  doubled_ = keep * doubled_ + Vec2(std::cos(2.0 * a), std::sin(2.0 * a));
  slip_sum_ = keep * slip_sum_ + slip;
}

double RollingAxis::axis() const {
  if (!(doubled_.norm() > 1e-12)) return 0.0;
  return wrapAngle(0.5 * std::atan2(doubled_.y(), doubled_.x()));
}

double RollingAxis::consistency() const { return n_ > 1e-12 ? std::min(1.0, doubled_.norm() / n_) : 0.0; }

double RollingAxis::slip() const { return n_ > 1e-12 ? slip_sum_ / n_ : 0.0; }

bool RollingAxis::rolls() const {
  return n_ >= c_.min_evidence && consistency() >= c_.min_consistency && slip() >= c_.min_slip;
}

double rollingDirection(double axis, double wanted, double previous, double hysteresis) {
  const double a = wrapAngle(axis), b = wrapAngle(axis + kPi);
  const double near = std::abs(angleDiff(a, wanted)) <= std::abs(angleDiff(b, wanted)) ? a : b;
  if (!std::isfinite(previous)) return near;
  // The previous direction is the one of the two within pi/2 of it.
  const double kept = std::abs(angleDiff(a, previous)) <= kPi / 2.0 ? a : b;
  if (kept == near) return near;
  return std::abs(angleDiff(kept, wanted)) - std::abs(angleDiff(near, wanted)) > hysteresis ? near : kept;
}

double railSteer(double rolling, double wanted, const RailSteerConfig& c) {
  const double off = angleDiff(rolling, wanted);  // > 0: the rolling direction is CCW of the way
  const double push = rolling + std::clamp(c.gain * off, -c.max_offset, c.max_offset);
  return std::clamp(angleDiff(push, wanted), -c.max_steer, c.max_steer);
}

RailAlignPush railAlign(double rolling, double wanted, bool was_turning, const RailAlignConfig& c) {
  RailAlignPush out;
  const double off = angleDiff(rolling, wanted);  // > 0: the rolling direction is CCW of the way
  out.turning = std::abs(off) > (was_turning ? c.turn_release : c.turn_above);
  if (!out.turning) {
    out.push = wrapAngle(rolling + std::clamp(c.gain * off, -c.max_offset, c.max_offset));
    return out;
  }
  // The axis turns towards the way: clockwise when it lies CCW of it. The
  // front end is pushed the way it should swing (its push across the axis
  // to the turn's outside), the rear end the other way.
  out.turn = off > 0.0 ? -1.0 : 1.0;
  out.push_front = wrapAngle(rolling + out.turn * kPi / 2.0);
  out.push_rear = wrapAngle(rolling - out.turn * kPi / 2.0);
  out.push = out.push_front;
  return out;
}

}  // namespace cp::control
