#include "control/motion_law.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace cp::control {

namespace {
double sgn(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
double heading(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  return std::atan2(d.y(), d.x());
}
}  // namespace

double robotAngle(const Vec2& robot, const Vec2& object, const Vec2& target) {
  return angleDiff(heading(object, robot), heading(object, target));
}

Vec2 pushDirection(double a) { return sgn(std::cos(a)) * Vec2(std::cos(a), std::sin(a)); }

Vec2 relocateDirection(double a) {
  const double s = std::sin(a) < 0.0 ? -1.0 : 1.0;
  return s * Vec2(-std::sin(a), std::cos(a));
}

Vec2 compensateDirection(double g, double mu_g) { return Vec2(-std::sin(g), -std::cos(g)) * (mu_g - g); }

double modulatedSpeed(double v_max, double mu_gamma) { return v_max / (1.0 + std::abs(mu_gamma)); }

double goalSlowdownSpeed(double v, double d_goal, double slowdown_distance, double v_floor) {
  if (!(slowdown_distance > 0.0)) return v;
  return std::max(std::min(v, v_floor), v * std::clamp(d_goal / slowdown_distance, 0.0, 1.0));
}

double steerOffset(double offset, double motion_error, double gain, double max_offset) {
  if (!std::isfinite(motion_error) || !(gain > 0.0)) return offset;
  return std::clamp(offset - gain * wrapAngle(motion_error), -max_offset, max_offset);
}

Vec2 alignCorrection(double alpha, double gain) {
  if (!(gain > 0.0) || !std::isfinite(alpha)) return Vec2::Zero();
  const double off = std::abs(angleDiff(alpha, kPi));
  return std::min(1.0, gain * off) * relocateDirection(alpha);
}

double pushSlip(double motion_error, double push_offset) { return angleDiff(motion_error, push_offset); }
double pushYawRate(double gamma, double facing_error, double facing_rate, double gain, double max_rate,
                   double window) {
  if (!(gain > 0.0) || !std::isfinite(gamma)) return facing_rate;
  const double steer = std::clamp(-gain * gamma, -max_rate, max_rate);
  // A positive yaw rate lowers facing_error: a turn takes the heading
  // farther off the bearing when its sign is facing_error's opposite.
  const bool turns_away = steer * facing_error < 0.0;
  if (std::abs(facing_error) >= window && turns_away) return facing_rate;
  return steer;
}

double alignGain(double width, double robot_radius, double object_radius, double gain, double narrow_gain) {
  return 2.0 * robot_radius + object_radius <= 0.5 * width ? gain : narrow_gain;
}

Vec2 rotateAbout(const Vec2& target, const Vec2& object, double offset) {
  const double c = std::cos(offset), s = std::sin(offset);
  const Vec2 d = target - object;
  return object + Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
}

double motionError(const Vec2& o_prev, const Vec2& t_prev, const Vec2& o_now) {
  return angleDiff(heading(o_prev, o_now), heading(o_prev, t_prev));
}

Vec2 dipoleDirection(double a) { return {std::cos(2.0 * a), std::sin(2.0 * a)}; }

Vec2 objectToWorld(const Vec2& v, const Vec2& o, const Vec2& t) {
  const double th = heading(o, t);
  const double c = std::cos(th), s = std::sin(th);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace cp::control
