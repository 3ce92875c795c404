#pragma once
// [ours] An online model of how THIS object moves when pushed: which way it
// goes for a given push direction, learned from the pushes seen since
// contact, and its inverse (the push that makes it go a chosen way).
//
// The model is a symmetric mobility M (the object's velocity is M times the
// push direction), known only up to scale, so it is normalised to trace 2:
//
//   M = I + [[p, q], [q, -p]],  k = |(p, q)| = (1 - rho) / (1 + rho)
//
// with its easy axis (the eigenvector of the larger eigenvalue) at
// atan2(q, p) / 2 and rho the ratio of the small eigenvalue to the large one
// (1 = isotropic, an object that goes where it is pushed; 0 = a rail that
// rolls only along its axis: a caster cart, a toy car). One measured push
// (push direction u, motion direction d, both unit) says that M u is parallel
// to d, d_perp . (M u) = 0, which is linear in (p, q):
//
//   -(d_perp . u) = p (d_perp.x u.x - d_perp.y u.y) + q (d_perp.x u.y + d_perp.y u.x)
//
// (the regressor has unit length for unit u and d, so every push counts
// alike). (p, q) is the least-squares solution with exponential forgetting
// (the object may turn, so old pushes fade) and a prior at the isotropic
// object worth `prior_weight` pushes that is never forgotten (so a few
// pushes along one direction, which say nothing about the others, cannot
// make the model claim a rail). Recursive: O(1) per push, no allocation.
//
// Directions are in whatever frame the caller gives: the skill passes the
// object's own frame while its yaw is measured (a cart that turns keeps its
// learned axis) and the world's otherwise, where an object that turns shows
// up as its axis estimate turning (the forgetting follows it).
#include "core/geometry.hpp"

namespace cp::control {

struct ObjectResponseConfig {
  double memory = 10.0;        ///< pushes: forgetting 1 - 1/memory per push
  double prior_weight = 2.0;   ///< pushes the isotropic prior is worth
  double max_anisotropy = 0.95;  ///< bound on k (rho >= (1 - k) / (1 + k), M stays invertible)
};

class ObjectResponse {
 public:
  ObjectResponse() = default;
  explicit ObjectResponse(const ObjectResponseConfig& c) { reset(c); }
  void reset(const ObjectResponseConfig& c);
  /// One push: the robot pushed along `push_dir` and the object moved along
  /// `motion_dir` (any lengths > 0; world frame). Non-finite or zero: ignored.
  void observe(const Vec2& push_dir, const Vec2& motion_dir);

  /// The easy axis' direction, in (-pi/2, pi/2] (an axis, not an arrow).
  double axisAngle() const;
  /// Small / large mobility, in (0, 1]: 1 isotropic, near 0 a rail.
  double ratio() const;
  /// k = (1 - ratio) / (1 + ratio), in [0, max_anisotropy].
  double anisotropy() const;
  /// The forgotten number of pushes learned from (0 after reset).
  double evidence() const { return n_; }
  /// Where a push along `push_dir` is expected to move the object (unit).
  Vec2 predictedMotion(const Vec2& push_dir) const;
  /// The push direction (unit) that moves the object along `wanted` (any
  /// length > 0): M^-1 wanted, normalised. Isotropic: `wanted` itself.
  Vec2 inversePush(const Vec2& wanted) const;

 private:
  Vec2 pq() const;  // (p, q) with |(p, q)| clamped to max_anisotropy
  ObjectResponseConfig c_;
  double forget_ = 0.9;
  // Forgotten normal equations: S (2x2, symmetric) and b; the prior adds prior_weight * I to S.
  double s11_ = 0.0, s12_ = 0.0, s22_ = 0.0, b1_ = 0.0, b2_ = 0.0, n_ = 0.0;
};

/// [ours] How the object's motion turns in response to the push's angle to
/// it: omega = bias + slope * beta, with beta the push direction's angle to
/// the motion (rad, CCW) and omega how far the motion's direction turned
/// per metre of travel (rad/m; for a rail, its axis turning). Least squares
/// with exponential forgetting and a prior (bias 0, slope `prior_slope`)
/// worth `prior_weight` steps that is never forgotten. O(1) per step.
class RotationResponse {
 public:
  void reset(double memory, double prior_slope, double prior_weight);
  void observe(double beta, double omega);
  double bias() const;
  double slope() const;
  /// The push angle beta (clamped to [-max_beta, max_beta]) expected to turn
  /// the motion at `omega` rad/m; 0 while the slope is too small to tell.
  double pushFor(double omega, double max_beta) const;

 private:
  Vec2 solve() const;  // (bias, slope)
  double forget_ = 0.9, prior_slope_ = 0.0, prior_w_ = 1.0;
  double s11_ = 0.0, s12_ = 0.0, s22_ = 0.0, b1_ = 0.0, b2_ = 0.0;
};

/// [ours] Tells a rail (an object that rolls along its own axis: a caster
/// cart, a toy car) and learns that axis from what the object does, not from
/// where it was pushed: in the object's own frame a rail's motion keeps one
/// direction (its axis, either way along it) whatever the push, and that
/// direction lies well off the push. ObjectResponse, learned from the push's
/// direction, stays 25 deg off such a cart's axis (a disc on a box face
/// passes on the face's normal). Measured in sim/ on a box cart (0.30 x 0.20
/// m, 1.2 kg, ratio 0.15), a push up to 60 deg off the rolling axis rolls the
/// cart along the axis. The skill reports what it learned in its telemetry
/// (learned_axis, learned_consistency, learned_rail).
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

/// The easy axis' angle (an axis: +-pi the same) to the direction `heading`
/// (rad), wrapped to (-pi/2, pi/2]: > 0 the axis lies counter-clockwise of it. Pure.
double axisMisalignment(double axis_angle, double heading);

/// The push line's rotation off `wanted` (rad, CCW) that the model's inverse
/// asks for, clamped to [-max_offset, max_offset]: 0 for an isotropic
/// object, towards the hard axis for an anisotropic one. Pure.
double responseOffset(const ObjectResponse& model, const Vec2& wanted, double max_offset);

}  // namespace cp::control
