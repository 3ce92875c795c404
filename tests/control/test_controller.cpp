// The controller's state machine, its robustness to bad input, and the factory.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "control/controller_factory.hpp"
#include "control/reactive_controller.hpp"
#include "core/errors.hpp"

using namespace cp;
using namespace cp::control;

namespace {
const double kInf = std::numeric_limits<double>::infinity();

Corridor straightCorridor(double length = 3.0, double w = 1.4) {
  return Corridor(Path({Vec2(0, 0), Vec2(length, 0)}).resampled(0.05), w, 0.23, 0.10);
}

SkillInput at(double t, Pose2 robot, Vec2 object) { return SkillInput{t, robot, object, 0.10, true}; }

bool finite(const Twist2& c) { return std::isfinite(c.vx) && std::isfinite(c.vy) && std::isfinite(c.wz); }
}  // namespace

TEST(Controller, StateNamesMatchTelemetry) {
  EXPECT_STREQ(toString(PushState::Approach), "approach");
  EXPECT_STREQ(toString(PushState::Push), "push");
  EXPECT_STREQ(toString(PushState::Relocate), "relocate");
  EXPECT_STREQ(toString(PushState::Done), "done");
  EXPECT_STREQ(toString(PushState::Failed), "failed");
}

TEST(Controller, ApproachThenPushFromBehind) {
  auto c = makeController("paper", SkillParams{});
  c->reset(straightCorridor(), Vec2(3, 0));
  SkillOutput out = c->step(at(0.0, Pose2{-1.0, 0.0, 0.0}, Vec2(0.5, 0)));
  EXPECT_EQ(out.state, PushState::Approach);
  EXPECT_GT(out.cmd.vx, 0.0);  // towards the object, which is straight ahead
  EXPECT_NEAR(out.cmd.vy, 0.0, 1e-9);
  EXPECT_NEAR(std::hypot(out.cmd.vx, out.cmd.vy), 0.15, 1e-9);  // V_max, mu_gamma = 0
  out = c->step(at(0.1, Pose2{0.5 - 0.34, 0.0, 0.0}, Vec2(0.5, 0)));  // in contact, behind
  EXPECT_EQ(out.state, PushState::Push);
  EXPECT_NEAR(out.psi_push, 1.0, 1e-9);
  EXPECT_NEAR(std::abs(out.alpha), kPi, 1e-9);
  EXPECT_GT(out.cmd.vx, 0.14);
}

TEST(Controller, RelocatesWhenBesideTheObject) {
  auto c = makeController("paper", SkillParams{});
  c->reset(straightCorridor(), Vec2(3, 0));
  // Robot beside the object (alpha = pi/2): relocation dominates, moving back.
  const SkillOutput out = c->step(at(0.0, Pose2{1.0, 0.34, 0.0}, Vec2(1.0, 0)));
  EXPECT_EQ(out.state, PushState::Relocate);
  EXPECT_LT(out.psi_push, 0.5);
  EXPECT_LT(out.cmd.vx, 0.0);
}

TEST(Controller, FacesTheObject) {
  auto c = makeController("paper", SkillParams{});
  c->reset(straightCorridor(), Vec2(3, 0));
  const SkillOutput out = c->step(at(0.0, Pose2{0.0, 0.0, 0.5}, Vec2(1.0, 0)));
  EXPECT_LT(out.cmd.wz, 0.0);  // yaw 0.5 to the left of the object: turn right
  EXPECT_LE(std::abs(out.cmd.wz), SkillParams{}.max_yaw_rate);
}

TEST(Controller, DoneWithinGoalTolerance) {
  SkillParams p;
  p.done_margin = 0.03;
  auto c = makeController("paper", p);
  c->reset(straightCorridor(), Vec2(3, 0));
  // Inside the tolerance but not by done_margin: keep pushing.
  SkillOutput out = c->step(at(0.0, Pose2{2.5, 0.0, 0.0}, Vec2(2.91, 0.02)));
  EXPECT_NE(out.state, PushState::Done);
  out = c->step(at(0.0, Pose2{2.5, 0.0, 0.0}, Vec2(2.94, 0.02)));
  EXPECT_EQ(out.state, PushState::Done);
  EXPECT_EQ(out.reason, "delivered");
  EXPECT_TRUE(out.cmd.isZero());
  out = c->step(at(0.1, Pose2{2.5, 0.0, 0.0}, Vec2(1.0, 0.0)));  // latched
  EXPECT_EQ(out.state, PushState::Done);
  EXPECT_TRUE(out.cmd.isZero());
}

