#pragma once
// The paper's motion law (Sec. V) as pure functions. Directions are in the
// object frame o: origin at the object O, x axis from O towards the target T.
#include "core/geometry.hpp"

namespace cp::control {

/// alpha = angle TOR at O, signed (CCW from O->T to O->R), in (-pi, pi].
/// pi: the robot is behind the object; 0: between object and target.
double robotAngle(const Vec2& robot, const Vec2& object, const Vec2& target);

/// Eq. 3: sgn(cos a) [cos a, sin a] — towards the object's centre when the
/// robot is behind it, away from it when in front.
Vec2 pushDirection(double alpha);

/// Eq. 4: sgn(sin a) [-sin a, cos a] — tangential around the object, turning
/// the robot towards alpha = pi. (sgn(0) is taken as +1 so the direction is
/// defined at alpha = 0 and pi; there psi_push decides anyway.)
Vec2 relocateDirection(double alpha);

/// Eq. 6: [-sin g, -cos g] (mu_gamma - gamma).
Vec2 compensateDirection(double gamma, double mu_gamma);

/// Eq. 7: V_max / (1 + |mu_gamma|).
double modulatedSpeed(double v_max, double mu_gamma);

/// [ours] V near the goal: scaled down linearly inside slowdown_distance of
/// it (no overshoot), never below v_floor (the last centimetres to the stop
/// radius otherwise take tens of seconds). slowdown_distance 0: v unchanged.
double goalSlowdownSpeed(double v, double d_goal, double slowdown_distance, double v_floor);

/// [ours] The push-line steering (push_steer_gain): after a measurement in
/// which the object moved at `motion_error` (rad, its displacement's angle from
/// the direction O->T to the target, CCW positive) while pushed along the
/// line rotated by `offset` from O->T, the new offset: offset - gain *
/// motion_error, clamped to [-max_offset, max_offset]. An object that follows
/// the push (motion_error = offset) is brought back onto O->T (gain 1: in one
/// step); one that keeps its own direction whatever the push (a toy that rolls
/// only along its axis) gets a push further and further across that axis,
/// until it turns and follows the push. gain 0: offset unchanged. Pure.
double steerOffset(double offset, double motion_error, double gain, double max_offset);

/// [ours] The line keeping of push_align_gain (object frame): while pushing
/// from alpha != pi, Eq. 3 pushes along R->O, off the line O->T, and the
/// blend's relocation weight 1 - psi_push is near 0 there, so the robot stays
/// off the line and the object drifts. This adds the relocation direction
/// (Eq. 4, round the object towards alpha = pi) scaled by gain x |alpha - pi|
/// (at most 1): zero behind the object, growing with the angle off the line.
/// gain 0: zero. Pure.
Vec2 alignCorrection(double alpha, double gain);

/// [ours] The object's motion against the robot's own push direction R->O
/// rather than against O->T: Eq. 5's `motion_error` (against O->T) less
/// `push_offset`, the push direction's angle off O->T (alpha - pi, averaged
/// over the measurement). About 0 for an object that goes where it is pushed
/// from wherever that is; for a rail (the wheeled toy) its axis' angle to
/// the push. Pure.
double pushSlip(double motion_error, double push_offset);
/// [ours] The yaw rate while pushing (rad/s, CCW positive). A turning robot
/// drags what its bumper touches (Coulomb friction, for as long as it turns:
/// control/README.md, "The bumper drags what it touches"), so the robot turns
/// against the object's motion error: -gain x gamma, bounded by max_rate,
/// which drags the object back towards the push line. While its heading is
/// `window` or more off the bearing to the object (facing_error = bearing -
/// heading; the onboard camera must keep the object in view) a turn that
/// would take it farther off gives way to `facing_rate`, the turn that faces
/// the object. gain 0 or gamma unknown (NaN): facing_rate. Pure.
double pushYawRate(double gamma, double facing_error, double facing_rate, double gain, double max_rate,
                   double window);

/// [ours] The gain alignCorrection runs with in a corridor of width w:
/// `gain` where the robot fits beside the object (2 r_R + r_O <= w/2),
/// `narrow_gain` where it does not (there the slide round the object needs
/// the room past the edge the corridor guard allows). Pure.
double alignGain(double width, double robot_radius, double object_radius, double gain, double narrow_gain);

/// [ours] T rotated about O by `offset` (rad, CCW): the target the push line
/// points at when the push is steered off O->T. Same distance from O.
Vec2 rotateAbout(const Vec2& target, const Vec2& object, double offset);

/// Eq. 5, signed: the angle from the push line O_prev->T_prev to the object's
/// displacement O_prev->O_now, CCW positive (the object drifted to the left of
/// the push line). This sign makes Eq. 6 move the robot to the side that
/// turns the push back onto the line.
double motionError(const Vec2& object_prev, const Vec2& target_prev, const Vec2& object_now);

/// Igarashi et al.'s dipole field (paper ref. [13]): at polar angle a about
/// the object (object frame), move along the dipole field line, direction 2a;
/// the field lines all reach the object from behind, heading at the target.
Vec2 dipoleDirection(double alpha);

/// Object frame -> world for an object at O pushing towards T.
Vec2 objectToWorld(const Vec2& v_object_frame, const Vec2& object, const Vec2& target);

}  // namespace cp::control
