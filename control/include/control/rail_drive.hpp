#pragma once
// [ours] Driving a rail (an object that rolls along its own axis: a caster
// cart, a toy car) as one steers a cart by its handle: the push runs along
// the rolling axis, so the rail rolls wherever it points, and the push line
// is shifted sideways on its rear face, so the push's torque (force x the
// shift) turns it while it rolls. No lateral force is asked of the contact's
// friction cone, which a disc on a flat face cannot give.
//
// Where to point it: pure pursuit of a point on the path ahead (the turn
// per metre 2 sin(eta) / distance, eta the rolling direction's angle off
// the line to that point). How far to shift for that turn: learned online
// from the turn per metre seen against the shift (TurnPerShift), its sign
// and slope included, from a physical prior (a push on the left of the rear
// face turns the front to the right), never chosen per object.
#include "core/geometry.hpp"

namespace cp::control {

/// rad per metre rolled: the pure-pursuit turn that brings a rail rolling
/// along `heading` (world, rad) from its centre through the point `to_point`
/// ahead of it (relative to its centre): 2 sin(eta) / |to_point|, eta the
/// heading's angle off it, positive CCW. Zero for a point on the centre. Pure.
double pursuitTurn(double heading, const Vec2& to_point);

struct TurnPerShiftConfig {
  double prior_slope = -10.0;  ///< 1/m^2: turn per metre rolled per metre of shift to the left
  double prior_weight = 0.5;   ///< the prior counts as this many steps at shift `scale` (10 steps of +-6 cm: 4.8)
  double memory = 10.0;        ///< steps: forgetting 1 - 1/memory per step
  double scale = 0.05;         ///< m: the shift a step counts at (regressor scale)
};

/// The turn per metre a rail shows against the push line's shift: kappa =
/// bias + slope x shift, by least squares with exponential forgetting and a
/// prior (bias 0, slope prior_slope) that is never forgotten.
class TurnPerShift {
 public:
  TurnPerShift() { reset(TurnPerShiftConfig{}); }
  explicit TurnPerShift(const TurnPerShiftConfig& c) { reset(c); }
  void reset(const TurnPerShiftConfig& c);
  /// One step: the push line's mean shift to the left of the rolling
  /// direction (m) and the rail's turn per metre rolled (rad/m, CCW > 0).
  /// Non-finite: ignored.
  void observe(double shift, double turn_per_metre);
  double bias() const { return bias_; }
  double slope() const { return slope_; }
  double evidence() const { return n_; }
  /// m: the shift the model says gives `turn` (rad/m), within +-max_shift
  /// (the slope taken at least a fifth of the prior's in magnitude, its sign kept).
  double shiftFor(double turn, double max_shift) const;

 private:
  void solve();
  TurnPerShiftConfig c_;
  double n_ = 0.0;
  // Forgotten sums of the normal equations in x = shift / scale: [1 x] [bias; slope'].
  double s1_ = 0.0, sx_ = 0.0, sxx_ = 0.0, sy_ = 0.0, sxy_ = 0.0;
  double bias_ = 0.0, slope_ = 0.0;
};

}  // namespace cp::control
