#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "world_impl.hpp"
#include "sim/obstacle_rects.hpp"
#include "sim/random.hpp"
#include "sim/sim_config.hpp"
#include "sim/support_points.hpp"

namespace cp::sim {

namespace {

// Box2D keeps a skin of b2_polygonRadius around every polygon; shrinking the
// polygon by it makes the collision outline the true outline (corners get a
// 1 cm rounding). Falls back to the unshrunk polygon if shrinking would
// invert it.
std::vector<Vec2> insetConvex(const std::vector<Vec2>& v, double d) {
  const std::size_t n = v.size();
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p0 = v[(i + n - 1) % n];
    const Vec2& p1 = v[i];
    const Vec2& p2 = v[(i + 1) % n];
    const Vec2 e0 = (p1 - p0).normalized(), e1 = (p2 - p1).normalized();
    const Vec2 n0(-e0.y(), e0.x()), n1(-e1.y(), e1.x());  // inward normals (CCW polygon)
    // Intersection of the two edges' lines moved inwards by d.
    const Vec2 a = p0 + d * n0, b = p1 + d * n1;
    const double den = cross2(e0, e1);
    if (std::abs(den) < 1e-12) return v;
    const double t = cross2(b - a, e1) / den;
    out[i] = a + t * e0;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (cross2(out[(i + 1) % n] - out[i], out[(i + 2) % n] - out[(i + 1) % n]) <= 0.0) return v;
  return out;
}

// A velocity loop per axis: dead-beat proportional part plus an integral part
// that removes the steady-state error under load; force clamped by traction.
Vec2 clampNorm(const Vec2& v, double max) {
  const double n = v.norm();
  return n > max ? Vec2(v * (max / n)) : v;
}

double clampAbs(double v, double max) { return std::clamp(v, -max, max); }

}  // namespace

double footprintDistance(const ObjectSpec& spec, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const ObjectPart& part : spec.parts) {
    if (part.kind == ObjectPart::Kind::Circle) {
      best = std::min(best, std::max(0.0, (p - part.centre).norm() - part.radius));
      continue;
    }
    bool inside = true;
    double d = std::numeric_limits<double>::infinity();
    const std::size_t n = part.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = part.vertices[i];
      const Vec2& b = part.vertices[(i + 1) % n];
      if (cross2(b - a, p - a) < 0.0) inside = false;
      d = std::min(d, distanceToSegment(p, a, b));
    }
    best = std::min(best, inside ? 0.0 : d);
  }
  return best;
}

// Every key within its declared range (sim_config.cpp declares each once):
// a WorldParams built in code meets the same bounds as one read from a scene.
void validate(const WorldParams& p) { checkDeclared(p, worldParamDecls(), "sim.world"); }

