#include "eval/trial_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "control/controller_factory.hpp"
#include "core/angles.hpp"
#include "core/corridor.hpp"
#include "eval/mover_scenarios.hpp"
#include "eval/oracle_controller.hpp"
#include "eval/oracle_trial.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/push_judge.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_setup.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"

namespace cp::eval {

TrialConfig::TrialConfig() { pipeline::applySceneSkillDefaults(scene.skill, scene.goal_tolerance, scene.max_speed); }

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
  s.object = pipeline::bodyOriginFor(object, {obj_centre.x(), obj_centre.y(), obj_yaw});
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

/// How far the estimates were from the truth, tick by tick.
struct EstimateProbe : pipeline::SessionObserver {
  double robot_sum = 0, object_sum = 0, object_age_sum = 0;
  long robot_n = 0, object_n = 0;
  void onTick(const pipeline::TickRecord& t) override {
    const pipeline::TickState& st = t.state;
    if (st.robot_ok && st.true_robot) robot_sum += (st.robot.position() - st.true_robot->position()).norm(), ++robot_n;
    if (st.object_ok && st.true_object) {
      object_sum += (st.object - *st.true_object).norm(), ++object_n;
      object_age_sum += st.object_age;
    }
  }
};

/// The object's disc alone against the corridor, with the judge's own
/// monitor (pipeline/push_judge.hpp), on the true position of every push tick.
class ObjectOnlyJudge : public pipeline::SessionObserver {
 public:
  void onPlan(const pipeline::PlanInfo& plan) override {
    corridor_ = plan.corridor;
    radius_ = plan.object_radius;
  }
  void onTick(const pipeline::TickRecord& tick) override {
    if (tick.out) look(tick.state.true_object.value_or(tick.state.object));
  }
  void look(const Vec2& object) {
    if (corridor_) monitor_.update(*corridor_, object, radius_);
  }
  bool violated() const { return monitor_.violated(); }

 private:
  std::optional<Corridor> corridor_;
  double radius_ = 0.0;
  pipeline::ViolationMonitor monitor_;
};

/// The true contacts and clearance (sim::MoverContactTally), every tick.
class MoverContacts : public pipeline::SessionObserver {
 public:
  MoverContacts(const sim::World& world, double robot_radius, double object_radius)
      : tally(robot_radius, object_radius), world_(world) {}
  void onTick(const pipeline::TickRecord&) override { tally.update(world_); }
  sim::MoverContactTally tally;

 private:
  const sim::World& world_;
};

}  // namespace

pipeline::SessionSetup trialSessionSetup(const Path& path, const sim::ObjectSpec& object, const TrialConfig& cfg) {
  // The session as `sim` builds it from the same scene (pipeline::sessionSetup),
  // and then only what the protocol decides for a trial:
  //  - its plan: the goal is the protocol path's end, and the corridor is
  //    built around that path for the object's true bounding radius, so the
  //    corridor the robot keeps and the judge's are the same in every trial
  //    (a perceived radius would move its edges from trial to trial);
  //  - its world: the robot disc the session guards is the world's
  //    (eval.world.robot_radius, by default the scene's robot.radius);
  //  - its limits: eval's time limit (240 s, the paper's protocol), a 5 s
  //    wait for the first fix (robot and object are in view from the first
  //    tick: a longer wait only costs CPU when the perception fails) and no
  //    state log (thousands of trials).
  pipeline::SessionOverrides overrides;
  overrides.goal = path.back();
  overrides.object_radius = object.bounding_radius;
  overrides.time_limit = cfg.time_limit;
  overrides.wait_timeout = 5.0;
  overrides.settle_time = cfg.settle_time;
  overrides.log_states = false;
  pipeline::SessionSetup setup = pipeline::sessionSetup(cfg.scene, overrides);
  setup.session.robot_radius = cfg.world.robot_radius;
  return setup;
}

