#include "pipeline/session_setup.hpp"

#include "core/errors.hpp"

namespace cp::pipeline {

CameraTiming cameraTiming(const Scene& scene) {
  CameraTiming t;
  if (const CameraSection* c = scene.overheadCamera()) {
    t.overhead_latency = c->latency;
    t.overhead_fps = c->sim.fps;
  }
  if (const CameraSection* c = scene.onboardCamera()) t.onboard_latency = c->latency;
  t.onboard_fps = scene.sim.onboard_fps;
  return t;
}

SessionSetup sessionSetup(const Scene& scene, const SessionOverrides& o) {
  if (!o.goal && !scene.goal) throw InputError(scene.file.string() + ": goal: missing (or pass --goal X Y)");
  SessionSetup s;
  s.skill = scene.skill;
  // Again for the scene as the mode left it (eval's goal tolerance): a member
  // the scene's controller: mapping set keeps its value, so for a scene as
  // loaded this changes nothing.
  applySceneSkillDefaults(s.skill, scene.goal_tolerance, scene.max_speed);
  s.safety = scene.robot.safety;
  s.cameras = cameraTiming(scene);

  SessionParams& sp = s.session;
  sp.goal = o.goal ? *o.goal : *scene.goal;
  sp.robot_radius = scene.robot_radius;
  sp.object_radius = o.object_radius ? o.object_radius : scene.object_radius;
  sp.goal_tolerance = scene.goal_tolerance;
  sp.stale_timeout = s.safety.state_timeout;
  sp.monitor = scene.monitor;
  sp.monitor.deceleration = s.safety.max_linear_accel;
  if (o.time_limit) sp.time_limit = *o.time_limit;
  if (o.wait_timeout) sp.wait_timeout = *o.wait_timeout;
  if (o.settle_time) sp.settle_time = *o.settle_time;
  if (o.log_states) sp.log_states = *o.log_states;
  return s;
}

}  // namespace cp::pipeline
