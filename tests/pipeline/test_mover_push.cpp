// People in the way of a push, in lockstep on the simulated world (movers
// from the world's truth, perfect sensing): the tick scales or zeros the
// skill's command through the collision monitor and tells the skill it is
// held; a person crossing stops the robot within one control period of
// entering the stop zone and the push completes without contact; a person
// standing in the way of the embedded scene's push for 20 s makes it
// replan around them and deliver, one who walks away after 5 s makes it
// wait and resume on its first corridor; the distance sensors alone stop
// the robot short of a person the camera does not see.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "control/controller_factory.hpp"
#include "default_objects.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_push.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 1.0 / 30.0;

const sim::ObjectSpec& cylinder() { return cp::test::defaultObject("small_cylinder"); }

/// A skill that always drives straight ahead and remembers what it was told.
class Forward : public control::PushController {
 public:
  void reset(const Corridor&, const Vec2&) override {}
  control::SkillOutput step(const control::SkillInput& in) override {
    held = in.held;
    control::SkillOutput o;
    o.cmd = Twist2{0.15, 0.0, 0.0};
    o.state = control::PushState::Push;
    return o;
  }
  std::string name() const override { return "forward"; }
  bool held = false;
};

sim::MoverSpec person(Vec2 start, double delay, std::vector<sim::MoverWaypoint> route = {}) {
  sim::MoverSpec m;
  m.radius = 0.25;
  m.start = start;
  m.start_delay_s = delay;
  m.route = std::move(route);
  return m;
}

/// The smallest true gap between any mover and the robot or the object,
/// and the ticks the monitor held the push.
struct MoverWatch : SessionObserver {
  double robot_radius = 0.23, object_radius = 0.0;
  double min_gap = kInf;
  int plans = 0;
  long held_ticks = 0;
  void onPlan(const PlanInfo&) override { ++plans; }
  void onTick(const TickRecord& t) override {
    const TickState& st = t.state;
    if (t.row.state == "held") ++held_ticks;
    if (!st.true_robot || !st.true_object) return;
    for (const MovingObstacle& m : st.movers.movers) {
      min_gap = std::min(min_gap, (m.position - st.true_robot->position()).norm() - robot_radius - m.radius);
      min_gap = std::min(min_gap, (m.position - *st.true_object).norm() - object_radius - m.radius);
    }
  }
};

}  // namespace

TEST(MoverTick, TheMonitorScalesOrZerosTheCommandAndTheSkillHearsItIsHeld) {
  sim::World world(sim::WorldParams{}, cylinder(), nullptr, Pose2{0.0, 0.0, 0.0}, Pose2{3.0, 3.0, 0.0}, 1);
  auto driver = worldDriver(world);
  robot_io::SafetyLayer safety(*driver, robot_io::SafetyParams{});
  Forward skill;
  PushTick tick(skill, safety, 0.3);
  TickState st;
  st.robot_ok = st.object_ok = true;
  st.robot_age = st.object_age = 0.0;
  st.object = Vec2(3.0, 3.0);  // out of the way
  // Ramped up to the skill's 0.15 m/s with nobody around (monitor off first).
  for (int i = 0; i < 30; ++i, st.t += kDt) tick.step(st, 0.1);
  robot_io::CollisionMonitorParams p;
  tick.setMonitor(p, 0.23);
  TickOutcome o = tick.step(st, 0.1);
  EXPECT_EQ(o.monitor.verdict, robot_io::MonitorVerdict::Clear);
  EXPECT_NEAR(o.sent.vx, 0.15, 1e-9);
  // A person 0.2 m ahead of the robot: zero at once (not ramped down), and
  // the skill hears on the next tick that it is held.
  MovingObstacle m;
  m.id = 4, m.position = Vec2(0.23 + 0.25 + 0.2, 0.0), m.radius = 0.25, m.stamp = st.t;
  st.movers.movers = {m};
  st.t += kDt;
  o = tick.step(st, 0.1);
  EXPECT_EQ(o.monitor.verdict, robot_io::MonitorVerdict::Stop);
  EXPECT_EQ(o.monitor.mover_id, 4);
  EXPECT_TRUE(o.sent.isZero());
  EXPECT_FALSE(skill.held);
  const TelemetryRow row = telemetryRow(st, &o.out, o.sent, &o.monitor);
  EXPECT_EQ(row.monitor, "stop");
  EXPECT_EQ(row.monitor_scale, 0.0);
  EXPECT_NEAR(row.mover_clearance, 0.2, 1e-9);
  st.t += kDt;
  st.movers.movers[0].stamp = st.t;
  tick.step(st, 0.1);
  EXPECT_TRUE(skill.held);
  // In the corridor ahead of the object, 0.6 m of travel beyond it: in
  // the slowdown zone, so scaled (then ramped by the safety layer).
  const Corridor corridor(Path({{0.0, 0.0}, {5.0, 0.0}}), 1.0, 0.23, 0.1);
  tick.setCorridor(&corridor);
  st.object = Vec2(0.45, 0.0);
  st.movers.movers[0].position = Vec2(0.45 + 0.1 + 0.25 + 0.6, 0.0);
  for (int i = 0; i < 2; ++i) {
    st.t += kDt;
    st.movers.movers[0].stamp = st.t;
    o = tick.step(st, 0.1);
  }
  EXPECT_EQ(o.monitor.verdict, robot_io::MonitorVerdict::Slowdown);
  EXPECT_GT(o.monitor.scale, 0.0);
  EXPECT_LT(o.monitor.scale, 1.0);
  EXPECT_LE(std::hypot(o.sent.vx, o.sent.vy), 0.15 * o.monitor.scale + 1e-9);
  EXPECT_FALSE(skill.held);
  tick.setCorridor(nullptr);
}

