// World's movers: people and a second robot walking their routes as
// kinematic bodies (sim/README.md, "Movers").
#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "world_impl.hpp"

namespace cp::sim {

// Gaps from a disc of `radius` at p to the robot's surface and the
// object's footprint.
double World::Impl::robotGap(const Vec2& p, double radius) const {
  return (p - fromB2(robot->GetPosition())).norm() - params.robot_radius - radius;
}

double World::Impl::objectGap(const Vec2& p, double radius) const {
  const b2Transform& tf = object->GetTransform();
  const Pose2 pose{tf.p.x, tf.p.y, tf.q.GetAngle()};
  return footprintDistance(spec, pose.transformToLocal(p)) - radius;
}

// A person about to come within person_yield_margin of the surface of the
// robot (or the object) while that stands still, and closer than it is now,
// stands instead: real people stop for a robot standing still. They do not
// stop for a moving one (the robot must keep clear of them). After standing
// person_patience, they walk around it along its surface, on the side their
// way lies (the other side if that is blocked too), as people do; a
// standing robot never makes them walk into it.
Vec2 World::Impl::personVelocity(Mover& m, const Vec2& v) {
  m.held = false;
  if (m.spec.kind != MoverKind::Person || v.squaredNorm() == 0.0) {
    m.blocked_s = 0.0;
    return v;
  }
  const double dt = params.physics_dt;
  const double margin = params.person_yield_margin, r = m.spec.radius;
  const Vec2 now = fromB2(m.body->GetPosition());
  const bool robot_rests = fromB2(robot->GetLinearVelocity()).norm() +
                               std::abs(robot->GetAngularVelocity()) * params.robot_radius <
                           params.rest_speed;
  const bool object_rests = fromB2(object->GetLinearVelocity()).norm() +
                                std::abs(object->GetAngularVelocity()) * spec.bounding_radius <
                            params.rest_speed;
  // Which resting body a step at `vel` would come too near (0 none, 1 robot, 2 object).
  auto blocker = [&](const Vec2& vel) {
    const Vec2 next = now + vel * dt;
    auto blocks = [&](double gap_next, double gap_now) { return gap_next < margin && gap_next < gap_now; };
    if (robot_rests && blocks(robotGap(next, r), robotGap(now, r))) return 1;
    if (object_rests && blocks(objectGap(next, r), objectGap(now, r))) return 2;
    return 0;
  };
  const int first = blocker(v);
  if (first == 0) {
    // Walking around, its direct way clears and closes again on every
    // step along the surface: the patience restarts only once it is clear
    // of every resting body's margin by half as much again.
    const double clear = std::min(robot_rests ? robotGap(now, r) : 1e9, object_rests ? objectGap(now, r) : 1e9);
    if (clear > 1.5 * margin) m.blocked_s = 0.0;
    return v;
  }
  m.blocked_s += dt;
  if (m.blocked_s < params.person_patience) {
    m.held = true;
    return Vec2::Zero();
  }
  // The blocking surface's outward normal here (central differences of the gap).
  const double h = 1e-3;
  auto gap = [&](const Vec2& p) { return first == 1 ? robotGap(p, r) : objectGap(p, r); };
  Vec2 n(gap(now + Vec2(h, 0)) - gap(now - Vec2(h, 0)), gap(now + Vec2(0, h)) - gap(now - Vec2(0, h)));
  if (n.norm() < 1e-9) n = now - (first == 1 ? fromB2(robot->GetPosition()) : fromB2(object->GetWorldCenter()));
  if (n.norm() < 1e-9) n = Vec2::UnitX();
  n.normalize();
  const Vec2 left(-n.y(), n.x());
  const double speed = v.norm();
  const Vec2 sides[2] = {left.dot(v) >= 0.0 ? left : Vec2(-left), left.dot(v) >= 0.0 ? Vec2(-left) : left};
  for (const Vec2& t : sides) {
    // Along the surface, and out to the margin if it stands closer.
    const Vec2 around = speed * t + std::max(0.0, margin - gap(now)) / dt * 0.1 * n;
    if (blocker(around) == 0) return around;
  }
  m.held = true;
  return Vec2::Zero();
}

void World::Impl::moveMovers() {
  const double dt = params.physics_dt;
  for (Mover& m : movers) {
    const Vec2 v = personVelocity(m, m.route.velocity(fromB2(m.body->GetPosition()), dt));
    m.body->SetLinearVelocity(toB2(v));
  }
}

void World::Impl::advanceMovers() {
  const double dt = params.physics_dt;
  for (Mover& m : movers) m.route.advance(fromB2(m.body->GetPosition()), dt, m.held);
}

int World::addMover(const MoverSpec& spec) {
  Impl& w = *impl_;
  const std::string name = "mover " + std::to_string(w.movers.size());
  if (!(spec.radius > 0.0) || !std::isfinite(spec.radius))
    throw InputError("world: " + name + " radius must be > 0 (got " + std::to_string(spec.radius) + ")");
  if (!spec.start.allFinite()) throw InputError("world: " + name + " start is not finite");
  if (!(spec.start_delay_s >= 0.0) || !std::isfinite(spec.start_delay_s))
    throw InputError("world: " + name + " start_delay must be >= 0");
  for (std::size_t k = 0; k < spec.route.size(); ++k) {
    const MoverWaypoint& wp = spec.route[k];
    const std::string where = "world: " + name + " route[" + std::to_string(k) + "]";
    if (!wp.position.allFinite()) throw InputError(where + " position is not finite");
    if (!(wp.speed > 0.0) || !std::isfinite(wp.speed))
      throw InputError(where + " speed must be > 0 (got " + std::to_string(wp.speed) + ")");
    if (!(wp.pause_s >= 0.0) || !std::isfinite(wp.pause_s)) throw InputError(where + " pause must be >= 0");
  }
  const double robot_gap = (spec.start - fromB2(w.robot->GetPosition())).norm() - w.params.robot_radius;
  if (robot_gap < spec.radius)
    throw InputError("world: " + name + " starts on the robot (its centre " + std::to_string(robot_gap) +
                     " m from the robot's rim, radius " + std::to_string(spec.radius) + " m)");
  const b2Transform& tf = w.object->GetTransform();
  const Pose2 object_pose{tf.p.x, tf.p.y, tf.q.GetAngle()};
  const double object_gap = footprintDistance(w.spec, object_pose.transformToLocal(spec.start));
  if (object_gap < spec.radius)
    throw InputError("world: " + name + " starts on the object (its centre " + std::to_string(object_gap) +
                     " m from the footprint, radius " + std::to_string(spec.radius) + " m)");

  b2BodyDef def;
  def.type = b2_kinematicBody;
  def.position = toB2(spec.start);
  def.allowSleep = false;
  b2Body* body = w.world.CreateBody(&def);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(spec.radius);
  b2FixtureDef fd;
  fd.shape = &disc;
  // Against the robot (friction 1, see buildRobot): clothes on a bumper.
  fd.friction = 0.3f;
  body->CreateFixture(&fd);
  w.movers.push_back(Impl::Mover{spec, MoverRoute(spec), body});
  w.mover_specs.push_back(spec);
  return static_cast<int>(w.movers.size()) - 1;
}

std::vector<MoverState> World::movers() const {
  std::vector<MoverState> out;
  out.reserve(impl_->movers.size());
  for (const Impl::Mover& m : impl_->movers) {
    MoverState s;
    s.position = fromB2(m.body->GetPosition());
    s.velocity = fromB2(m.body->GetLinearVelocity());
    s.radius = m.spec.radius;
    s.kind = m.spec.kind;
    s.heading = m.route.heading();
    out.push_back(s);
  }
  return out;
}

const std::vector<MoverSpec>& World::moverSpecs() const { return impl_->mover_specs; }

void World::addMoversOf(const World& running) {
  Impl& w = *impl_;
  for (const Impl::Mover& m : running.impl_->movers) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position = m.body->GetPosition();
    def.linearVelocity = m.body->GetLinearVelocity();
    def.allowSleep = false;
    b2Body* body = w.world.CreateBody(&def);
    for (const b2Fixture* f = m.body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      b2FixtureDef fd;
      fd.shape = f->GetShape();
      fd.friction = f->GetFriction();
      body->CreateFixture(&fd);
    }
    Impl::Mover copy = m;
    copy.body = body;
    w.movers.push_back(copy);
    w.mover_specs.push_back(m.spec);
  }
}

}  // namespace cp::sim
