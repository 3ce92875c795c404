#include "vision_push_harness.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "control/controller_factory.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/session_setup.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "planning/planner.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::pipeline::testing {

void ErrorStats::add(double e) {
  sum += e;
  sum2 += e * e;
  max = std::max(max, e);
  ++n;
}

double ErrorStats::rms() const { return n ? std::sqrt(sum2 / n) : 1e9; }

namespace {

// One estimate's error on this tick (`error` of a TickState: nullopt where it
// is not valid): always into `all`; into `common` and each shadow's own only
// on the ticks where every shadow's estimate is valid too, so that they are
// compared on one set of instants.
template <class Error>
void addErrors(const TickState& st, const std::vector<const VisionTracker*>& shadows, Error error, ErrorStats& all,
               ErrorStats& common, std::vector<ErrorStats>& per_shadow) {
  const std::optional<double> e = error(st);
  if (!e) return;
  all.add(*e);
  per_shadow.resize(shadows.size());
  std::vector<double> es;
  for (const VisionTracker* s : shadows) {
    TickState sst;
    s->refresh(st.t, sst);
    sst.true_object = st.true_object;
    sst.true_robot = st.true_robot;
    const std::optional<double> se = error(sst);
    if (!se) return;
    es.push_back(*se);
  }
  common.add(*e);
  for (std::size_t i = 0; i < es.size(); ++i) per_shadow[i].add(es[i]);
}

}  // namespace

void PushProbe::onTick(const TickRecord& t) {
  const TickState& st = t.state;
  addErrors(
      st, shadows,
      [](const TickState& s) -> std::optional<double> {
        if (!s.object_ok || !s.true_object) return std::nullopt;
        return (s.object - *s.true_object).norm();
      },
      object_error, common, shadow_error);
  addErrors(
      st, shadows,
      [](const TickState& s) -> std::optional<double> {
        if (!s.robot_ok || !s.true_robot) return std::nullopt;
        return (s.robot.position() - s.true_robot->position()).norm();
      },
      robot_error, common_robot, shadow_robot_error);
  if (t.out && first_relocate < 0 && t.out->state == control::PushState::Relocate)
    first_relocate = st.t;
  if (blackout_from >= 0 && st.t >= blackout_from && st.t < blackout_from + blackout_for) {
    ++blackout_ticks;
    if (std::hypot(t.sent.vx, t.sent.vy) > 1e-3) ++blackout_moving;
  }
  if (blackout_from >= 0 && st.true_object) {
    const double back = blackout_from + blackout_for;
    if (!object_at_return && st.t >= back) object_at_return = *st.true_object;
    if (!object_after_return && st.t >= back + 5.0) object_after_return = *st.true_object;
  }
}

VisionPushOutcome runVisionPush(const Scene& scene, const VisionPushOptions& options) {
  auto room = makeSimulatedRoom(scene, true);
  sim::World& world = *room->world;
  planning::Planner planner(room->map, scene.planner);
  auto controller = control::makeController(scene.skill.type, scene.skill);
  auto driver = worldDriver(world);
  robot_io::SafetyLayer safety(*driver, scene.robot.safety);
  auto tracker = makeVisionTracker(scene);
  for (VisionTracker* s : options.shadows) tracker->addShadow(*s);
  const std::vector<sim::OverheadRenderer*> fixed = room->fixedRenderers();
  for (std::size_t i = 0; i < fixed.size(); ++i) tracker->setBackground(i, fixed[i]->renderBackground());
  SimStateSource source(world, 1.0 / scene.sim.control_rate, fixed, room->onboard.get(), *tracker);
  source.applySceneCameras(scene);
  VisionPushOutcome o;
  o.probe.shadows.assign(options.shadows.begin(), options.shadows.end());
  const double blackout_seconds = options.blackout_seconds;
  if (blackout_seconds > 0) {
    o.probe.blackout_for = blackout_seconds;
    // Blank the onboard view for `blackout_seconds` from the first relocation on.
    source.setOnboardBlackout([&o, blackout_seconds](double t) {
      if (o.probe.first_relocate < 0) return false;
      if (o.probe.blackout_from < 0) o.probe.blackout_from = t;
      return t < o.probe.blackout_from + blackout_seconds;
    });
  }
  SessionOverrides overrides;
  overrides.time_limit = scene.sim.time_limit;
  overrides.log_states = false;
  const SessionParams sp = sessionSetup(scene, overrides).session;
  PushSession session(sp, planOnMap(room->map, planner, scene.robot_radius, scene.corridor), *controller, safety);
  session.addObserver(&o.probe);
  if (options.stop_when) {
    SessionControl control;
    control.stop_requested = [&o, &options] { return options.stop_when(o.probe); };
    session.setControl(std::move(control));
  }
  o.result = session.run(source);
  return o;
}

Scene withOnlyCamera(const Scene& scene, const std::string& name, double onboard_radius) {
  Scene s = scene;
  s.cameras.clear();
  for (const CameraSection& c : scene.cameras)
    if (c.name == name) s.cameras.push_back(c);
  if (s.cameras.empty()) throw std::invalid_argument("withOnlyCamera: the scene has no camera named " + name);
  if (!s.cameras.front().looksDown() && !s.object_radius) s.object_radius = onboard_radius;
  return s;
}

Scene withoutCamera(const Scene& scene, const std::string& name) {
  Scene s = scene;
  s.cameras.clear();
  for (const CameraSection& c : scene.cameras)
    if (c.name != name) s.cameras.push_back(c);
  return s;
}

std::string describeEnd(const SessionResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s (%s) after %.1f s simulated, final error %.3f m, corridor %s",
                r.delivered ? "delivered" : "not delivered", r.reason.c_str(), r.time_s, r.final_error_m,
                r.corridor_violated ? "violated" : "kept");
  return buf;
}

}  // namespace cp::pipeline::testing