TEST(MoverPush, ACrossingPersonStopsTheRobotWithinOneTickOfTheStopZoneAndThePushCompletes) {
  const Corridor corridor(Path({{0.6, 0.0}, {3.0, 0.0}}).resampled(0.05), 1.6, 0.23, cylinder().bounding_radius);
  sim::World world(sim::WorldParams{}, cylinder(), nullptr, Pose2{0.15, 0.0, 0.0},
                   bodyOriginFor(cylinder(), {0.6, 0.0, 0.0}), 7);
  // Crossing the corridor 1.2 m ahead of the object's start at a walk,
  // once the push is under way.
  world.addMover(person({1.8, 2.0}, 4.0, {{{1.8, -2.0}, 0.8, 0.0}}));
  auto driver = worldDriver(world);
  robot_io::SafetyLayer safety(*driver, robot_io::SafetyParams{});
  control::SkillParams skill;
  skill.goal_tolerance = 0.06;
  auto controller = control::makeController("ours", skill);
  SessionParams params;
  params.goal = {3.0, 0.0};
  params.object_radius = cylinder().bounding_radius;
  params.time_limit = 120.0;
  params.monitor.deceleration = robot_io::SafetyParams{}.max_linear_accel;
  PushSession session(params, fixedCorridor(corridor, 0.23), *controller, safety);
  SimStateSource source(world, kDt, sim::makePerfectSensing());

  // On every tick: is the true mover in the stop zone of the skill's
  // command (the monitor's own judgement on the truth), and what reached
  // the robot?
  struct Timing : MoverWatch {
    const Corridor* corridor = nullptr;
    robot_io::CollisionMonitorParams p;
    double t_zone = -1.0, t_zero = -1.0, max_speed_in_zone = 0.0;
    void onTick(const TickRecord& t) override {
      MoverWatch::onTick(t);
      if (!t.out || !t.state.true_robot || !t.state.true_object) return;
      robot_io::MonitorInput in;
      in.now = t.state.t;
      in.robot = *t.state.true_robot;
      in.cmd = t.out->cmd;
      in.object_known = true;
      in.object = *t.state.true_object;
      in.object_radius = object_radius;
      in.corridor = corridor;
      in.movers = &t.state.movers;
      const bool in_zone = robot_io::checkCollision(in, p).verdict == robot_io::MonitorVerdict::Stop;
      if (in_zone && t_zone < 0) t_zone = t.state.t;
      if (t_zone >= 0 && t_zero < 0 && t.sent.isZero()) t_zero = t.state.t;
      if (in_zone) max_speed_in_zone = std::max(max_speed_in_zone, std::hypot(t.sent.vx, t.sent.vy));
    }
  } watch;
  watch.corridor = &corridor;
  watch.p = params.monitor;
  watch.object_radius = cylinder().bounding_radius;
  session.addObserver(&watch);
  const SessionResult r = session.run(source);
  std::printf("[measured] crossing person: %s after %.1f s, stopped %.1f s, min gap %.3f m, stop zone at t=%.3f s, "
              "zero command at t=%.3f s\n",
              r.reason.c_str(), r.time_s, r.time_stopped_s, watch.min_gap, watch.t_zone, watch.t_zero);
  EXPECT_TRUE(r.delivered) << r.reason;
  ASSERT_GE(watch.t_zone, 0.0) << "the person never came into the stop zone: the test crossed too late";
  ASSERT_GE(watch.t_zero, 0.0);
  // Perfect sensing has no camera latency: within one control period.
  EXPECT_LE(watch.t_zero - watch.t_zone, kDt + 1e-9);
  EXPECT_EQ(watch.max_speed_in_zone, 0.0);
  EXPECT_GT(r.time_stopped_s, 0.0);
  EXPECT_GT(watch.min_gap, 0.05) << "the person was touched";
}

