#include "eval/push_metrics.hpp"

#include <algorithm>

namespace cp::eval {

void ViolationMonitor::update(const Corridor& c, const Vec2& p, double r) {
  if (!isFinite(p)) return;
  const double v = c.violation(p, r);
  if (v <= 0.0) inside_once_ = true;
  if (inside_once_ && v > 0.0) {
    violated_ = true;
    worst_ = std::max(worst_, v);
  }
}

void PushMetrics::update(const Corridor& c, const Vec2& robot, double rr, const Vec2& object, double ro) {
  if (!isFinite(robot) || !isFinite(object)) return;
  if (started_) {
    robot_path_ += (robot - last_robot_).norm();
    object_path_ += (object - last_object_).norm();
  }
  started_ = true;
  last_robot_ = robot;
  last_object_ = object;
  robot_.update(c, robot, rr);
  object_.update(c, object, ro);
}

double PushMetrics::worstViolation() const { return std::max(robot_.worst(), object_.worst()); }

}  // namespace cp::eval
