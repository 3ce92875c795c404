#include "checkworld/box2d_push_world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace cp::checkworld {

using namespace cp::control;

std::vector<ObjectSpec> standardObjects() {
  std::vector<ObjectSpec> v;
  v.push_back({"disc", false, 0.10, 0, 0, 1.0, 0.4, 0.0, 0.0});
  v.push_back({"box", true, 0, 0.10, 0.10, 1.5, 0.5, 0.0, 0.0});
  v.push_back({"long_box", true, 0, 0.15, 0.07, 1.2, 0.4, 0.0, 0.0});
  v.push_back({"offset_mass", true, 0, 0.10, 0.10, 2.0, 0.5, 0.05, 0.0});
  v.push_back({"drifting", false, 0.12, 0, 0, 1.0, 0.5, 0.0, 0.06});
  return v;
}

namespace {
b2Body* createBody(b2World& world, b2BodyType type, const Vec2& at, double angle) {
  b2BodyDef def;
  def.type = type;
  def.position.Set(static_cast<float>(at.x()), static_cast<float>(at.y()));
  def.angle = static_cast<float>(angle);
  return world.CreateBody(&def);
}
}  // namespace

std::vector<Vec2> straightPath(double length) {
  return {Vec2(0.0, 0.0), Vec2(length, 0.0)};
}

std::vector<Vec2> sinePath(double x_end) {
  std::vector<Vec2> p;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const double x = x_end * i / n;
    p.emplace_back(x, std::sin(x));
  }
  return p;
}

