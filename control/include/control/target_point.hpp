#pragma once
// Target point selection of the paper (Sec. IV, Eq. 1-2):
//
//   T = argmin_Q  1 / d(O, Q) + zeta * d_max
//   s.t.  w/2 - zeta (d_max + 2 r_R) >= 0,   w/2 - zeta (d_min + r_R) >= 0
//
// Candidates Q are the waypoints ahead of the object's projection on the path
// (never behind), within max_lookahead of arc length.
//  - d_max: the largest distance from a waypoint between the projection and Q
//    to the push-line segment O-Q.
//  - d_min: the distance from the ideal robot point P (on the push line, r_R + r_O
//    behind O) to the path near the object: the segments with arc length from
//    s_O - (r_R + r_O) to min(s_Q, s_O + 2 (r_R + r_O)). A literal reading takes only the waypoints
//    ahead of the projection; P lies behind O, so the path behind it is included:
//    the constraint is about the robot at P staying inside the corridor.
//  - w: the corridor width (with a width profile: the narrowest between the
//    projection and Q); zeta from that width (or zeta_override).
// When no candidate satisfies Eq. 2, the nearest waypoint ahead is taken (or,
// as an option, the least violating candidate).
// The object past the last waypoint: the last waypoint (the goal).
#include <cstddef>
#include <limits>
#include <vector>

#include "core/corridor.hpp"

namespace cp::control {

struct TargetPointConfig {
  double zeta_override = 0.0;   ///< > 0: use instead of the corridor's zeta
  double max_lookahead = 5.0;   ///< m of arc length searched ahead of the projection
  double margin = 0.0;          ///< m subtracted from w/2 in both constraints (0 = the paper)
  /// [ours] When no candidate satisfies Eq. 2: false (the default) takes the
  /// nearest waypoint ahead; true takes the candidate that violates Eq. 2 the
  /// least (the larger of the two constraint excesses, in metres), so noise
  /// that makes a good target flicker infeasible does not make T jump back.
  bool least_violation_fallback = false;
  double fallback_max_excess = 0.05;  ///< m: a larger least excess falls back to the nearest waypoint ahead
  /// [ours] m, > 0: when nothing satisfies Eq. 2, keep the last feasible
  /// target while it violates Eq. 2 by at most this (noise makes a good target
  /// flicker infeasible; T jumping back and forth stalls the push).
  double hold_excess = 0.0;
  /// [ours] m, > 0: the fallback is the last waypoint within this arc length
  /// ahead instead of the nearest one (a push across the path needs the robot
  /// outside the corridor; a push along it does not).
  double fallback_lookahead = 0.0;
  /// [ours] m, > 0: within this arc length of the path's end, when nothing
  /// satisfies Eq. 2, the nearest candidate whose straight push fits the
  /// corridor (straightPushFits), before the nearest waypoint ahead. Near the
  /// goal the nearest waypoint beside an object that drifted off the path asks
  /// for a push across the path from a pose outside the corridor. (Everywhere,
  /// it cost 5-30 points in eval: mid-path, the push across the path from the
  /// edge is what brings a drifting object back.)
  double fit_fallback_range = 0.0;
  double fit_reserve = 0.0;  ///< m the discs keep inside the edges in straightPushFits
  /// Share of guardRoom's room the robot may use past the edge in straightPushFits (1: all of it).
  double room_share = 1.0;
  /// rad, > 0: where insidePushAngle is below this, all of the room (guardRoomShare).
  double room_min_angle = 0.0;
  /// m: when no candidate fits, the one that misses by least, if it misses by
  /// at most this; else the paper's nearest waypoint (nearestFittingTarget).
  double fit_max_miss = 0.05;
  /// [ours] m, > 0: the margin never leaves Eq. 2's d_max bound below this
  /// (cappedMargin). In a narrow corridor with a small object the full margin
  /// makes every candidate infeasible, and the fallback, the waypoint a few
  /// centimetres ahead, makes O->T (so alpha) follow the perception noise.
  double min_d_max = 0.0;
  /// [ours] m, > 0: Eq. 2's d_max is also at most what keeps the object's
  /// own disc this far inside the edges along the push line (objectDMax).
  /// Eq. 2 bounds d_max by the robot's geometry alone, so where the object
  /// is large against the corridor the chord may take its disc out (the
  /// inside of a bend). Never below min_d_max: in a corridor hardly wider
  /// than the object (a replan squeezed past a person) the bound would
  /// leave no target at all. 0: off (the paper's Eq. 2).
  double object_reserve = 0.0;
};

struct TargetPoint {
  Vec2 point = Vec2::Zero();
  std::size_t index = 0;       ///< waypoint index of T
  double s_object = 0.0;       ///< arc length of the object's projection
  double lookahead = 0.0;      ///< arc length from the projection to T
  bool feasible = false;       ///< T satisfies Eq. 2 (false: fallback)
  double d_max = 0.0, d_min = 0.0, cost = std::numeric_limits<double>::infinity();
};

/// Stateful selector: remembers the object's last projection, so each tick
/// projects within a window around it and searches at most max_lookahead ahead.
/// Cost per tick is O(window), independent of the path length; the candidate
/// search goes from far to near and prunes with the bound J >= 1/d(O, Q)
/// (exact: the same argmin as the full search). No allocation per tick.
class TargetPointSelector {
 public:
  TargetPointSelector() = default;
  TargetPointSelector(const Corridor& corridor, TargetPointConfig config);
  void reset(const Corridor& corridor, TargetPointConfig config);

