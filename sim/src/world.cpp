#include "sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "mover_route.hpp"
#include "sim/obstacle_rects.hpp"
#include "sim/random.hpp"
#include "sim/support_points.hpp"

namespace cp::sim {

namespace {

b2Vec2 toB2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

void requireFinitePositive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string("world parameter ") + name + " must be > 0 (got " + std::to_string(v) + ")");
}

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

// Distance from body-frame point p to the footprint (0 inside).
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

}  // namespace

void validate(const WorldParams& p) {
  requireFinitePositive(p.robot_radius, "robot_radius");
  requireFinitePositive(p.robot_mass, "robot_mass");
  requireFinitePositive(p.max_linear_accel, "max_linear_accel");
  requireFinitePositive(p.max_angular_accel, "max_angular_accel");
  requireFinitePositive(p.max_speed, "max_speed");
  requireFinitePositive(p.max_angular_speed, "max_angular_speed");
  requireFinitePositive(p.max_drive_force, "max_drive_force");
  requireFinitePositive(p.max_drive_torque, "max_drive_torque");
  requireFinitePositive(p.drive_integral_time, "drive_integral_time");
  requireFinitePositive(p.floor_friction_scale, "floor_friction_scale");
  requireFinitePositive(p.gravity, "gravity");
  requireFinitePositive(p.physics_dt, "physics_dt");
  if (p.physics_dt > 0.05) throw InputError("world parameter physics_dt must be <= 0.05 s");
  if (!(p.obstacle_friction >= 0.0) || !std::isfinite(p.obstacle_friction))
    throw InputError("world parameter obstacle_friction must be >= 0");
  if (p.max_support_points < 3) throw InputError("world parameter max_support_points must be >= 3");
  if (p.velocity_iterations < 1 || p.position_iterations < 1)
    throw InputError("world parameter velocity_iterations / position_iterations must be >= 1");
  if (!(p.odometry_scale_sigma >= 0.0) || !(p.odometry_yaw_bias_sigma >= 0.0))
    throw InputError("world parameter odometry_*_sigma must be >= 0");
  requireFinitePositive(p.distance_sensor_range, "distance_sensor_range");
  if (!(p.distance_sensor_noise >= 0.0) || !std::isfinite(p.distance_sensor_noise))
    throw InputError("world parameter distance_sensor_noise must be >= 0");
  if (!(p.person_yield_margin >= 0.0) || !std::isfinite(p.person_yield_margin))
    throw InputError("world parameter person_yield_margin must be >= 0");
  requireFinitePositive(p.rest_speed, "rest_speed");
  if (!(p.person_patience >= 0.0) || !std::isfinite(p.person_patience))
    throw InputError("world parameter person_patience must be >= 0");
}

struct World::Impl {
  WorldParams params;
  ObjectSpec spec;
  const OccupancyGrid* map = nullptr;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;     // anchor of the friction joints
  b2Body* obstacles = nullptr;  // static map rectangles
  b2Body* robot = nullptr;
  b2Body* object = nullptr;
  int obstacle_fixtures = 0;
  std::uint64_t seed = 0;

  // Movers: kinematic discs walking their routes.
  struct Mover {
    MoverSpec spec;
    MoverRoute route;
    b2Body* body = nullptr;
    bool held = false;      // this substep: a person standing for a robot at rest
    double blocked_s = 0.0;  // s its way has been blocked by a robot or object at rest
  };
  std::vector<Mover> movers;
  std::vector<MoverSpec> mover_specs;

  // Floor friction of the object.
  std::vector<std::pair<Vec2, double>> support;  // body frame, weight share
  std::vector<double> across_limit;              // N, extra friction across the easy axis per point
  Vec2 easy_axis_body = Vec2::UnitX();
  bool anisotropic = false;

  // Drive state.
  Twist2 command;
  Vec2 setpoint_lin = Vec2::Zero();  // robot frame, ramped towards the command
  double setpoint_ang = 0.0;
  Vec2 integral_lin = Vec2::Zero();  // world frame, accumulated velocity error x dt
  double integral_ang = 0.0;

  // Time.
  std::uint64_t substeps = 0;
  double requested_time = 0.0;

  // Odometry.
  std::array<double, 3> odo_scale{1.0, 1.0, 1.0};
  double odo_yaw_bias = 0.0;
  std::array<double, 7> odo{};

  void buildObstacles();
  void buildRobot(const Pose2& start);
  void buildObject(const Pose2& start);
  void substep();
  void applyAnisotropicFriction();
  void drive();
  void integrateOdometry();
  void moveMovers();
  void advanceMovers();
  Vec2 personVelocity(Mover& m, const Vec2& v);
  double robotGap(const Vec2& p, double radius) const;
  double objectGap(const Vec2& p, double radius) const;
  bool touches(const b2Body* other_of_robot) const;
};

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