void World::Impl::buildObstacles() {
  b2BodyDef def;
  def.type = b2_staticBody;
  ground = world.CreateBody(&def);
  if (map == nullptr) return;
  const OccupancyGrid& g = *map;
  if (g.width <= 0 || g.height <= 0 || !(g.resolution > 0.0) ||
      g.cells.size() != static_cast<std::size_t>(g.width) * g.height)
    throw InputError("world: occupancy grid is malformed (size " + std::to_string(g.width) + "x" +
                     std::to_string(g.height) + ", " + std::to_string(g.cells.size()) + " cells)");
  def.position = toB2(g.origin.position());
  def.angle = static_cast<float>(g.origin.yaw);
  obstacles = world.CreateBody(&def);
  const double skin = b2_polygonRadius;
  auto addBox = [&](double cx, double cy, double hx, double hy) {
    b2PolygonShape box;
    const double ix = hx > 2.0 * skin ? hx - skin : 0.5 * hx;
    const double iy = hy > 2.0 * skin ? hy - skin : 0.5 * hy;
    box.SetAsBox(static_cast<float>(ix), static_cast<float>(iy), b2Vec2(float(cx), float(cy)), 0.0f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = static_cast<float>(params.obstacle_friction);
    obstacles->CreateFixture(&fd);
    ++obstacle_fixtures;
  };
  const double res = g.resolution;
  for (const CellRect& r : mergeBlockedCells(g))
    addBox(0.5 * (r.x0 + r.x1) * res, 0.5 * (r.y0 + r.y1) * res, 0.5 * (r.x1 - r.x0) * res,
           0.5 * (r.y1 - r.y0) * res);
  if (params.map_border_walls) {
    const double w = g.widthMetres(), h = g.heightMetres(), t = 0.25;
    addBox(-t, 0.5 * h, t, 0.5 * h + 2 * t);
    addBox(w + t, 0.5 * h, t, 0.5 * h + 2 * t);
    addBox(0.5 * w, -t, 0.5 * w, t);
    addBox(0.5 * w, h + t, 0.5 * w, t);
  }
}

void World::Impl::buildRobot(const Pose2& start) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = toB2(start.position());
  def.angle = static_cast<float>(start.yaw);
  def.allowSleep = false;
  def.bullet = false;
  robot = world.CreateBody(&def);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(params.robot_radius);
  b2FixtureDef fd;
  fd.shape = &disc;
  // Box2D mixes friction as sqrt(a * b): with 1 here, a contact's friction is
  // exactly the other side's value squared-rooted (see buildObject).
  fd.friction = 1.0f;
  fd.density = 1.0f;
  robot->CreateFixture(&fd);
  b2MassData md;
  md.mass = static_cast<float>(params.robot_mass);
  md.center.SetZero();
  md.I = static_cast<float>(0.5 * params.robot_mass * params.robot_radius * params.robot_radius);
  robot->SetMassData(&md);
}

World::Impl::Body World::Impl::buildObject(const ObjectSpec& spec, const Pose2& start) {
  Body b;
  b.spec = spec;
  b.last = start.position();
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = toB2(start.position());
  def.angle = static_cast<float>(start.yaw);
  b2Body* object = world.CreateBody(&def);
  b.body = object;
  for (const ObjectPart& part : spec.parts) {
    b2FixtureDef fd;
    // sqrt(1 * c^2) = c against the robot (see buildRobot).
    fd.friction = static_cast<float>(spec.contact_friction * spec.contact_friction);
    fd.density = 1.0f;
    if (part.kind == ObjectPart::Kind::Circle) {
      b2CircleShape c;
      c.m_p = toB2(part.centre);
      c.m_radius = static_cast<float>(part.radius);
      fd.shape = &c;
      object->CreateFixture(&fd);
    } else {
      const std::vector<Vec2> core = insetConvex(part.vertices, b2_polygonRadius);
      b2Vec2 pts[b2_maxPolygonVertices];
      for (std::size_t i = 0; i < core.size(); ++i) pts[i] = toB2(core[i]);
      b2PolygonShape poly;
      // Set() computes the convex hull; the part was validated as strictly
      // convex, so the hull must keep every vertex.
      poly.Set(pts, static_cast<int32>(core.size()));
      if (poly.m_count != static_cast<int32>(core.size()))
        throw InputError("object '" + spec.name + "': a polygon part is degenerate for the physics engine");
      fd.shape = &poly;
      object->CreateFixture(&fd);
    }
  }

  const SupportDistribution dist = computeSupportPoints(spec, params.max_support_points);
  b.support = dist.points;
  b2MassData md;
  md.mass = static_cast<float>(spec.mass);
  md.center = toB2(spec.com_offset);
  // Box2D wants the inertia about the body origin.
  md.I = static_cast<float>(spec.mass * (dist.inertia_per_kg_about_com + spec.com_offset.squaredNorm()));
  object->SetMassData(&md);

  const FrictionModel& f = spec.friction;
  const double mu = f.coefficient * params.floor_friction_scale;
  b.anisotropic = f.easy_axis_ratio < 1.0;
  b.easy_axis_body = Vec2(std::cos(f.easy_axis_yaw), std::sin(f.easy_axis_yaw));
  const double weight = spec.mass * params.gravity;
  for (const auto& [p, share] : b.support) {
    double scale = 1.0;
    for (const FrictionPatch& patch : f.patches)
      if ((p - patch.centre).norm() <= patch.radius) scale *= patch.scale;
    const double limit = mu * scale * share * weight;  // N, full Coulomb limit at this point
    b2FrictionJointDef jd;
    jd.bodyA = ground;
    jd.bodyB = object;
    jd.localAnchorA = object->GetWorldPoint(toB2(p));
    jd.localAnchorB = toB2(p);
    jd.maxForce = static_cast<float>(limit * f.easy_axis_ratio);
    jd.maxTorque = 0.0f;
    jd.collideConnected = false;
    world.CreateJoint(&jd);
    b.across_limit.push_back(limit * (1.0 - f.easy_axis_ratio));
  }
  return b;
}