TEST(Controller, FailsOnTimeout) {
  SkillParams p;
  p.timeout = 5.0;
  p.no_progress_window = 100.0;
  auto c = makeController("paper", p);
  c->reset(straightCorridor(), Vec2(3, 0));
  SkillOutput out;
  for (double t = 0.0; t < 6.0; t += 0.5) out = c->step(at(t, Pose2{-1.0, 0, 0}, Vec2(0.04 * t, 0)));
  EXPECT_EQ(out.state, PushState::Failed);
  EXPECT_EQ(out.reason, "timeout");
  EXPECT_TRUE(out.cmd.isZero());
}

TEST(Controller, FailsWithoutProgress) {
  SkillParams p;
  p.no_progress_window = 3.0;
  auto c = makeController("paper", p);
  c->reset(straightCorridor(), Vec2(3, 0));
  SkillOutput out;
  for (double t = 0.0; t < 2.5; t += 0.1) out = c->step(at(t, Pose2{-1.0, 0, 0}, Vec2(0.5, 0)));
  EXPECT_NE(out.state, PushState::Failed);
  for (double t = 2.5; t < 4.0; t += 0.1) out = c->step(at(t, Pose2{-1.0, 0, 0}, Vec2(0.5, 0)));
  EXPECT_EQ(out.state, PushState::Failed);
  EXPECT_EQ(out.reason, "no progress");
}

TEST(Controller, ProgressResetsTheNoProgressClock) {
  SkillParams p;
  p.no_progress_window = 3.0;
  auto c = makeController("paper", p);
  c->reset(straightCorridor(5.0), Vec2(5, 0));
  SkillOutput out;
  for (double t = 0.0; t < 10.0; t += 0.1) out = c->step(at(t, Pose2{-1.0, 0, 0}, Vec2(0.05 * t, 0)));
  EXPECT_NE(out.state, PushState::Failed) << out.reason;
}

TEST(Controller, FailsWhenTheObjectIsLost) {
  SkillParams p;
  p.object_lost_timeout = 1.0;
  auto c = makeController("paper", p);
  c->reset(straightCorridor(), Vec2(3, 0));
  c->step(at(0.0, Pose2{-1.0, 0, 0}, Vec2(0.5, 0)));
  SkillInput lost = at(0.5, Pose2{-1.0, 0, 0}, Vec2(0.5, 0));
  lost.object_visible = false;
  SkillOutput out = c->step(lost);
  EXPECT_TRUE(out.cmd.isZero());
  EXPECT_NE(out.state, PushState::Failed);
  EXPECT_EQ(out.reason, "object not visible");
  lost.t = 1.6;
  out = c->step(lost);
  EXPECT_EQ(out.state, PushState::Failed);
  EXPECT_EQ(out.reason, "object lost");
}

TEST(Controller, NonFiniteInputGivesAZeroCommandAndADefinedState) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& name : controllerNames()) {
    auto c = makeController(name, SkillParams{});
    c->reset(straightCorridor(), Vec2(3, 0));
    c->step(at(0.0, Pose2{-1.0, 0, 0}, Vec2(0.5, 0)));
    for (const SkillInput& in :
         {at(0.1, Pose2{nan, 0, 0}, Vec2(0.5, 0)), at(0.2, Pose2{0, kInf, 0}, Vec2(0.5, 0)),
          at(0.3, Pose2{0, 0, nan}, Vec2(0.5, 0)), at(0.4, Pose2{-1, 0, 0}, Vec2(nan, 0)),
          at(0.5, Pose2{-1, 0, 0}, Vec2(0.5, -kInf)), at(nan, Pose2{-1, 0, 0}, Vec2(0.5, 0)),
          SkillInput{0.6, Pose2{-1, 0, 0}, Vec2(0.5, 0), nan, true}}) {
      const SkillOutput out = c->step(in);
      EXPECT_TRUE(finite(out.cmd)) << name;
      EXPECT_NE(out.state, PushState::Done) << name;
      const bool bad = !std::isfinite(in.robot.x) || !std::isfinite(in.robot.y) ||
                       !std::isfinite(in.robot.yaw) || !std::isfinite(in.object.x()) ||
                       !std::isfinite(in.object.y()) || !std::isfinite(in.t);
      if (bad) {
        EXPECT_TRUE(out.cmd.isZero()) << name;
      }
    }
  }
}

