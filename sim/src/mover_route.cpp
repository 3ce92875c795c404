#include "mover_route.hpp"

#include <cmath>

namespace cp::sim {

namespace {
// m: closer than this to a waypoint counts as arrived (Box2D keeps positions
// in float: ~1e-6 m at 10 m from the origin).
constexpr double kArrived = 1e-4;
// s: a timer within this of zero has run out (a substep's rounding).
constexpr double kTimerEps = 1e-9;
}  // namespace

MoverRoute::MoverRoute(const MoverSpec& spec) : spec_(spec), leg_from_(spec.start) {
  if (!spec_.route.empty()) {
    const Vec2 d = spec_.route.front().position - spec_.start;
    if (d.norm() > 1e-9) heading_ = std::atan2(d.y(), d.x());
  }
  timer_ = spec_.start_delay_s;
  if (timer_ <= kTimerEps) startLeg(0);
}

void MoverRoute::startLeg(int leg) {
  if (spec_.route.empty()) {
    phase_ = Phase::Done;
    return;
  }
  phase_ = Phase::Walk;
  leg_ = leg;
  const Vec2 d = spec_.route[static_cast<std::size_t>(leg)].position - leg_from_;
  if (d.norm() > 1e-9) heading_ = std::atan2(d.y(), d.x());
}

void MoverRoute::nextLeg() {
  leg_from_ = spec_.route[static_cast<std::size_t>(leg_)].position;
  const int next = leg_ + 1;
  if (next < static_cast<int>(spec_.route.size())) return startLeg(next);
  if (spec_.loop) return startLeg(0);
  phase_ = Phase::Done;
}

Vec2 MoverRoute::velocity(const Vec2& position, double dt) const {
  if (phase_ != Phase::Walk || !(dt > 0.0)) return Vec2::Zero();
  const MoverWaypoint& wp = spec_.route[static_cast<std::size_t>(leg_)];
  const Vec2 d = wp.position - position;
  const double dist = d.norm();
  if (dist <= wp.speed * dt) return d / dt;  // arrives within this substep
  return d * (wp.speed / dist);
}

void MoverRoute::advance(const Vec2& position, double dt, bool held) {
  switch (phase_) {
    case Phase::Delay:
      timer_ -= dt;
      if (timer_ <= kTimerEps) startLeg(0);
      break;
    case Phase::Walk: {
      if (held) break;
      const MoverWaypoint& wp = spec_.route[static_cast<std::size_t>(leg_)];
      if ((wp.position - position).norm() > kArrived) break;
      phase_ = Phase::Pause;
      timer_ = wp.pause_s;
      if (timer_ <= kTimerEps) nextLeg();
      break;
    }
    case Phase::Pause:
      timer_ -= dt;
      if (timer_ <= kTimerEps) nextLeg();
      break;
    case Phase::Done:
      break;
  }
}

}  // namespace cp::sim
