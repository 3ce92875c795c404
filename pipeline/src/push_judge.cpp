#include "pipeline/push_judge.hpp"

#include <algorithm>

namespace cp::pipeline {

void ViolationMonitor::update(const Corridor& c, const Vec2& p, double r) {
  if (!isFinite(p)) return;
  const double v = c.violation(p, r);  // > 0: that far past the edge
  if (!started_) {
    started_ = true;
    allowed_ = std::max(0.0, v);
  }
  if (v <= 0.0) allowed_ = 0.0;  // inside once: from now on the edge is the limit
  const double excess = v - allowed_;
  if (excess > (allowed_ > 0.0 ? tolerance_ : 0.0)) {
    violated_ = true;
    worst_ = std::max(worst_, excess);
  }
}

void PushJudge::update(const Vec2& robot, const Vec2& object) {
  if (!isFinite(robot) || !isFinite(object)) return;
  if (started_) {
    robot_path_ += (robot - last_robot_).norm();
    object_path_ += (object - last_object_).norm();
  }
  started_ = true;
  last_robot_ = robot;
  last_object_ = object;
  robot_.update(corridor_, robot, robot_radius_);
  object_.update(corridor_, object, object_radius_);
}

double PushJudge::worstViolation() const { return std::max(robot_.worst(), object_.worst()); }

}  // namespace cp::pipeline
