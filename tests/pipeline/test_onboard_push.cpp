// End to end in simulation, lockstep (simulated time, seeded world and
// camera noise): the push on data/scene_onboard.yaml with only the camera on
// the robot rendered and the real perception in the loop. Delivered, with
// the object's estimate error measured against the ground truth every tick;
// and with the onboard view blanked for 3 s once the skill relocates, the
// push goes on (the estimate is predicted, the command is not zeroed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "control/controller_factory.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/push_run.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/vision_tracker.hpp"
#include "planning/planner.hpp"
#include "robot_io/safety_layer.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

/// Measures the object's estimate error and what the robot was sent during
/// a blackout window.
struct Probe : SessionObserver {
  double err_sum = 0;
  int err_n = 0;
  double first_relocate = -1;
  double blackout_from = -1, blackout_for = 0;
  int blackout_ticks = 0, blackout_moving = 0;
  /// The object's true position when the view comes back and 5 s later.
  std::optional<Vec2> object_at_return, object_after_return;
  void onTick(const TickRecord& t) override {
    const TickState& st = t.state;
    if (st.object_ok && st.true_object) {
      err_sum += (st.object - *st.true_object).norm();
      ++err_n;
    }
    if (t.out && first_relocate < 0 && t.out->state == control::PushState::Relocate && st.t > 1.0)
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
  double meanError() const { return err_n ? err_sum / err_n : 1e9; }
};

struct Outcome {
  SessionResult result;
  Probe probe;
};

Outcome runPush(const Scene& scene, double blackout_seconds) {
  auto room = makeSimulatedRoom(scene, true);
  sim::World& world = *room->world;
  planning::Planner planner(room->map, scene.planner);
  auto controller = control::makeController(scene.skill.type, scene.skill);
  auto driver = worldDriver(world);
  robot_io::SafetyLayer safety(*driver, scene.robot.safety);
  auto tracker = makeVisionTracker(scene);
  if (room->renderer) tracker->setBackground(room->renderer->renderBackground());
  SimStateSource source(world, 1.0 / scene.sim.control_rate, room->renderer.get(), room->onboard.get(), *tracker);
  source.setOnboardRate(scene.sim.onboard_fps);
  Outcome o;
  if (blackout_seconds > 0) {
    o.probe.blackout_for = blackout_seconds;
    // Blank the onboard view for `blackout_seconds` from the first relocation on.
    source.setOnboardBlackout([&o, blackout_seconds](double t) {
      if (o.probe.first_relocate < 0) return false;
      if (o.probe.blackout_from < 0) o.probe.blackout_from = t;
      return t < o.probe.blackout_from + blackout_seconds;
    });
  }
  SessionParams sp = sessionParams(scene);
  sp.time_limit = scene.sim.time_limit;
  sp.log_states = false;
  PushSession session(sp, planOnMap(room->map, planner, scene.robot_radius, scene.corridor), *controller, safety);
  session.addObserver(&o.probe);
  o.result = session.run(source);
  return o;
}

}  // namespace

TEST(OnboardPush, OnlyTheCameraOnTheRobotDeliversTheEmbeddedBox) {
  const Scene scene = loadScene(dataDir() / "scene_onboard.yaml");
  ASSERT_NE(scene.onboardCamera(), nullptr);
  ASSERT_EQ(scene.overheadCamera(), nullptr);
  const Outcome o = runPush(scene, 0.0);
  std::printf("[measured] onboard only: %s (%s) after %.1f s simulated, final error %.3f m, corridor %s, "
              "mean object estimate error %.4f m over %d ticks\n",
              o.result.delivered ? "delivered" : "not delivered", o.result.reason.c_str(), o.result.time_s,
              o.result.final_error_m, o.result.corridor_violated ? "violated" : "kept", o.probe.meanError(),
              o.probe.err_n);
  EXPECT_TRUE(o.result.delivered) << o.result.reason;
  EXPECT_LT(o.probe.meanError(), 0.10);
}

TEST(OnboardPush, AThreeSecondAbsenceWhileRelocatingDoesNotStopThePush) {
  const Scene scene = loadScene(dataDir() / "scene_onboard.yaml");
  const Outcome o = runPush(scene, 3.0);
  const double pushed_after = o.probe.object_at_return && o.probe.object_after_return
                                  ? (*o.probe.object_after_return - *o.probe.object_at_return).norm()
                                  : 0.0;
  std::printf("[measured] onboard, view blanked 3 s from t = %.1f s: %s (%s) after %.1f s, final error %.3f m; "
              "%d of %d blackout ticks sent motion; object pushed %.2f m in the 5 s after the view came back\n",
              o.probe.blackout_from, o.result.delivered ? "delivered" : "not delivered", o.result.reason.c_str(),
              o.result.time_s, o.result.final_error_m, o.probe.blackout_moving, o.probe.blackout_ticks, pushed_after);
  ASSERT_GE(o.probe.blackout_from, 0.0) << "the skill never relocated";
  EXPECT_GT(o.probe.blackout_ticks, 60);
  // The robot kept moving through the absence (not zeroed as stale) ...
  EXPECT_GT(o.probe.blackout_moving, o.probe.blackout_ticks / 2);
  // ... the push was not failed as "object lost" or stale ...
  EXPECT_EQ(o.result.reason.find("lost"), std::string::npos) << o.result.reason;
  // ... and it went on once the view came back. (Delivery is reported, not
  // asserted: with this seed the controller later stalls in a relocation,
  // "no progress", with fresh fixes — a controller deadlock, issue 14.)
  EXPECT_GT(pushed_after, 0.2);
}