// Friction across the easy axis beyond the isotropic part: per point, an
// impulse that cancels at most that point's share of the across-axis momentum
// and at most the Coulomb limit x dt (so it never reverses the motion).
void World::Impl::applyAnisotropicFriction(Body& b) {
  b2Body* object = b.body;
  if (!b.anisotropic || b.removed || !object->IsAwake()) return;
  const double dt = params.physics_dt;
  const std::vector<std::pair<Vec2, double>>& support = b.support;
  const Vec2 axis = fromB2(object->GetWorldVector(toB2(b.easy_axis_body)));
  const Vec2 across(-axis.y(), axis.x());
  const b2Vec2 across_b2 = toB2(across);
  for (std::size_t i = 0; i < support.size(); ++i) {
    const b2Vec2 wp = object->GetWorldPoint(toB2(support[i].first));
    const double v_across = across.dot(fromB2(object->GetLinearVelocityFromWorldPoint(wp)));
    const double momentum = support[i].second * b.spec.mass * v_across;
    const double j = -clampAbs(momentum, b.across_limit[i] * dt);
    object->ApplyLinearImpulse(static_cast<float>(j) * across_b2, wp, false);
  }
}

void World::Impl::drive() {
  const double dt = params.physics_dt;
  // Wheel-speed setpoints ramp towards the command within the accel limits.
  const Vec2 cmd_lin(command.vx, command.vy);
  setpoint_lin += clampNorm(cmd_lin - setpoint_lin, params.max_linear_accel * dt);
  setpoint_ang += clampAbs(command.wz - setpoint_ang, params.max_angular_accel * dt);

  const double yaw = robot->GetAngle();
  const Pose2 frame{0.0, 0.0, yaw};
  const Vec2 target = frame.rotateToWorld(setpoint_lin);
  const Vec2 err = target - fromB2(robot->GetLinearVelocity());
  const double m = params.robot_mass;
  const double ki = dt / params.drive_integral_time;
  integral_lin += err;
  Vec2 force = (m / dt) * (err + ki * integral_lin);
  if (force.norm() > params.max_drive_force) {
    force = clampNorm(force, params.max_drive_force);
    integral_lin -= err;  // anti-windup: do not integrate while saturated
  }
  robot->ApplyForceToCenter(toB2(force), true);

  const double inertia = robot->GetInertia();
  const double err_w = setpoint_ang - robot->GetAngularVelocity();
  integral_ang += err_w;
  double torque = (inertia / dt) * (err_w + ki * integral_ang);
  if (std::abs(torque) > params.max_drive_torque) {
    torque = clampAbs(torque, params.max_drive_torque);
    integral_ang -= err_w;
  }
  robot->ApplyTorque(static_cast<float>(torque), true);
}

