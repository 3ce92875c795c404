#pragma once
// The pushing judge's corridor violation counts any disc past the
// corridor's edge: in open floor that costs nothing, against a wall, a
// column or the divider it is a collision. This watch tells the two apart:
// each tick it looks at the true discs of robot and object (simulation)
// on the static map alone (no other object of the room) and records the
// deepest reach into an obstacle. A push touched a static obstacle when a
// disc reached more than `tolerance` into one.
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
  bool touched() const { return deepest_ > tolerance_; }
  double deepest() const { return deepest_; }  ///< m, the deepest reach of either disc into an obstacle (0: none)

 private:
  planning::ClearanceField field_;
  double robot_radius_, object_radius_, tolerance_;
  double deepest_ = 0.0;
};

}  // namespace cp::pipeline
