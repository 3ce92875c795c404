#pragma once
// Where a mover is along its route (sim/mover.hpp) and what velocity it
// takes for the next physics substep: standing out its start delay, walking
// each leg at that leg's speed, standing its pause at each waypoint, then
// the next leg (or the first again when it loops). Pure bookkeeping without
// Box2D: World moves the kinematic body at the velocity asked for.
#include "core/geometry.hpp"
#include "sim/mover.hpp"

namespace cp::sim {

class MoverRoute {
 public:
  explicit MoverRoute(const MoverSpec& spec);

  /// m/s, world frame: the velocity that walks from `position` towards the
  /// current waypoint over one substep of dt, arriving exactly on it; zero
  /// while standing (start delay, pause, route done).
  Vec2 velocity(const Vec2& position, double dt) const;
  /// After a substep of dt that left the mover at `position`: counts the
  /// delay and the pause down, and takes the next leg on arrival. A `held`
  /// mover (a person standing for a robot at rest) keeps its leg.
  void advance(const Vec2& position, double dt, bool held);
  /// The direction of the current or last leg (rad), for drawing the shoulders.
  double heading() const { return heading_; }

 private:
  enum class Phase { Delay, Walk, Pause, Done };
  void startLeg(int leg);
  void nextLeg();

  MoverSpec spec_;
  Phase phase_ = Phase::Delay;
  int leg_ = 0;
  double timer_ = 0.0;  ///< s left of the delay or the pause
  Vec2 leg_from_ = Vec2::Zero();
  double heading_ = 0.0;
};

}  // namespace cp::sim