void World::Impl::buildObject(const Pose2& start) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = toB2(start.position());
  def.angle = static_cast<float>(start.yaw);
  object = world.CreateBody(&def);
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
  support = dist.points;
  b2MassData md;
  md.mass = static_cast<float>(spec.mass);
  md.center = toB2(spec.com_offset);
  // Box2D wants the inertia about the body origin.
  md.I = static_cast<float>(spec.mass * (dist.inertia_per_kg_about_com + spec.com_offset.squaredNorm()));
  object->SetMassData(&md);

  const FrictionModel& f = spec.friction;
  const double mu = f.coefficient * params.floor_friction_scale;
  anisotropic = f.easy_axis_ratio < 1.0;
  easy_axis_body = Vec2(std::cos(f.easy_axis_yaw), std::sin(f.easy_axis_yaw));
  const double weight = spec.mass * params.gravity;
  for (const auto& [p, share] : support) {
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
    across_limit.push_back(limit * (1.0 - f.easy_axis_ratio));
  }
}

// Friction across the easy axis beyond the isotropic part: per point, an
// impulse that cancels at most that point's share of the across-axis momentum
// and at most the Coulomb limit x dt (so it never reverses the motion).
void World::Impl::applyAnisotropicFriction() {
  if (!anisotropic || !object->IsAwake()) return;
  const double dt = params.physics_dt;
  const Vec2 axis = fromB2(object->GetWorldVector(toB2(easy_axis_body)));
  const Vec2 across(-axis.y(), axis.x());
  const b2Vec2 across_b2 = toB2(across);
  for (std::size_t i = 0; i < support.size(); ++i) {
    const b2Vec2 wp = object->GetWorldPoint(toB2(support[i].first));
    const double v_across = across.dot(fromB2(object->GetLinearVelocityFromWorldPoint(wp)));
    const double momentum = support[i].second * spec.mass * v_across;
    const double j = -clampAbs(momentum, across_limit[i] * dt);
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

bool World::Impl::touches(const b2Body* other) const {
  for (const b2ContactEdge* e = robot->GetContactList(); e != nullptr; e = e->next)
    if (e->contact->IsTouching() && e->other == other) return true;
  return false;
}

void World::Impl::substep() {
  drive();
  applyAnisotropicFriction();
  moveMovers();
  world.Step(static_cast<float>(params.physics_dt), params.velocity_iterations, params.position_iterations);
  ++substeps;
  advanceMovers();
  integrateOdometry();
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
  w.spec = std::move(spec);
  w.map = map;
  w.world.SetAllowSleeping(true);
  w.world.SetContinuousPhysics(false);  // speeds are a few cm per substep at most
  w.buildObstacles();
  w.buildRobot(robot_start);
  w.buildObject(object_start);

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

bool World::bumperPressed() const {
  const Impl& w = *impl_;
  if (w.obstacles != nullptr && w.touches(w.obstacles)) return true;
  for (const Impl::Mover& m : w.movers)
    if (w.touches(m.body)) return true;
  return false;
}

bool World::bumper() const { return bumperPressed(); }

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

namespace {

// The first fixture along a ray that is not the robot's.
class NearestHit : public b2RayCastCallback {
 public:
  explicit NearestHit(const b2Body* skip) : skip_(skip) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2& normal, float fraction) override {
    if (fixture->GetBody() == skip_) return -1.0f;  // ignore, go on
    hit = true;
    this->fraction = fraction;
    this->normal = normal;
    polygon = fixture->GetType() == b2Shape::e_polygon;
    return fraction;  // clip the ray here: only nearer hits follow
  }
  bool hit = false;
  float fraction = 1.0f;
  b2Vec2 normal{0.0f, 0.0f};
  bool polygon = false;

 private:
  const b2Body* skip_;
};

// splitmix64: the noise of one reading from (seed, substep, sensor) alone,
// so rangeReadings() is a pure function of the world's state.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

constexpr int kDistanceSensors = 9;  // the Robotino's, 40 degrees apart

}  // namespace

std::vector<cp::RangeReading> World::rangeReadings() const {
  const Impl& w = *impl_;
  const double r = w.params.robot_radius, range = w.params.distance_sensor_range;
  const Vec2 c = fromB2(w.robot->GetPosition());
  const double yaw = w.robot->GetAngle();
  std::vector<cp::RangeReading> out;
  out.reserve(kDistanceSensors);
  for (int i = 0; i < kDistanceSensors; ++i) {
    cp::RangeReading reading;
    reading.bearing = wrapAngle(i * 2.0 * kPi / kDistanceSensors);
    reading.max_range = range;
    const Vec2 u(std::cos(yaw + reading.bearing), std::sin(yaw + reading.bearing));
    // From the centre (the robot's own fixture is skipped), so something
    // already touching the rim is seen at 0 rather than missed.
    NearestHit hit(w.robot);
    w.world.RayCast(&hit, toB2(c), toB2(c + (r + range) * u));
    double d = range;
    if (hit.hit) {
      d = hit.fraction * (r + range) - r;
      // Polygons are inset by Box2D's skin (buildObstacles, buildObject):
      // the true face is that much nearer, more so at a slant.
      if (hit.polygon) d -= b2_polygonRadius / std::max(0.2, std::abs(u.dot(fromB2(hit.normal))));
      if (w.params.distance_sensor_noise > 0.0) {
        Rng rng(mix(w.seed ^ mix(w.substeps * kDistanceSensors + static_cast<std::uint64_t>(i))));
        d += rng.normal(w.params.distance_sensor_noise);
      }
      d = std::clamp(d, 0.0, range);
    }
    reading.distance = d;
    out.push_back(reading);
  }
  return out;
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

const std::vector<std::pair<Vec2, double>>& World::supportPoints() const { return impl_->support; }

}  // namespace cp::sim