void World::Impl::integrateOdometry() {
  const double dt = params.physics_dt;
  const Pose2 frame{0.0, 0.0, robot->GetAngle()};
  const Vec2 v = frame.rotateToLocal(fromB2(robot->GetLinearVelocity()));
  const double vx = v.x() * odo_scale[0], vy = v.y() * odo_scale[1];
  const double w = robot->GetAngularVelocity() * odo_scale[2] + odo_yaw_bias;
  const double mid_yaw = odo[2] + 0.5 * w * dt;
  odo[0] += (std::cos(mid_yaw) * vx - std::sin(mid_yaw) * vy) * dt;
  odo[1] += (std::sin(mid_yaw) * vx + std::cos(mid_yaw) * vy) * dt;
  odo[2] = wrapAngle(odo[2] + w * dt);
  odo[3] = vx;
  odo[4] = vy;
  odo[5] = w;
  odo[6] += 1.0;
}

// The paths of the robot and of every object in the room (the interaction
// effort of a tidy run weighs each by its mass).
void World::Impl::trackPaths() {
  const Vec2 r = fromB2(robot->GetPosition());
  robot_path += (r - robot_last).norm();
  robot_last = r;
  for (Body& b : bodies) {
    if (b.removed) continue;
    const Vec2 p = fromB2(b.body->GetPosition());
    b.path += (p - b.last).norm();
    b.last = p;
  }
}

const World::Impl::Body& World::Impl::at(int i) const {
  if (i < 0 || i >= static_cast<int>(bodies.size()))
    throw InputError("world: no object " + std::to_string(i) + " (the room holds " + std::to_string(bodies.size()) +
                     ")");
  return bodies[static_cast<std::size_t>(i)];
}

void World::Impl::substep() {
  drive();
  for (Body& b : bodies) applyAnisotropicFriction(b);
  moveMovers();
  world.Step(static_cast<float>(params.physics_dt), params.velocity_iterations, params.position_iterations);
  ++substeps;
  advanceMovers();
  integrateOdometry();
  trackPaths();
}

World::World(const WorldParams& params, const ObjectSpec& object, const OccupancyGrid* map, const Pose2& robot_start,
             const Pose2& object_start, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  validate(params);
  if (!isFinite(robot_start)) throw InputError("world: robot start pose is not finite");
  if (!isFinite(object_start)) throw InputError("world: object start pose is not finite");
  ObjectSpec spec = object;
  finalizeObjectSpec(spec, "object '" + object.name + "'");
  // Overlapping starts would make Box2D push the bodies apart violently.
  const double clearance = footprintDistance(spec, object_start.transformToLocal(robot_start.position()));
  if (clearance < params.robot_radius - 1e-3)
    throw InputError("world: the robot's start overlaps the object '" + spec.name + "' (robot centre " +
                     std::to_string(clearance) + " m from its footprint, radius " +
                     std::to_string(params.robot_radius) + " m)");
  Impl& w = *impl_;
  w.params = params;
  w.seed = seed;
  w.map = map;
  w.world.SetAllowSleeping(true);
  w.world.SetContinuousPhysics(false);  // speeds are a few cm per substep at most
  w.buildObstacles();
  w.buildRobot(robot_start);
  w.robot_last = robot_start.position();
  w.bodies.push_back(w.buildObject(spec, object_start));
  w.object = w.bodies.front().body;
  w.spec = std::move(spec);

  Rng rng(seed);
  for (double& s : w.odo_scale) s = 1.0 + rng.normal(params.odometry_scale_sigma);
  w.odo_yaw_bias = rng.normal(params.odometry_yaw_bias_sigma);
  if (!params.odometry_starts_at_zero) {
    w.odo[0] = robot_start.x;
    w.odo[1] = robot_start.y;
    w.odo[2] = wrapAngle(robot_start.yaw);
  }
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::setCommand(const Twist2& cmd) {
  Twist2 c = isFinite(cmd) ? cmd : Twist2{};
  const Vec2 lin = clampNorm(Vec2(c.vx, c.vy), impl_->params.max_speed);
  c.vx = lin.x();
  c.vy = lin.y();
  c.wz = clampAbs(c.wz, impl_->params.max_angular_speed);
  impl_->command = c;
}

void World::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  Impl& w = *impl_;
  w.requested_time += dt;
  const auto target = static_cast<std::uint64_t>(std::llround(w.requested_time / w.params.physics_dt));
  while (w.substeps < target) w.substep();
}