TrialResult runTrial(PushController& controller, const TrialSpec& spec) {
  const Path path = Path(spec.path).resampled(0.05);
  const double r_obj = spec.object.boundingRadius();
  const Corridor corridor(path, spec.width, spec.robot_radius, r_obj);
  const Vec2 goal = path.back();
  controller.reset(corridor, goal);
  // Violations are judged against the corridor extended 1 m behind the start
  // along the first tangent: the robot starts behind the object, where the
  // planned path (which starts at the object) does not reach.
  std::vector<Vec2> extended{path.front() - path.tangentAt(0.0)};
  extended.insert(extended.end(), path.points().begin(), path.points().end());
  const Corridor judge(Path(extended), spec.width, spec.robot_radius, r_obj);

  b2World world(b2Vec2(0.0f, 0.0f));
  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);

  // The object starts on the path's start, facing along the path.
  const Vec2 start = path.front();
  const Vec2 tangent = path.tangentAt(0.0);
  const double heading = std::atan2(tangent.y(), tangent.x());
  b2Body* obj = createBody(world, b2_dynamicBody, start, heading);
  b2FixtureDef fix;
  b2CircleShape circle;
  b2PolygonShape poly;
  if (spec.object.box) {
    poly.SetAsBox(static_cast<float>(spec.object.hx), static_cast<float>(spec.object.hy));
    fix.shape = &poly;
  } else {
    circle.m_radius = static_cast<float>(spec.object.radius);
    fix.shape = &circle;
  }
  fix.density = 1.0f;
  fix.friction = 0.3f;
  obj->CreateFixture(&fix);
  b2MassData md;
  obj->GetMassData(&md);
  const float scale = static_cast<float>(spec.object.mass) / md.mass;
  md.mass = static_cast<float>(spec.object.mass);
  md.I *= scale;
  md.center = b2Vec2(0.0f, static_cast<float>(spec.object.com_offset_y));
  md.I += md.mass * md.center.LengthSquared();
  obj->SetMassData(&md);

  b2FrictionJointDef fj;
  fj.bodyA = ground;
  fj.bodyB = obj;
  fj.localAnchorA = obj->GetWorldPoint(b2Vec2(0.0f, static_cast<float>(spec.object.friction_offset_y)));
  fj.localAnchorB = b2Vec2(0.0f, static_cast<float>(spec.object.friction_offset_y));
  const double normal = spec.object.mass * 9.81;
  fj.maxForce = static_cast<float>(spec.object.friction * normal);
  fj.maxTorque = static_cast<float>(spec.object.friction * normal * 0.6 * r_obj);
  fj.collideConnected = false;
  world.CreateJoint(&fj);

  // The robot starts behind the object with a seeded lateral offset.
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.noise);
  std::uniform_real_distribution<double> lateral(-0.1, 0.1);
  const Vec2 normal_dir(-tangent.y(), tangent.x());
  const Vec2 r0 = start - tangent * (spec.robot_radius + r_obj + 0.15) + normal_dir * lateral(rng);
  b2Body* robot = createBody(world, b2_kinematicBody, r0, heading);
  b2CircleShape rc;
  rc.m_radius = static_cast<float>(spec.robot_radius);
  b2FixtureDef rf;
  rf.shape = &rc;
  rf.friction = 0.3f;
  robot->CreateFixture(&rf);

  TrialResult res;
  Vec2 vel = Vec2::Zero();
  double wz = 0.0;
  const int substeps = 4;
  double sum_abs_gamma = 0.0;
  int n_gamma = 0;
  // CP_TRACE=file: one line per tick, for looking at a run by hand.
  FILE* trace = std::getenv("CP_TRACE") ? std::fopen(std::getenv("CP_TRACE"), "w") : nullptr;
  for (double t = 0.0; t < spec.max_time; t += spec.dt) {
    const b2Vec2 rp = robot->GetPosition();
    const b2Vec2 op = obj->GetPosition();
    const Vec2 robot_pos(rp.x, rp.y), obj_pos(op.x, op.y);
    const double vr = judge.violation(robot_pos, spec.robot_radius), vo = judge.violation(obj_pos, r_obj);
    res.max_robot_violation = std::max(res.max_robot_violation, vr);
    res.max_object_violation = std::max(res.max_object_violation, vo);
    if (std::max(vr, vo) > res.max_violation) {
      res.max_violation = std::max(vr, vo);
      res.violation_time = t;
    }
    SkillInput in;
    in.t = t;
    in.robot = Pose2{robot_pos.x() + noise(rng), robot_pos.y() + noise(rng), robot->GetAngle() + noise(rng)};
    in.object = Vec2(obj_pos.x() + noise(rng), obj_pos.y() + noise(rng));
    in.object_radius = r_obj;
    const SkillOutput out = controller.step(in);
    if (trace)
      std::fprintf(trace, "%.2f %.3f %.3f %.3f %.3f %.3f %.3f %.2f %.2f %.2f %.2f %.2f %.2f %s\n", t, robot_pos.x(),
                   robot_pos.y(), obj_pos.x(), obj_pos.y(), out.target.x(), out.target.y(), out.alpha, out.gamma,
                   out.mu_alpha, out.sigma_alpha, out.mu_gamma, out.psi_push, toString(out.state));
    if (std::isfinite(out.gamma)) {
      sum_abs_gamma += std::abs(out.gamma);
      ++n_gamma;
    }
    res.final_mu_gamma = out.mu_gamma;
    res.time = t;
    if (out.state == PushState::Done || out.state == PushState::Failed) {
      res.end_state = toString(out.state);
      res.reason = out.reason;
      break;
    }
    // Command (robot frame) to world, with the base's acceleration limit.
    const Pose2 truth{robot_pos.x(), robot_pos.y(), robot->GetAngle()};
    const Vec2 want = truth.rotateToWorld(Vec2(out.cmd.vx, out.cmd.vy));
    Vec2 dv = want - vel;
    const double max_dv = spec.max_accel * spec.dt;
    if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
    vel += dv;
    wz = out.cmd.wz;
    robot->SetLinearVelocity(b2Vec2(static_cast<float>(vel.x()), static_cast<float>(vel.y())));
    robot->SetAngularVelocity(static_cast<float>(wz));
    for (int k = 0; k < substeps; ++k) world.Step(static_cast<float>(spec.dt / substeps), 8, 3);
  }
  if (trace) std::fclose(trace);
  const b2Vec2 op = obj->GetPosition();
  res.final_error = (Vec2(op.x, op.y) - goal).norm();
  // Judged on the true position, not the controller's noisy view of it.
  res.delivered = res.end_state == "done" && res.final_error <= spec.goal_tolerance;
  res.violated = res.max_violation > 0.0;
  res.mean_abs_gamma = n_gamma > 0 ? sum_abs_gamma / n_gamma : 0.0;
  if (res.end_state.empty()) res.end_state = "running";
  return res;
}

}  // namespace cp::checkworld
