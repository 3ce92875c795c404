// The push session on the simulated world in lockstep: it delivers, the
// operator's stop zeros the robot at once, a hold waits, a short dropout of
// the object does not end the push, a fault ends it with the robot stopped,
// and every observer hears of plan, ticks and end.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "control/controller_factory.hpp"
#include "fresh_dir.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "sim/object_set.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

const sim::ObjectSpec& box() {
  return cp::test::defaultObject("small_cylinder");
}

/// Hides the object from the sensing model for ticks [from, to).
class Dropout : public sim::SensingModel {
 public:
  Dropout(long from, long to) : from_(from), to_(to), inner_(sim::makePerfectSensing()) {}
  sim::Observation sense(const sim::World& w) override {
    sim::Observation o = inner_->sense(w);
    if (tick_ >= from_ && tick_ < to_) o.object_seen = false;
    ++tick_;
    return o;
  }

 private:
  long from_, to_, tick_ = 0;
  std::unique_ptr<sim::SensingModel> inner_;
};

struct Rig {
  Corridor corridor{Path({{0.6, 0.0}, {2.6, 0.0}}).resampled(0.05), 1.6, 0.23, 0.15};
  sim::World world{sim::WorldParams{}, box(), nullptr, Pose2{0.15, 0.0, 0.0}, bodyOriginFor(box(), {0.6, 0.0, 0.0}), 7};
  std::unique_ptr<robot_io::Driver> driver = worldDriver(world);
  robot_io::SafetyLayer safety{*driver, robot_io::SafetyParams{}};
  control::SkillParams skill;
  std::unique_ptr<control::PushController> controller;
  SessionParams params;
  Rig() {
    skill.goal_tolerance = 0.06;
    controller = control::makeController("ours", skill);
    params.goal = {2.6, 0.0};
    params.object_radius = box().bounding_radius;
    params.time_limit = 120.0;
  }
  PushSession session() { return PushSession(params, fixedCorridor(corridor, 0.23), *controller, safety); }
};

struct Counter : SessionObserver {
  int plans = 0, ticks = 0, ends = 0, push_ticks = 0;
  double max_stale_speed = 0.0;
  void onPlan(const PlanInfo&) override { ++plans; }
  void onTick(const TickRecord& t) override {
    ++ticks;
    if (t.out) ++push_ticks;
    if (t.row.state == "stopped") max_stale_speed = std::max(max_stale_speed, std::hypot(t.sent.vx, t.sent.vy));
  }
  void onEnd(const SessionResult&) override { ++ends; }
};

}  // namespace

TEST(PushSession, DeliversInLockstepAndTellsItsObservers) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, sim::makePerfectSensing());
  PushSession s = rig.session();
  Counter c;
  s.addObserver(&c);
  const SessionResult r = s.run(source);
  std::printf("[measured] delivered %d in %.1f s, error %.3f m, %ld ticks, skill p50 %.3f ms\n", r.delivered, r.time_s,
              r.final_error_m, r.ticks, r.timing_median.skill_ms);
  EXPECT_TRUE(r.delivered) << r.reason;
  EXPECT_EQ(r.end_state, "done");
  EXPECT_EQ(c.plans, 1);
  EXPECT_EQ(c.ends, 1);
  EXPECT_EQ(c.ticks, r.ticks);
  EXPECT_GT(c.push_ticks, 30);
  EXPECT_TRUE(std::isfinite(r.timing_median.skill_ms));
  EXPECT_LT(std::hypot(rig.world.robotVelocity().vx, rig.world.robotVelocity().vy), 1e-3) << "the robot is left stopped";
}

TEST(PushSession, TheOperatorsStopZerosTheRobotOnTheSameTick) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, sim::makePerfectSensing());
  PushSession s = rig.session();
  int ticks = 0;
  Twist2 last;
  struct Last : SessionObserver {
    Twist2* sent;
    int* n;
    void onTick(const TickRecord& t) override { *sent = t.sent, ++*n; }
  } obs;
  obs.sent = &last;
  obs.n = &ticks;
  s.addObserver(&obs);
  SessionControl control;
  control.stop_requested = [&] { return ticks >= 90; };  // 3 s into the push
  s.setControl(control);
  const SessionResult r = s.run(source);
  EXPECT_TRUE(r.stopped_by_operator);
  EXPECT_EQ(r.end_state, "stopped");
  EXPECT_FALSE(r.delivered);
  EXPECT_TRUE(rig.safety.stopped());
  EXPECT_EQ(rig.safety.apply(Twist2{0.1, 0, 0}, 100.0, 0.0).vx, 0.0) << "the stop latches";
}

TEST(PushSession, AHoldWaitsAndTheOperatorsGoalIsTaken) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, sim::makePerfectSensing());
  PushSession s = rig.session();
  Counter c;
  s.addObserver(&c);
  int polls = 0;
  SessionControl control;
  control.holding = [&] { return ++polls < 60; };
  control.goal = [] { return std::optional<Vec2>(Vec2(2.0, 0.0)); };
  s.setControl(control);
  const SessionResult r = s.run(source);
  EXPECT_GE(c.ticks - c.push_ticks, 59) << "held still until released";
  EXPECT_TRUE(r.delivered) << r.reason;
  EXPECT_LT(r.final_error_m, 0.1);
  EXPECT_NEAR(rig.world.objectCentre().x(), 2.0, 0.1) << "pushed to the operator's goal, not the default";
}

