#pragma once
// The pushing judge's corridor violation counts any disc past the
// corridor's edge: in open floor that costs nothing, against a wall, a
// column or the divider it is a collision. This watch tells the two apart:
// each tick it looks at the true discs of robot and object (simulation)
// on the static map alone (no other object of the room) and records the
// deepest reach into an obstacle. A push touched a static obstacle when a
// disc reached more than `tolerance` into one.
#include <algorithm>
#include <string>

#include "core/occupancy_grid.hpp"
#include "pipeline/session_observer.hpp"
#include "planning/clearance_field.hpp"

namespace cp::pipeline {

class StaticContactWatch : public SessionObserver {
 public:
  /// `map`: the static obstacles only (walls, columns, divider).
  StaticContactWatch(const OccupancyGrid& map, double robot_radius, double object_radius, double tolerance = 0.01);
  void onTick(const TickRecord& tick) override;
  /// Looks at one pair of true positions (the session's ticks call it).
  void look(const Vec2& robot, const Vec2& object);
  bool touched() const { return deepest() > tolerance_; }
  double deepest() const { return std::max(robot_.depth, object_.depth); }  ///< m, the deepest reach of either disc into an obstacle (0: none)

  /// One disc's deepest reach into an obstacle and where its centre was then.
  struct Reach {
    double depth = 0.0;  ///< m (0: never reached one)
    Vec2 at = Vec2::Zero();
  };
  const Reach& robotReach() const { return robot_; }
  const Reach& objectReach() const { return object_; }
  /// Which disc reached deepest and where, e.g. "the robot's disc 0.031 m at (1.20, 0.25)".
  std::string describe() const;

 private:
  planning::ClearanceField field_;
  double robot_radius_, object_radius_, tolerance_;
  Reach robot_, object_;
};

}  // namespace cp::pipeline