  /// Requires a finite object position (callers check). `fit_anywhere`:
  /// when nothing satisfies Eq. 2, the fitting fallback (fit_fallback_range)
  /// applies along the whole path, not only near its end.
  TargetPoint select(const Vec2& object, bool fit_anywhere = false);

  const Corridor& corridor() const { return corridor_; }
  /// Arc length of the object's last projection.
  double lastProjection() const { return s_last_; }

 private:
  Corridor corridor_;
  TargetPointConfig config_;
  double s_last_ = 0.0;
  bool tracking_ = false;
  std::vector<double> width_min_;  // narrowest width between the projection and each candidate
  bool have_prev_ = false;         // the last target satisfied Eq. 2 (for hold_excess)
  std::size_t prev_index_ = 0;
};

/// [ours] A straight push from `object` to `target` fits the corridor: the
/// robot's disc at the pushing pose P (r_R + r_O behind O on the push line)
/// and the object's disc along the segment O-T (sampled every 2 cm) stay
/// `reserve` inside the edges (the robot's edge moved out, as the corridor
/// guard's, by 2 r_R + r_O - w/2 where that is > 0) (an object already closer to an edge may keep
/// its excess, not grow it). Projections are searched from s_object - 1 m to
/// s_object + |O-T| + 1 m. Pure; O(|O-T| / 2 cm * window).
bool straightPushFits(const Corridor& corridor, const Vec2& object, const Vec2& target, double s_object,
                      double reserve, double room_share = 1.0, double room_min_angle = 0.0);
/// How far (m) the worse of the two discs of straightPushFits ends past its
/// bound (<= 0: fits); infinity for a target on the object. `room_share`:
/// the share of guardRoom's room the robot's bound is moved out by, all of
/// it where insidePushAngle < `room_min_angle` (guardRoomShare).
double straightPushExcess(const Corridor& corridor, const Vec2& object, const Vec2& target, double s_object,
                          double reserve, double room_share = 1.0, double room_min_angle = 0.0);

/// [ours] m: how far past the corridor's edge the robot's disc may go where
/// it cannot fit beside the object (2 r_R + r_O > w/2, the paper's zeta < 1:
/// relocating round the object needs that room), times `share` in [0, 1]
/// (corridor_guard_room). 0 where the robot fits beside the object. Pure.
double guardRoom(double half_width, double robot_radius, double object_radius, double share);

/// [ours] rad: the largest angle off straight behind (alpha = pi) from which
/// the robot, its disc inside the corridor, can push an object that lies on
/// the path: asin((w/2 - r_R) / (r_R + r_O)) (at most pi/2), negative where
/// its disc does not fit inside the corridor at all (w/2 < r_R). Pure.
double insidePushAngle(double half_width, double robot_radius, double object_radius);

/// [ours] The share of guardRoom's room the robot may use: `share`
/// (corridor_guard_room), but all of it (1) where insidePushAngle is below
/// `min_angle` (corridor_guard_min_angle): a corridor so narrow that the
/// robot cannot steer even an object on its path from inside it, such as
/// a replan's corridor squeezed between a person and the furniture, where
/// keeping the robot inside stalls the push. min_angle <= 0: `share`. Pure.
double guardRoomShare(double half_width, double robot_radius, double object_radius, double share,
                      double min_angle);

/// [ours] fit_fallback's choice among the candidates i0..i_end (waypoint
/// indices): the nearest whose straight push fits (straightPushExcess <= 0);
/// when none fits, the one that misses by least if it misses by at most
/// max_miss (the robot already stands near that pose: the embedded scene's
/// goal was 3 cm past the edge); else i0, the paper's nearest waypoint (a
/// far-missing target made a long box orbit the goal). Pure.
std::size_t nearestFittingTarget(const Corridor& corridor, const Vec2& object, double s_object, std::size_t i0,
                                 std::size_t i_end, double reserve, double max_miss, double room_share = 1.0,
                                 double room_min_angle = 0.0);

/// [ours] The margin Eq. 2 keeps in a corridor of width w with inflexibility
/// zeta: `margin`, but at most what leaves the d_max bound (w/2 - margin) /
/// zeta - 2 r_R at min_d_max, and never below 0. min_d_max <= 0: `margin`.
/// Pure.
double cappedMargin(double margin, double width, double zeta, double robot_radius, double min_d_max);

/// [ours] m: the largest d_max (the path's distance from the push line O-T)
/// that keeps the object's disc, pushed along that line, `reserve` inside
/// the edges of a corridor of width w: w/2 - r_O - reserve. An object of
/// r_O 0.28 m at w = 1.0 m: 0.17 m with a 0.05 m reserve, where Eq. 2's
/// bound is 0.27 m. reserve <= 0: infinity (no bound). Pure.
double objectDMax(double width, double object_radius, double reserve);

/// The obvious implementation, for tests and the benchmark: the paper's
/// selection (hold_excess and fallback_lookahead are not applied), projecting over the
/// whole path and evaluating every candidate ahead (within config.max_lookahead,
/// which may be infinite) with full d_max / d_min scans. O(N^2) per call.
TargetPoint selectTargetNaive(const Corridor& corridor, const Vec2& object, const TargetPointConfig& config);

/// Eq. 2 for a given target, evaluated from scratch (tests use it to check the
/// selector's choices): d_max, d_min as defined above.
struct Eq2Check {
  double d_max = 0.0, d_min = 0.0, zeta = 1.0, width = 0.0;
  bool satisfied = false;
};
Eq2Check checkEq2(const Corridor& corridor, const Vec2& object, double s_object, std::size_t target_index,
                  const TargetPointConfig& config);

}  // namespace cp::control