double World::time() const { return static_cast<double>(impl_->substeps) * impl_->params.physics_dt; }

Pose2 World::robotPose() const {
  const b2Vec2 p = impl_->robot->GetPosition();
  return {p.x, p.y, wrapAngle(impl_->robot->GetAngle())};
}

Twist2 World::robotVelocity() const {
  const Pose2 frame{0.0, 0.0, impl_->robot->GetAngle()};
  const Vec2 v = frame.rotateToLocal(fromB2(impl_->robot->GetLinearVelocity()));
  return {v.x(), v.y(), impl_->robot->GetAngularVelocity()};
}

Twist2 World::command() const { return impl_->command; }

Pose2 World::objectPose() const {
  const b2Vec2 p = impl_->object->GetPosition();
  return {p.x, p.y, wrapAngle(impl_->object->GetAngle())};
}

Vec2 World::objectCentre() const {
  return fromB2(impl_->object->GetWorldPoint(toB2(impl_->spec.bounding_centre)));
}

double World::objectRadius() const { return impl_->spec.bounding_radius; }

Twist2 World::objectVelocityWorld() const {
  const b2Body* o = impl_->object;
  const b2Vec2 v = o->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f));
  return {v.x, v.y, o->GetAngularVelocity()};
}

std::array<double, 7> World::odometry() const { return impl_->odo; }

bool World::robotObjectContact() const {
  for (const b2ContactEdge* e = impl_->robot->GetContactList(); e != nullptr; e = e->next)
    if (e->contact->IsTouching() && e->other == impl_->object) return true;
  return false;
}

bool World::objectObstacleContact() const {
  for (const b2ContactEdge* e = impl_->object->GetContactList(); e != nullptr; e = e->next)
    if (e->contact->IsTouching() && e->other == impl_->obstacles) return true;
  return false;
}

const ObjectSpec& World::object() const { return impl_->spec; }
const WorldParams& World::params() const { return impl_->params; }
const OccupancyGrid* World::map() const { return impl_->map; }

void World::setObjectVelocity(const Vec2& v_world, double yaw_rate) {
  b2Body* o = impl_->object;
  // Box2D stores the centre-of-mass velocity: v_com = v_origin + w x (com - origin).
  const Vec2 r = fromB2(o->GetWorldCenter() - o->GetPosition());
  const Vec2 v_com = v_world + yaw_rate * Vec2(-r.y(), r.x());
  o->SetAwake(true);
  o->SetLinearVelocity(toB2(v_com));
  o->SetAngularVelocity(static_cast<float>(yaw_rate));
}

void World::setObjectPose(const Pose2& pose) {
  if (!isFinite(pose)) throw InputError("world: object pose is not finite");
  impl_->object->SetTransform(toB2(pose.position()), static_cast<float>(pose.yaw));
  impl_->object->SetAwake(true);
}

void World::setRobotVelocity(const Twist2& v) {
  const Twist2 c = isFinite(v) ? v : Twist2{};
  Impl& w = *impl_;
  const Pose2 frame{0.0, 0.0, w.robot->GetAngle()};
  w.robot->SetLinearVelocity(toB2(frame.rotateToWorld(Vec2(c.vx, c.vy))));
  w.robot->SetAngularVelocity(static_cast<float>(c.wz));
  w.setpoint_lin = Vec2(c.vx, c.vy);
  w.setpoint_ang = c.wz;
  w.integral_lin = Vec2::Zero();
  w.integral_ang = 0.0;
}

int World::obstacleFixtureCount() const { return impl_->obstacle_fixtures; }

const std::vector<std::pair<Vec2, double>>& World::supportPoints() const {
  return impl_->bodies[static_cast<std::size_t>(impl_->pushed)].support;
}

}  // namespace cp::sim