TEST(Controller, FiniteCommandsEverywhereForEveryController) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 4.0);
  for (const auto& name : controllerNames()) {
    auto c = makeController(name, SkillParams{});
    c->reset(straightCorridor(), Vec2(3, 0));
    for (int i = 0; i < 500; ++i) {
      const Vec2 o(u(rng), 0.3 * u(rng));
      // Including the robot exactly on the object and the object on the target.
      const Pose2 r = i % 50 == 0 ? Pose2{o.x(), o.y(), 0} : Pose2{u(rng), u(rng), u(rng)};
      const SkillOutput out = c->step(at(0.05 * i, r, i % 77 == 0 ? Vec2(3, 0.2) : o));
      ASSERT_TRUE(finite(out.cmd)) << name << " i=" << i;
      ASSERT_LE(std::hypot(out.cmd.vx, out.cmd.vy), SkillParams{}.v_max + 1e-9) << name;
      if (out.state == PushState::Done || out.state == PushState::Failed) c->reset(straightCorridor(), Vec2(3, 0));
    }
  }
}

TEST(Controller, StepBeforeResetIsHarmless) {
  auto c = makeController("paper", SkillParams{});
  const SkillOutput out = c->step(at(0.0, Pose2{}, Vec2(1, 0)));
  EXPECT_TRUE(out.cmd.isZero());
}

TEST(Controller, ResetRejectsABadGoal) {
  auto c = makeController("paper", SkillParams{});
  EXPECT_THROW(c->reset(straightCorridor(), Vec2(std::nan(""), 0)), InputError);
}

TEST(Factory, NamesAndVariants) {
  const auto names = controllerNames();
  for (const char* n : {"paper", "dipole", "lookahead", "no_compensation", "no_adaptation", "zeta1", "ours"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) EXPECT_EQ(makeController(n, SkillParams{})->name(), n);
  auto zeta1 = makeController("zeta1", SkillParams{});
  EXPECT_DOUBLE_EQ(dynamic_cast<ReactivePushController&>(*zeta1).params().zeta_override, 1.0);
  auto nocomp = makeController("no_compensation", SkillParams{});
  EXPECT_FALSE(dynamic_cast<ReactivePushController&>(*nocomp).params().compensation);
}

TEST(Factory, UnknownNameListsTheValidOnes) {
  try {
    makeController("magic", SkillParams{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("magic"), std::string::npos);
    EXPECT_NE(msg.find("paper"), std::string::npos);
    EXPECT_NE(msg.find("dipole"), std::string::npos);
  }
}

TEST(Telemetry, FillsTheSkillColumns) {
  auto c = makeController("paper", SkillParams{});
  c->reset(straightCorridor(), Vec2(3, 0));
  const SkillOutput out = c->step(at(0.0, Pose2{0.16, 0.0, 0.0}, Vec2(0.5, 0)));
  TelemetryRow row;
  fillTelemetry(out, row);
  EXPECT_EQ(row.state, "push");
  EXPECT_DOUBLE_EQ(row.cmd_vx, out.cmd.vx);
  EXPECT_DOUBLE_EQ(row.target_x, out.target.x());
  EXPECT_DOUBLE_EQ(row.sigma_alpha, out.sigma_alpha);
  EXPECT_TRUE(std::isnan(row.robot_x));  // the caller's part
}