namespace {

/// The embedded scene (data/scene.yaml, its default options but perfect
/// sensing: the movers' truth) with one person standing at (1.95, 1.85),
/// on the first leg of its plan, until `leaves_at` s, then walking off to
/// the side, clear of the corridor.
struct EmbeddedRun {
  SessionResult result;
  MoverWatch watch;
  int code = -1;
};

EmbeddedRun runWithPerson(double leaves_at, const std::string& name) {
  Scene scene = loadScene(std::filesystem::path(CP_SOURCE_DIR) / "data" / "scene.yaml");
  scene.sim.movers = {person({1.95, 1.85}, leaves_at, {{{2.9, 0.9}, 1.0, 0.0}})};
  const auto out = std::filesystem::path(CP_BINARY_DIR) / "test_out" / ("mover_push_" + name);
  std::filesystem::create_directories(out);
  struct Last : SessionObserver {
    SessionResult* r = nullptr;
    void onEnd(const SessionResult& res) override { *r = res; }
  } last;
  EmbeddedRun run;
  last.r = &run.result;
  run.watch.robot_radius = scene.robot_radius;
  run.watch.object_radius = 0.195;  // the large box's bounding radius
  SimRunOptions opts;
  opts.sensing = "perfect";
  opts.run.headless = true;
  opts.run.overlay_video = false;
  opts.run.observers = {&last, &run.watch};
  run.code = runSimulatedPush(scene, opts, out);
  std::printf("[measured] embedded scene, person leaving at %.0f s: exit %d, %s after %.1f s, stopped %.1f s, "
              "%d replan(s), min gap %.3f m\n",
              leaves_at, run.code, run.result.reason.c_str(), run.result.time_s, run.result.time_stopped_s,
              run.result.replans, run.watch.min_gap);
  return run;
}

}  // namespace

TEST(MoverPush, EmbeddedSceneAPersonStandingInTheWayForLongMakesThePushReplanAroundThemAndDeliver) {
  // The robot stops for the person about 8.5 s into the push; they stand
  // 20 s more.
  const EmbeddedRun run = runWithPerson(28.5, "standing");
  EXPECT_EQ(run.code, 0) << run.result.reason;
  EXPECT_TRUE(run.result.delivered);
  EXPECT_GE(run.result.replans, 1);
  EXPECT_EQ(run.watch.plans, 1 + run.result.replans);
  EXPECT_GE(run.result.time_stopped_s, 8.0);  // stuck_timeout before the replan
  EXPECT_GT(run.watch.min_gap, 0.1) << "the robot or the box came too close to the person";
}

TEST(MoverPush, EmbeddedSceneAPersonWhoStepsAsideWithinTheTimeoutIsWaitedForOnTheFirstCorridor) {
  // They walk away 5 s after the robot stopped for them.
  const EmbeddedRun run = runWithPerson(13.5, "stepping_aside");
  EXPECT_EQ(run.code, 0) << run.result.reason;
  EXPECT_TRUE(run.result.delivered);
  EXPECT_EQ(run.result.replans, 0);
  EXPECT_EQ(run.watch.plans, 1);
  EXPECT_GE(run.result.time_stopped_s, 3.0);
  EXPECT_LT(run.result.time_stopped_s, 8.0);
  EXPECT_GT(run.watch.held_ticks, 0);
  EXPECT_GT(run.watch.min_gap, 0.1) << "the robot or the box came too close to the person";
}

namespace {

/// The robot driven straight at a person standing 1 m ahead, with the
/// camera blind to them (no tracked movers): only the distance sensors can
/// see them. Returns the smallest true gap between the two discs.
double driveAtAPersonSeenOnlyByTheDistanceSensors(bool monitor_on) {
  sim::World world(sim::WorldParams{}, cylinder(), nullptr, Pose2{0.0, 0.0, 0.0}, Pose2{3.0, 3.0, 0.0}, 1);
  world.addMover(person({1.0 + 0.23 + 0.25, 0.0}, 0.0));
  auto driver = worldDriver(world);
  robot_io::SafetyLayer safety(*driver, robot_io::SafetyParams{});
  Forward skill;
  PushTick tick(skill, safety, 0.3);
  robot_io::CollisionMonitorParams p;
  p.enabled = monitor_on;
  tick.setMonitor(p, 0.23);
  SimStateSource source(world, kDt, sim::makePerfectSensing());
  TickState st;
  double min_gap = kInf;
  for (int i = 0; i < 400 && source.next(st); ++i) {
    st.movers.movers.clear();  // the camera does not see them
    tick.step(st, cylinder().bounding_radius);
    const sim::MoverState m = world.movers().at(0);
    min_gap = std::min(min_gap, (m.position - world.robotPose().position()).norm() - 0.23 - m.radius);
  }
  return min_gap;
}

}  // namespace

