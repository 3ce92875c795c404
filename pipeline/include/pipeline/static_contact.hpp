#pragma once
// The pushing judge's corridor violation counts any disc past the
// corridor's edge: in open floor that costs nothing, against a wall, a
// column or the divider it is a collision. This watch tells the two apart:
// each tick it looks at the true robot and object (simulation) on the
// static map alone (no other object of the room) and records the deepest
// reach into an obstacle. A push touched a static obstacle when the
// robot's disc or the object's footprint (its shape at its true pose)
// reached more than `tolerance` into one.
//
// The object's bounding circle is judged beside it (touchedCircle()), the
// count the watch kept before it knew shapes: for the benchmark's 0.44 m
// square box that circle (0.311 m) exceeds the square by up to 9 cm, so a
// side flush against a face reads 9 cm "into" it without any contact.
#include <algorithm>
#include <string>

#include "core/occupancy_grid.hpp"
#include "pipeline/session_observer.hpp"
#include "planning/clearance_field.hpp"
#include "sim/object_set.hpp"

namespace cp::pipeline {

/// How far the footprint of `object` with its bounding-circle centre at
/// `centre` and yaw `yaw` reaches into the obstacles of `field` (m; 0 or
/// less: none): the deepest point of its outline (polygon parts sampled
/// every quarter cell, circle parts exactly as a disc). `deepest` (when
/// given) gets that point.
double footprintReach(const planning::ClearanceField& field, const sim::ObjectSpec& object, const Vec2& centre,
                      double yaw, Vec2* deepest = nullptr);

class StaticContactWatch : public SessionObserver {
 public:
  /// `map`: the static obstacles only (walls, columns, divider); `object`:
  /// the pushed object's model (finalized: its bounding circle known).
  StaticContactWatch(const OccupancyGrid& map, double robot_radius, const sim::ObjectSpec& object,
                     double tolerance = 0.01);
  /// An object known only by its radius: a disc (footprint and circle alike).
  StaticContactWatch(const OccupancyGrid& map, double robot_radius, double object_radius, double tolerance = 0.01);
  void onTick(const TickRecord& tick) override;
  /// Looks at one true pose pair: the robot's centre, the object's
  /// bounding-circle centre and its yaw (the session's ticks call it).
  void look(const Vec2& robot, const Vec2& object, double object_yaw = 0.0);
  /// The robot's disc or the object's footprint reached into an obstacle.
  bool touched() const { return deepest() > tolerance_; }
  double deepest() const { return std::max(robot_.depth, object_.depth); }  ///< m, the deepest reach of either (0: none)
  /// The same judged on the object's bounding circle instead of its footprint.
  bool touchedCircle() const { return std::max(robot_.depth, circle_.depth) > tolerance_; }

  /// One body's deepest reach into an obstacle: how deep, where its centre
  /// was then, and the point of it that reached deepest.
  struct Reach {
    double depth = 0.0;  ///< m (0: never reached one)
    Vec2 at = Vec2::Zero();
    Vec2 point = Vec2::Zero();
  };
  const Reach& robotReach() const { return robot_; }
  const Reach& objectReach() const { return object_; }   ///< the footprint's
  const Reach& circleReach() const { return circle_; }   ///< the bounding circle's
  /// Which reached deepest and where, e.g. "the robot's disc 0.031 m at
  /// (1.20, 0.25)" or "the object's footprint 0.020 m at (2.41, 2.52),
  /// centre (2.20, 2.30)".
  std::string describe() const;

 private:
  planning::ClearanceField field_;
  double robot_radius_;
  sim::ObjectSpec object_model_;
  double tolerance_;
  Reach robot_, object_, circle_;
};

}  // namespace cp::pipeline