TrialResult runTrial(const TrialSpec& spec, const sim::ObjectSpec& object, const TrialConfig& cfg) {
  // The oracle runs whole policies on copies of this very trial and keeps the best (eval/oracle_trial.hpp).
  if (spec.controller == kOracleName) return runOracleTrial(spec, object, cfg);
  TrialResult res;
  res.spec = spec;
  std::mt19937_64 rng(spec.seed);
  const Path path = protocolPath(spec.path);
  const Corridor corridor(path, spec.width, cfg.world.robot_radius, object.bounding_radius);
  const StartPoses start = startPoses(path, object, cfg, rng);

  sim::World world(cfg.world, object, nullptr, start.robot, start.object, spec.seed);
  if (!cfg.movers.empty()) {
    MoverScenario sc = drawMoverScenario(cfg.movers, path, spec.width, spec.seed);
    res.movers_kind = sc.kind;
    for (const sim::MoverSpec& m : sc.movers) world.addMover(m);
  }
  const pipeline::SessionSetup setup = trialSessionSetup(path, object, cfg);
  auto driver = pipeline::worldDriver(world);
  robot_io::SafetyLayer safety(*driver, setup.safety);

  std::unique_ptr<pipeline::SimStateSource> source;
  VisionRig rig;
  if (cfg.sensing == "vision") {
    rig = makeVisionRig(path, object, cfg.vision, setup.cameras, cfg.world.robot_radius, spec.seed);
    source = std::make_unique<pipeline::SimStateSource>(world, cfg.control_dt, rig.overhead.get(), rig.onboard.get(),
                                                        *rig.tracker);
    // Each camera's frames reach the tracker its latency after exposure, each
    // at its rate, as in `sim`.
    source->setOnboardRate(rig.timing.onboard_fps);
    source->setLatency(rig.timing.overhead_latency, rig.timing.onboard_latency);
    if (rig.overhead) source->setFixedTiming(0, rig.timing.overhead_latency, rig.timing.overhead_fps);
  } else {
    source = std::make_unique<pipeline::SimStateSource>(
        world, cfg.control_dt,
        cfg.sensing == "perfect" ? sim::makePerfectSensing() : sim::makeNoisySensing(cfg.noise, spec.seed ^ 0x5eedULL));
  }
  control::SkillParams skill = setup.skill;
  // The camera on the robot keeps the object in view, as a scene's does
  // (pipeline::loadScene): the rig's camera, the embedded one when the scene has none.
  if (rig.onboard) pipeline::applyOnboardSkillDefault(skill, rig.onboard->intrinsics());
  // The oracle reads this world's truth (eval/oracle_controller.hpp); the others see only the sensing.
  std::unique_ptr<control::PushController> controller =
      makeTrialController(spec.controller, skill, world, object, setup.session.goal_tolerance);

  pipeline::PushSession session(setup.session, pipeline::fixedCorridor(corridor, cfg.world.robot_radius), *controller, safety);
  pipeline::TraceCollector trace;
  if (cfg.record_trace) session.addObserver(&trace);
  ObjectOnlyJudge object_judge;
  session.addObserver(&object_judge);
  EstimateProbe probe;
  session.addObserver(&probe);
  MoverContacts contacts(world, cfg.world.robot_radius, object.bounding_radius);
  if (!cfg.movers.empty()) session.addObserver(&contacts);
  const pipeline::SessionResult r = session.run(*source);
  object_judge.look(world.objectCentre());  // the judge's last look, after the settle

  res.time_s = r.time_s;
  res.final_error_m = r.final_error_m;
  res.delivered = r.delivered;
  res.robot_path_m = r.robot_path_m;
  res.object_path_m = r.object_path_m;
  res.corridor_violated = r.corridor_violated;
  res.max_violation_m = r.max_violation_m;
  res.object_violated = object_judge.violated();
  res.end_state = r.end_state;
  res.reason = r.reason;
  if (probe.robot_n) res.robot_estimate_error_m = probe.robot_sum / probe.robot_n;
  if (probe.object_n) {
    res.object_estimate_error_m = probe.object_sum / probe.object_n;
    res.object_estimate_age_s = probe.object_age_sum / probe.object_n;
  }
  if (cfg.record_trace) res.trace = std::move(trace.rows);
  if (!cfg.movers.empty()) {
    res.contacts = contacts.tally.contacts();
    if (std::isfinite(contacts.tally.minGap())) res.min_clearance_m = contacts.tally.minGap();
  }
  res.time_stopped_s = r.time_stopped_s;
  res.replans = r.replans;
  return res;
}

}  // namespace cp::eval
