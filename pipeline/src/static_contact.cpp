#include "pipeline/static_contact.hpp"

#include <algorithm>

namespace cp::pipeline {

StaticContactWatch::StaticContactWatch(const OccupancyGrid& map, double robot_radius, double object_radius,
                                       double tolerance)
    : field_(map), robot_radius_(robot_radius), object_radius_(object_radius), tolerance_(tolerance) {}

void StaticContactWatch::onTick(const TickRecord& tick) {
  const TickState& s = tick.state;
  if (!s.true_robot || !s.true_object) return;  // only the simulator knows the truth
  look(s.true_robot->position(), *s.true_object);
}

void StaticContactWatch::look(const Vec2& robot, const Vec2& object) {
  deepest_ = std::max({deepest_, robot_radius_ - field_.clearance(robot), object_radius_ - field_.clearance(object)});
}

}  // namespace cp::pipeline
