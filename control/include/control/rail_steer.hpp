#pragma once
// [ours] Steering an object that rolls along its own axis (a caster cart, a
// toy car: a "rail"), as a person steers a cart: the cart goes along its
// rolling axis wherever it is pushed from, so the axis is turned onto the
// way and the cart is pushed along it, the push held a little to the far
// side of the axis from the way, which turns the axis back.
//
// Why the far side: measured in sim/ on a box cart (0.30 x 0.20 m, 1.2 kg,
// ratio 0.15), a push up to 60 deg off the rolling axis rolls the cart
// along the axis and turns it away from the side it is pushed from (15-30
// deg off the axis: about 1 rad per metre rolled). Pushing at the way, as
// one pushes a box, holds the push on the near side and turns the axis
// further off the way; the push line's integrator of push_steer_gain turns
// the push the wrong way for a rail for the same reason.
//
// RollingAxis tells a rail and learns its axis from what the object does,
// not from where it was pushed: in the object's own frame a rail's motion
// keeps one direction (its axis, either way along it) whatever the push,
// and that direction lies well off the push. The linear mobility of
// object_response.hpp, learned from the push's direction, stays 25 deg off
// such a cart's axis (a disc on a box face passes on the face's normal).
#include "core/geometry.hpp"

namespace cp::control {

struct RollingAxisConfig {
  double memory = 10.0;         ///< steps: forgetting 1 - 1/memory per step
  double min_evidence = 2.0;    ///< forgotten steps before any verdict
  double min_consistency = 0.9; ///< the motions' mean resultant length (as an axis) of a rail
  double min_slip = 0.25;       ///< rad: the motions' mean angle off the push of a rail
};

class RollingAxis {
 public:
  RollingAxis() { reset(RollingAxisConfig{}); }
  explicit RollingAxis(const RollingAxisConfig& c) { reset(c); }
  void reset(const RollingAxisConfig& c);
  /// One pushed step: the push's direction and the object's motion (any
  /// lengths > 0), both in the object's own frame. Non-finite or zero: ignored.
  void observe(const Vec2& push, const Vec2& motion);

  /// rad, object frame, in (-pi/2, pi/2]: the axis the motions kept.
  double axis() const;
  /// In [0, 1]: the mean resultant length of the motions as an axis (their
  /// doubled angles); 1 when every step went along one line.
  double consistency() const;
  /// rad, in [0, pi/2]: the motions' mean angle off the line of the push.
  double slip() const;
  /// The forgotten number of steps learned from (0 after reset).
  double evidence() const { return n_; }
  /// Is it a rail: enough steps, all along one axis, and well off the push.
  bool rolls() const;

 private:
  RollingAxisConfig c_;
  double n_ = 0.0;
  Vec2 doubled_ = Vec2::Zero();  // forgotten sum of (cos 2a, sin 2a) of the motions
  double slip_sum_ = 0.0;        // forgotten sum of |motion off the push line|
};

struct RailSteerConfig {
  double gain = 1.0;        ///< the push's angle to the axis per rad of the axis off the way
  double max_offset = 0.5;  ///< rad: bound on that angle (past 60 deg the cart turns the other way)
  double max_steer = 1.4;   ///< rad: bound on the push line's rotation off the way
};

/// The rolling direction to push the rail along: of `axis` and `axis` + pi
/// (world, rad) the one nearer `wanted` (rad); `previous` (NaN: none) is
/// kept unless the other is nearer by more than `hysteresis` rad (a cart
/// across the way would otherwise flip its direction every tick). Pure.
double rollingDirection(double axis, double wanted, double previous, double hysteresis);

/// The push line's rotation off `wanted` (rad, CCW) for a rail rolling
/// along `rolling` (world, rad): the push along the rolling direction,
/// turned to the far side of it from `wanted` by gain x the rolling
/// direction's angle off `wanted` (within max_offset), so the cart turns
/// back onto the way as it rolls; within max_steer of `wanted`. Pure.
double railSteer(double rolling, double wanted, const RailSteerConfig& c);

// [ours] rail_align_turn: a rail is turned until its rolling axis lies along
// the way, then driven along it, as a person turns a caster cart until its
// wheels point along the way before pushing it. A rail pushed along its axis
// through its centre barely turns (0 deg off the axis: -3 deg/m, the table
// in control/README.md), pushed 15-30 deg off it turns away from the push at
// about 1 rad/m: the drive holds the push within `max_offset` of the axis,
// on the far side of it from the way (the turn brings the axis back). A rail
// whose axis lies further than `turn_above` off the way is instead pushed
// across its axis at one end, which swings that end round the other (pushed
// 90 deg off its axis 0.1 m off its centre: 190 deg/m of turn), until the
// axis lies within `turn_release` of the way. (The skill drives with the
// push's angle its learned turn per metre asks for instead of `push`'s far
// side, which assumes the box cart's sign; control/README.md, rail_align_turn.)
struct RailAlignConfig {
  double turn_above = 0.35;    ///< rad: the rolling direction this far off the way: turn it first
  double turn_release = 0.15;  ///< rad: turned until within this of the way
  double gain = 0.5;           ///< the drive's push angle to the axis per rad of the axis off the way
  double max_offset = 0.3;     ///< rad: bound on that angle
};

struct RailAlignPush {
  bool turning = false;  ///< turned (pushed across its axis at one end), else driven along it
  double push = 0.0;     ///< rad, world: the push's direction
  /// Turning: the turn's sign (+1: counter-clockwise), and the push's
  /// direction for each end: at the end ahead along `rolling` (front) and at
  /// the one behind (rear); `push` is the front's.
  double turn = 0.0;
  double push_front = 0.0, push_rear = 0.0;
};

/// The push for a rail rolling along `rolling` (world, rad; the way along
/// its axis nearer `wanted`) towards `wanted` (rad): turning (while
/// `was_turning` until within turn_release, else once beyond turn_above) or
/// driving. Pure.
RailAlignPush railAlign(double rolling, double wanted, bool was_turning, const RailAlignConfig& c);

}  // namespace cp::control
