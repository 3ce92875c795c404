#pragma once
// The measures of one push (paper Sec. VI, INTERFACES.md summary.json):
// path lengths of robot and object, and corridor violation. Shared by the
// evaluation and the live app, so both judge a push the same way.
#include "core/corridor.hpp"

namespace cp::eval {

/// Tracks corridor violation for one disc. A disc that starts outside the
/// corridor (the robot behind the first waypoint of a narrow corridor) is
/// judged from the moment it first lies inside: it cannot be blamed for
/// where the trial put it.
class ViolationMonitor {
 public:
  void update(const Corridor& corridor, const Vec2& centre, double radius);
  bool violated() const { return violated_; }
  double worst() const { return worst_; }  ///< deepest excursion past the edge, m

 private:
  bool inside_once_ = false;
  bool violated_ = false;
  double worst_ = 0.0;
};

class PushMetrics {
 public:
  /// Call with the true (or best estimated) positions after every tick.
  void update(const Corridor& corridor, const Vec2& robot, double robot_radius, const Vec2& object,
              double object_radius);
  double robotPath() const { return robot_path_; }
  double objectPath() const { return object_path_; }
  bool violated() const { return robot_.violated() || object_.violated(); }
  double worstViolation() const;

 private:
  bool started_ = false;
  Vec2 last_robot_ = Vec2::Zero(), last_object_ = Vec2::Zero();
  double robot_path_ = 0.0, object_path_ = 0.0;
  ViolationMonitor robot_, object_;
};

}  // namespace cp::eval
