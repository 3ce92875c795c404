#pragma once
// The target point as the authors' PushPlanner.cpp chooses it (Eq. 1-2 with
// the code's departures from the text; control/README.md names file and commit):
//  - the object's place on the path is its nearest waypoint (not a projection);
//  - candidates: every waypoint after it (no lookahead bound), d_max to the
//    infinite line O-Q, d_min from the ideal robot point behind O on the line
//    to the *current* target, to any waypoint from the second up to Q;
//  - Eq. 2 as coded: w/2 - zeta (d_max + r_R) > 0 and w/2 - zeta (d_min + r_R) > 0
//    (the text has 2 r_R in the first); ties keep the nearer candidate;
//  - nothing feasible: the nearest waypoint (which may lie behind the object);
//  - the nearest waypoint within `start_lookahead` of the goal: the goal;
//    near the start (both indices below 3): the waypoint `start_lookahead` away;
//  - the best candidate is the waypoint right after the nearest one: the
//    current target is kept (`hold`).
// O(N^2) per call in the path's waypoints, as the original.
#include <cstddef>

#include "core/corridor.hpp"

namespace cp::control {

struct AuthorsTarget {
  Vec2 point = Vec2::Zero();
  std::size_t index = 0;    ///< waypoint of the chosen point (of the kept one when held)
  std::size_t nearest = 0;  ///< the object's nearest waypoint
  bool feasible = false;    ///< a candidate satisfied Eq. 2
  bool held = false;        ///< the current target was kept
};

class AuthorsTargetSelector {
 public:
  /// `curve_robot_term`: k of Eq. 2's d_max condition, w/2 - zeta (d_max + k r_R) >= 0.
  void reset(const Corridor& corridor, double start_lookahead, bool hold, double curve_robot_term = 1.0);
  AuthorsTarget select(const Vec2& object);

 private:
  std::size_t fixedLookahead(std::size_t from) const;
  Corridor corridor_;
  double start_lookahead_ = 0.3;
  bool hold_ = true;
  double curve_robot_term_ = 1.0;
  bool have_current_ = false;
  AuthorsTarget current_;
};

}  // namespace cp::control
