#include "pipeline/static_contact.hpp"

#include <fmt/format.h>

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
  auto deeper = [](Reach& r, double depth, const Vec2& at) {
    if (depth > r.depth) r = {depth, at};
  };
  deeper(robot_, robot_radius_ - field_.clearance(robot), robot);
  deeper(object_, object_radius_ - field_.clearance(object), object);
}

std::string StaticContactWatch::describe() const {
  const bool robot = robot_.depth >= object_.depth;
  const Reach& r = robot ? robot_ : object_;
  return fmt::format("the {} disc {:.3f} m at ({:.2f}, {:.2f})", robot ? "robot's" : "object's", r.depth, r.at.x(),
                     r.at.y());
}

}  // namespace cp::pipeline
