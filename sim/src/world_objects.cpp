// World's further objects (a room to tidy): adding, reading by index, the
// pushed object, taking a delivered one away, and the paths for the effort.
#include <cmath>
#include <string>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "world_impl.hpp"

namespace cp::sim {

int World::addObject(const ObjectSpec& object, const Pose2& pose) {
  Impl& w = *impl_;
  const int index = static_cast<int>(w.bodies.size());
  const std::string name = "object " + std::to_string(index) + " '" + object.name + "'";
  if (!isFinite(pose)) throw InputError("world: " + name + ": pose is not finite");
  ObjectSpec spec = object;
  finalizeObjectSpec(spec, name);
  // Overlapping bodies would be pushed apart violently by Box2D.
  const Vec2 centre = pose.transformToWorld(spec.bounding_centre);
  const double robot_gap = (centre - fromB2(w.robot->GetPosition())).norm() - spec.bounding_radius;
  if (robot_gap < w.params.robot_radius - 1e-3)
    throw InputError("world: " + name + " overlaps the robot (its centre " + std::to_string(robot_gap) +
                     " m from the robot's, radius " + std::to_string(w.params.robot_radius) + " m)");
  for (int j = 0; j < index; ++j) {
    if (w.bodies[static_cast<std::size_t>(j)].removed) continue;
    const double gap = (centre - objectCentre(j)).norm() - spec.bounding_radius - objectRadius(j);
    if (gap < -1e-3)
      throw InputError("world: " + name + " overlaps object " + std::to_string(j) + " (bounding circles " +
                       std::to_string(-gap) + " m into each other)");
  }
  w.bodies.push_back(w.buildObject(spec, pose));
  return index;
}

int World::objectCount() const { return static_cast<int>(impl_->bodies.size()); }

Pose2 World::objectPose(int i) const {
  const b2Body* b = impl_->at(i).body;
  return {b->GetPosition().x, b->GetPosition().y, wrapAngle(b->GetAngle())};
}

Vec2 World::objectCentre(int i) const {
  const Impl::Body& b = impl_->at(i);
  return fromB2(b.body->GetWorldPoint(toB2(b.spec.bounding_centre)));
}

double World::objectRadius(int i) const { return impl_->at(i).spec.bounding_radius; }
const ObjectSpec& World::object(int i) const { return impl_->at(i).spec; }
double World::objectPath(int i) const { return impl_->at(i).path; }
double World::robotPath() const { return impl_->robot_path; }

void World::setPushedObject(int i) {
  Impl& w = *impl_;
  const Impl::Body& b = w.at(i);
  w.pushed = i;
  w.object = b.body;
  w.spec = b.spec;
}

int World::pushedObject() const { return impl_->pushed; }

void World::removeObject(int i) {
  Impl& w = *impl_;
  w.at(i);
  Impl::Body& b = w.bodies[static_cast<std::size_t>(i)];
  b.removed = true;
  b.body->SetEnabled(false);
}

bool World::objectRemoved(int i) const { return impl_->at(i).removed; }

}  // namespace cp::sim
