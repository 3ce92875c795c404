#include "pipeline/static_contact.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace cp::pipeline {

namespace {

sim::ObjectSpec discModel(double radius) {
  sim::ObjectSpec disc;
  disc.name = "disc";
  disc.parts = {sim::makeCirclePart(radius)};
  disc.bounding_radius = radius;
  return disc;
}

}  // namespace

double footprintReach(const planning::ClearanceField& field, const sim::ObjectSpec& object, const Vec2& centre,
                      double yaw, Vec2* deepest) {
  // Body frame -> world: the bounding-circle centre is where `centre` is.
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto world = [&](const Vec2& body) {
    const Vec2 d = body - object.bounding_centre;
    return Vec2(centre.x() + c * d.x() - s * d.y(), centre.y() + s * d.x() + c * d.y());
  };
  double best = -1e300;
  Vec2 best_point = centre;
  auto consider = [&](double reach, const Vec2& p) {
    if (reach > best) best = reach, best_point = p;
  };
  // A quarter cell between samples: a face flush at 1 cm is told from one
  // at 2 cm, and a column's corner cannot slip between two samples by more
  // than a sixteenth of a cell.
  const double step = 0.25 * field.grid().resolution;
  for (const sim::ObjectPart& part : object.parts) {
    if (part.kind == sim::ObjectPart::Kind::Circle) {
      const Vec2 at = world(part.centre);
      consider(part.radius - field.clearance(at), at - part.radius * field.gradient(at));
      continue;
    }
    const std::size_t n = part.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = world(part.vertices[k]), b = world(part.vertices[(k + 1) % n]);
      const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int j = 0; j < samples; ++j) {
        const Vec2 p = a + (b - a) * (static_cast<double>(j) / samples);
        consider(-field.clearance(p), p);
      }
    }
  }
  if (deepest) *deepest = best_point;
  return best;
}

StaticContactWatch::StaticContactWatch(const OccupancyGrid& map, double robot_radius, const sim::ObjectSpec& object,
                                       double tolerance)
    : field_(map), robot_radius_(robot_radius), object_model_(object), tolerance_(tolerance) {}

StaticContactWatch::StaticContactWatch(const OccupancyGrid& map, double robot_radius, double object_radius,
                                       double tolerance)
    : StaticContactWatch(map, robot_radius, discModel(object_radius), tolerance) {}

void StaticContactWatch::onTick(const TickRecord& tick) {
  const TickState& s = tick.state;
  if (!s.true_robot || !s.true_object) return;  // only the simulator knows the truth
  look(s.true_robot->position(), *s.true_object, s.true_object_yaw.value_or(0.0));
}

void StaticContactWatch::look(const Vec2& robot, const Vec2& object, double object_yaw) {
  auto deeper = [](Reach& r, double depth, const Vec2& at, const Vec2& point) {
    if (depth > r.depth) r = {depth, at, point};
  };
  auto discReach = [&](double radius, const Vec2& at) {
    return std::pair(radius - field_.clearance(at), Vec2(at - radius * field_.gradient(at)));
  };
  const auto [robot_depth, robot_point] = discReach(robot_radius_, robot);
  deeper(robot_, robot_depth, robot, robot_point);
  const auto [circle_depth, circle_point] = discReach(object_model_.bounding_radius, object);
  deeper(circle_, circle_depth, object, circle_point);
  Vec2 point;
  const double depth = footprintReach(field_, object_model_, object, object_yaw, &point);
  deeper(object_, depth, object, point);
}

std::string StaticContactWatch::describe() const {
  if (robot_.depth >= object_.depth)
    return fmt::format("the robot's disc {:.3f} m at ({:.2f}, {:.2f})", robot_.depth, robot_.at.x(), robot_.at.y());
  return fmt::format("the object's footprint {:.3f} m at ({:.2f}, {:.2f}), centre ({:.2f}, {:.2f})", object_.depth,
                     object_.point.x(), object_.point.y(), object_.at.x(), object_.at.y());
}

}  // namespace cp::pipeline
