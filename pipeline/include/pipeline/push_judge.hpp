#pragma once
// The judge of one push (paper Sec. VI; summary.json, trials.csv): path
// lengths of robot and object, and corridor violation. The live app, the
// simulator and the evaluation all judge through this one class.
#include "core/corridor.hpp"

namespace cp::pipeline {

/// Corridor violation of one disc. A disc that starts outside the corridor
/// (the robot behind the first waypoint of a narrow corridor) cannot be
/// blamed for where it was put: it violates once it lies further out than
/// where it started (by more than `tolerance`), or once it has been inside
/// and then crosses the edge.
class ViolationMonitor {
 public:
  explicit ViolationMonitor(double tolerance = 0.005) : tolerance_(tolerance) {}
  void update(const Corridor& corridor, const Vec2& centre, double radius);
  /// The push goes on along a new corridor (a replan around a person): the
  /// disc is judged from where it lies at the next update, as at a start.
  void restart() { started_ = false; }
  bool violated() const { return violated_; }
  double worst() const { return worst_; }  ///< deepest excursion past the edge (or past the start), m

 private:
  double tolerance_;
  bool started_ = false;
  double allowed_ = 0.0;  ///< how far out the disc may lie: where it started, until it was inside once
  bool violated_ = false;
  double worst_ = 0.0;
};

class PushJudge {
 public:
  PushJudge(const Corridor& corridor, double robot_radius, double object_radius)
      : corridor_(corridor), robot_radius_(robot_radius), object_radius_(object_radius) {}
  /// Call with the true (or best estimated) positions after every tick.
  void update(const Vec2& robot, const Vec2& object);
  /// The corridor it judges by was replaced (a replan): neither disc is
  /// blamed for lying outside the new one where the replan found it.
  void newCorridor() {
    robot_.restart();
    object_.restart();
  }
  double robotPath() const { return robot_path_; }
  double objectPath() const { return object_path_; }
  bool violated() const { return robot_.violated() || object_.violated(); }
  double worstViolation() const;

 private:
  const Corridor& corridor_;
  double robot_radius_, object_radius_;
  bool started_ = false;
  Vec2 last_robot_ = Vec2::Zero(), last_object_ = Vec2::Zero();
  double robot_path_ = 0.0, object_path_ = 0.0;
  ViolationMonitor robot_, object_;
};

}  // namespace cp::pipeline