TEST(MoverPush, TheDistanceSensorsAloneStopTheRobotBeforeAPersonTheCameraCannotSee) {
  const double with = driveAtAPersonSeenOnlyByTheDistanceSensors(true);
  const double without = driveAtAPersonSeenOnlyByTheDistanceSensors(false);
  std::printf("[measured] distance sensors alone: closest gap %.3f m with the monitor, %.3f m without\n", with,
              without);
  EXPECT_GT(with, 0.03);
  EXPECT_LT(without, 0.01);
}

// The embedded scene with its rendered camera in the loop (vision, the
// scene's 0.05 s latency): a person walks across the room and the corridor
// ahead of the box, seen only through the camera and the distance sensors.
// From the tick the truth enters the stop zone (the monitor's own judgement
// on the true person) to the first zero command at the robot: at most one
// control period plus the camera's latency, and one more period (the first
// frame that shows the person there is exposed on the tick after).
// Measured: the same tick (the tracked walker is predicted across the
// latency). A person who starts walking inside the corridor is slower to
// stop for: 0.23 s, the tracker's velocity catching up (start (2.3, 0.3),
// 8 s standing, then 0.6 m/s up the room; still untouched, 0.21 m).
TEST(MoverPush, EmbeddedSceneWithTheCameraTheStopComesWithinAControlPeriodPlusTheLatency) {
  Scene scene = loadScene(std::filesystem::path(CP_SOURCE_DIR) / "data" / "scene.yaml");
  ASSERT_EQ(scene.sim.sensing, "vision");
  scene.sim.movers = {person({2.3, 4.0}, 0.0, {{{2.3, 0.3}, 0.3, 0.0}})};
  const auto out = std::filesystem::path(CP_BINARY_DIR) / "test_out" / "mover_push_vision_timing";
  std::filesystem::create_directories(out);
  struct Timing : SessionObserver {
    robot_io::CollisionMonitorParams p;
    double robot_radius = 0.23, object_radius = 0.195;
    const Corridor* corridor = nullptr;
    Corridor planned;
    double t_zone = -1.0, t_zero = -1.0, min_gap = kInf;
    void onPlan(const PlanInfo& plan) override {
      planned = plan.corridor;
      corridor = &planned;
    }
    void onTick(const TickRecord& t) override {
      const TickState& st = t.state;
      if (!st.true_robot || !st.true_object) return;
      for (const MovingObstacle& m : st.true_movers)
        min_gap = std::min({min_gap, (m.position - st.true_robot->position()).norm() - robot_radius - m.radius,
                            (m.position - *st.true_object).norm() - object_radius - m.radius});
      if (!t.out || t_zero >= 0) return;
      MoverPicture truth;
      truth.movers = st.true_movers;
      robot_io::MonitorInput in;
      in.now = st.t;
      in.robot = *st.true_robot;
      in.robot_radius = robot_radius;
      in.cmd = t.out->cmd;
      in.object_known = true;
      in.object = *st.true_object;
      in.object_radius = object_radius;
      in.corridor = corridor;
      in.movers = &truth;
      if (t_zone < 0 && robot_io::checkCollision(in, p).verdict == robot_io::MonitorVerdict::Stop) t_zone = st.t;
      if (t_zone >= 0 && t.sent.isZero()) t_zero = st.t;
    }
  } timing;
  timing.p = scene.monitor;
  timing.robot_radius = scene.robot_radius;
  struct Last : SessionObserver {
    SessionResult r;
    void onEnd(const SessionResult& res) override { r = res; }
  } last;
  SimRunOptions opts;
  opts.run.headless = true;
  opts.run.overlay_video = false;
  opts.run.observers = {&last, &timing};
  const int code = runSimulatedPush(scene, opts, out);
  const double dt = 1.0 / scene.sim.control_rate, latency = scene.cameras.front().latency;
  std::printf("[measured] embedded scene, vision, person crossing: exit %d, %s after %.1f s, stopped %.1f s, truth in "
              "the stop zone at t=%.3f s, zero at the robot at t=%.3f s (%.3f s later; bound %.3f s), closest %.3f m\n",
              code, last.r.reason.c_str(), last.r.time_s, last.r.time_stopped_s, timing.t_zone, timing.t_zero,
              timing.t_zero - timing.t_zone, 2 * dt + latency, timing.min_gap);
  EXPECT_EQ(code, 0);
  ASSERT_GE(timing.t_zone, 0.0) << "the person never came into the stop zone";
  ASSERT_GE(timing.t_zero, 0.0);
  EXPECT_LE(timing.t_zero - timing.t_zone, 2 * dt + latency + 1e-9);
  EXPECT_GT(timing.min_gap, 0.0) << "the person was touched";
}