TEST(PushSession, AShortDropoutIsPredictedThroughALongOneStopsTheRobot) {
  {
    Rig rig;  // 0.2 s without the object (6 ticks): below the 0.3 s staleness timeout
    SimStateSource source(rig.world, 1.0 / 30.0, std::make_unique<Dropout>(100, 106));
    PushSession s = rig.session();
    Counter c;
    s.addObserver(&c);
    const SessionResult r = s.run(source);
    EXPECT_TRUE(r.delivered) << r.reason;
  }
  {
    Rig rig;  // 1 s without the object: the safety layer zeros every stale tick, then the push goes on
    SimStateSource source(rig.world, 1.0 / 30.0, std::make_unique<Dropout>(100, 130));
    PushSession s = rig.session();
    Counter c;
    s.addObserver(&c);
    const SessionResult r = s.run(source);
    std::printf("[measured] 1 s dropout: delivered %d (%s), max speed sent while stale %.4f m/s\n", r.delivered,
                r.reason.c_str(), c.max_stale_speed);
    EXPECT_EQ(c.max_stale_speed, 0.0);
    EXPECT_TRUE(r.delivered) << r.reason;
  }
}

TEST(PushSession, AFaultStopsTheRobotAndIsReported) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, sim::makePerfectSensing());
  PushSession s = rig.session();
  int polls = 0;
  SessionControl control;
  control.fault = [&]() -> std::optional<std::string> {
    if (++polls > 60) return std::string("robot unreachable: test");
    return std::nullopt;
  };
  s.setControl(control);
  const SessionResult r = s.run(source);
  EXPECT_TRUE(r.runtime_fault);
  EXPECT_EQ(r.reason, "robot unreachable: test");
  EXPECT_TRUE(rig.safety.stopped());
}

namespace {
std::string printed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
}  // namespace

// A Stop while the session holds (console --hold, before Start): no push
// began, and summary.json and the log line say so, with the distance the
// object was seen at (0.6 m to 2.6 m: 2.0 m minus the box's offset from its
// body origin) and the seconds it waited, not the zeros of an empty push.
TEST(PushSession, AStopWhileHoldingReportsNoPushAndTheMeasuredDistance) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, sim::makePerfectSensing());
  PushSession s = rig.session();
  const auto dir = cp::test::freshDir("stop_while_holding");
  PushOutputs outputs(dir, 0.15);
  s.addObserver(&outputs);
  int polls = 0;
  SessionControl control;
  control.holding = [] { return true; };
  control.stop_requested = [&] { return ++polls >= 150; };  // 5 s of holding at 30 Hz
  s.setControl(control);
  const SessionResult r = s.run(source);
  const double distance = (rig.world.objectCentre() - rig.params.goal).norm();
  EXPECT_TRUE(r.stopped_by_operator);
  EXPECT_FALSE(r.pushed);
  EXPECT_FALSE(r.delivered);
  EXPECT_NEAR(r.final_error_m, distance, 1e-6);
  EXPECT_GT(r.final_error_m, 1.9);
  EXPECT_NEAR(r.waited_s, 149.0 / 30.0, 0.01);  // the world steps in its own substeps
  EXPECT_EQ(r.time_s, 0.0) << "no push: it lasted no time";
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_FALSE(j["pushed"].get<bool>());
  EXPECT_NEAR(j["final_error_m"].get<double>(), distance, 1e-6);
  EXPECT_NEAR(j["waited_s"].get<double>(), r.waited_s, 1e-9);
  const std::string text = outcomeText(r);
  EXPECT_NE(text.find("no push"), std::string::npos) << text;
  EXPECT_NE(text.find(printed("%.2f m from the goal", distance)), std::string::npos) << text;
}

// An object never seen has no distance: null in summary.json, "never seen".
TEST(PushSession, AnObjectNeverSeenHasNoFinalError) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, std::make_unique<Dropout>(0, 1000000));
  rig.params.wait_timeout = 1.0;
  PushSession s = rig.session();
  const auto dir = cp::test::freshDir("never_seen");
  PushOutputs outputs(dir, 0.15);
  s.addObserver(&outputs);
  const SessionResult r = s.run(source);
  EXPECT_FALSE(r.pushed);
  EXPECT_TRUE(std::isnan(r.final_error_m));
  EXPECT_GT(r.waited_s, 1.0);
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["final_error_m"].is_null());
  EXPECT_NE(outcomeText(r).find("never seen"), std::string::npos) << outcomeText(r);
}

TEST(PushSession, APushThatRanSaysSoInItsSummary) {
  Rig rig;
  SimStateSource source(rig.world, 1.0 / 30.0, sim::makePerfectSensing());
  PushSession s = rig.session();
  const SessionResult r = s.run(source);
  EXPECT_TRUE(r.pushed);
  EXPECT_GT(r.time_s, 1.0);
  EXPECT_EQ(outcomeText(r), printed("final error %.3f m", r.final_error_m));
}
