#include "eval/trial_runner.hpp"

#include <cmath>
#include <random>

#include "control/controller_factory.hpp"
#include "core/angles.hpp"
#include "core/corridor.hpp"
#include "eval/push_metrics.hpp"

namespace cp::eval {

TrialConfig::TrialConfig() { skill.goal_tolerance = kSkillStopFraction * goal_tolerance; }

namespace {

struct StartPoses {
  Pose2 robot;
  Pose2 object;
};

/// The object sits on the path's first waypoint (jittered across the path,
/// random yaw); the robot starts behind it, or beside it, facing it.
StartPoses startPoses(const Path& path, const sim::ObjectSpec& object, const TrialConfig& cfg,
                      std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> prob(0.0, 1.0);
  const Vec2 tangent = path.tangentAt(0.0);
  const Vec2 normal(-tangent.y(), tangent.x());
  StartPoses s;
  const Vec2 obj_centre = path.front() + cfg.start_jitter * unit(rng) * normal;
  const double obj_yaw = kPi * unit(rng);
  // The world places the body origin; shift it so the bounding centre lands on obj_centre.
  const Pose2 yaw_only{0, 0, obj_yaw};
  const Vec2 origin = obj_centre - yaw_only.rotateToWorld(object.bounding_centre);
  s.object = {origin.x(), origin.y(), obj_yaw};
  const double reach = cfg.world.robot_radius + object.bounding_radius + cfg.start_gap;
  const bool beside = prob(rng) < cfg.beside_fraction;
  Vec2 dir = -tangent;  // behind
  if (beside) {
    const double side = unit(rng) < 0.0 ? -1.0 : 1.0;
    const double angle = side * (cfg.beside_angle + 0.25 * unit(rng));
    dir = Pose2{0, 0, angle}.rotateToWorld(-tangent);
  } else {
    dir = Pose2{0, 0, 0.25 * unit(rng)}.rotateToWorld(-tangent);
  }
  const Vec2 robot = obj_centre + reach * dir;
  s.robot = {robot.x(), robot.y(), std::atan2(-dir.y(), -dir.x())};
  return s;
}

}  // namespace

TrialResult runTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg) {
  TrialResult res;
  res.spec = spec;
  std::mt19937_64 rng(spec.seed);
  const Path path = protocolPath(spec.path);
  const Corridor corridor(path, spec.width, cfg.world.robot_radius, object.bounding_radius);
  const Vec2 goal = path.back();
  const StartPoses start = startPoses(path, object, cfg, rng);

  sim::World world(cfg.world, object, nullptr, start.robot, start.object, spec.seed);
  std::unique_ptr<sim::SensingModel> sensing =
      cfg.sensing == "perfect" ? sim::makePerfectSensing() : sim::makeNoisySensing(cfg.noise, spec.seed ^ 0x5eedULL);
  std::unique_ptr<control::PushController> controller = control::makeController(spec.controller, cfg.skill);
  controller->reset(corridor, goal);

  PushMetrics metrics;
  metrics.update(corridor, world.robotPose().position(), cfg.world.robot_radius, world.objectCentre(),
                 object.bounding_radius);
  const double physics_per_tick = cfg.control_dt;
  control::SkillOutput out;
  double last_seen = -1e9;
  while (world.time() < cfg.time_limit) {
    const sim::Observation obs = sensing->sense(world);
    control::SkillInput in;
    in.t = world.time();
    in.robot = obs.robot;
    in.object = obs.object;
    in.object_radius = obs.object_radius;
    if (obs.object_seen && obs.robot_seen) last_seen = obs.t;
    in.object_visible = world.time() - last_seen < cfg.stale_timeout;
    out = controller->step(in);
    world.setCommand(out.cmd);
    if (cfg.record_trace) {
      TelemetryRow row;
      control::fillTelemetry(out, row);
      row.t = world.time();
      const Pose2 rp = world.robotPose();
      row.robot_x = rp.x, row.robot_y = rp.y, row.robot_yaw = rp.yaw;
      row.object_x = world.objectCentre().x(), row.object_y = world.objectCentre().y();
      row.object_r = object.bounding_radius;
      res.trace.push_back(row);
    }
    if (out.state == control::PushState::Done || out.state == control::PushState::Failed) break;
    world.step(physics_per_tick);

    metrics.update(corridor, world.robotPose().position(), cfg.world.robot_radius, world.objectCentre(),
                   object.bounding_radius);
  }
  res.time_s = world.time();
  res.final_error_m = (world.objectCentre() - goal).norm();
  res.delivered = res.final_error_m <= cfg.goal_tolerance;
  res.robot_path_m = metrics.robotPath();
  res.object_path_m = metrics.objectPath();
  res.corridor_violated = metrics.violated();
  res.max_violation_m = metrics.worstViolation();
  res.end_state = out.state == control::PushState::Done ? "done" : "failed";
  res.reason = out.state == control::PushState::Done || out.state == control::PushState::Failed
                   ? out.reason
                   : "time limit";
  return res;
}

}  // namespace cp::eval
