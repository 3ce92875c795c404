// The learned response model held in the object's own frame: with the
// object's yaw measured, a rail that turns while it is pushed keeps its
// learned easy axis (it is fixed to the body), where a model held in the
// world frame has to forget the axis and learn it again as it turns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "control/controller_factory.hpp"
#include "control/object_response.hpp"
#include "control/reactive_controller.hpp"
#include "core/angles.hpp"
#include "core/geometry.hpp"

using namespace cp;
using namespace cp::control;

namespace {

Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }
double heading(const Vec2& v) { return std::atan2(v.y(), v.x()); }
double deg(double rad) { return 180.0 / kPi * rad; }

/// Where an object whose easy axis lies at `axis` (world) with small / large
/// mobility `ratio` goes when pushed along `u`.
Vec2 respond(double axis, double ratio, const Vec2& u) {
  const Vec2 e = unit(axis), h(-e.y(), e.x());
  return e * e.dot(u) + ratio * h * h.dot(u);
}

}  // namespace

// The diagonal cart's anisotropy (easy axis at 45 deg in its body frame,
// ratio 0.15) while the cart turns by 1.5 rad over 60 pushes (0.025 rad per
// push, as a cart pushed off its centre does), pushes within +-50 deg of
// the path's direction, 3 deg of direction noise, the model's defaults
// (memory 10 pushes, prior 2). Held in the body frame, the estimate stays
// on the body's axis: measured 1.0 deg off and ratio 0.21 after the turn.
// Held in the world frame, the same pushes leave it behind the turning
// axis: measured 9.4 deg off, ratio 0.35 (the forgetting lags the turn).
TEST(ResponseFrame, TheBodyFrameModelConvergesOnARotatingObjectsAnisotropy) {
  const double body_axis = 0.785, ratio = 0.15, turn_per_push = 0.025;
  ObjectResponse body(ObjectResponseConfig{}), world(ObjectResponseConfig{});
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> du(-50.0 * kPi / 180.0, 50.0 * kPi / 180.0);
  std::normal_distribution<double> dn(0.0, 3.0 * kPi / 180.0);
  double yaw = 0.0;
  for (int i = 0; i < 60; ++i) {
    const Vec2 u = unit(du(rng));
    const Vec2 d = unit(heading(respond(body_axis + yaw, ratio, u)) + dn(rng));
    world.observe(u, d);
    const Pose2 frame{0.0, 0.0, yaw};
    body.observe(frame.rotateToLocal(u), frame.rotateToLocal(d));
    yaw += turn_per_push;
  }
  yaw -= turn_per_push;  // the last push's
  const double body_err = axisMisalignment(body.axisAngle(), body_axis);
  const double world_err = axisMisalignment(world.axisAngle(), body_axis + yaw);
  std::printf("[measured] body frame: axis %.1f deg off, ratio %.3f; world frame: axis %.1f deg off, ratio %.3f\n",
              deg(body_err), body.ratio(), deg(world_err), world.ratio());
  EXPECT_NEAR(body_err, 0.0, 4.0 * kPi / 180.0);
  // The never-forgotten isotropic prior pulls the ratio up, in either frame.
  EXPECT_LT(body.ratio(), 0.3);  // confidently a rail
  EXPECT_GT(std::abs(world_err), 2.0 * std::abs(body_err));  // the world-frame model lags the turn
}

namespace {

/// A kinematic rail on casters, pushed by the robot's disc: it moves only
/// along its easy axis (fixed in its body frame), as far as the robot's disc
/// pushes into it, and turns by `turn_per_m` rad per metre it rolls.
struct RailCart {
  Vec2 centre = Vec2::Zero();
  double yaw = 0.0;
  double body_axis = 0.0;
  double turn_per_m = 0.0;
  double contact = 0.33;  ///< robot radius + object radius, m

  /// Moves the cart (or, when the push is across the axis, stops the robot).
  void push(Vec2& robot) {
    const Vec2 d = centre - robot;
    const double dist = d.norm(), pen = contact - dist;
    if (!(pen > 0.0) || !(dist > 1e-9)) return;
    const Vec2 n = d / dist;
    Vec2 e = unit(body_axis + yaw);
    if (e.dot(n) < 0.0) e = -e;
    if (e.dot(n) < 0.2) {  // jammed: the lateral friction holds it, the robot stops
      robot -= n * pen;
      return;
    }
    const double s = pen / e.dot(n);
    centre += e * s;
    yaw += turn_per_m * s;
  }
};

struct RunResult {
  double body_axis_estimate = 0.0;  ///< the controller's response().axisAngle()
  double frame_yaw = 0.0;           ///< responseFrameYaw()
  double ratio = 1.0;
  double evidence = 0.0;
  double yaw = 0.0;                 ///< the cart's true yaw at the end
};

/// `ours` pushes the cart along a straight corridor for `seconds` at 30 Hz;
/// with `measure_yaw` the skill is told the cart's yaw.
RunResult pushCart(RailCart cart, bool measure_yaw, double seconds) {
  auto c = makeController("ours", SkillParams{});
  c->reset(Corridor(Path({Vec2(0, 0), Vec2(4.0, 0)}).resampled(0.05), 1.4, 0.23, 0.10), Vec2(4.0, 0));
  Pose2 robot{-0.45, 0.0, 0.0};
  const double dt = 1.0 / 30.0;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    SkillInput in;
    in.t = i * dt;
    in.robot = robot;
    in.object = cart.centre;
    in.object_radius = 0.10;
    if (measure_yaw) in.object_yaw = cart.yaw;
    const SkillOutput out = c->step(in);
    if (out.state == PushState::Done || out.state == PushState::Failed) break;
    const Vec2 v = robot.rotateToWorld(Vec2(out.cmd.vx, out.cmd.vy));
    Vec2 p = robot.position() + v * dt;
    cart.push(p);
    robot = Pose2{p.x(), p.y(), wrapAngle(robot.yaw + out.cmd.wz * dt)};
  }
  const auto& skill = dynamic_cast<const ReactivePushController&>(*c);
  return {skill.response().axisAngle(), skill.responseFrameYaw(), skill.response().ratio(),
          skill.response().evidence(), cart.yaw};
}

}  // namespace

// Through the skill itself: a rail whose axis lies 0.3 rad off its body's x,
// turning 1 rad per metre it rolls, pushed by `ours` for 12 s (it turns by
// 0.58 rad). Told the yaw, the skill holds the model in the cart's frame and
// learns the body's axis (measured 1.5 deg off, ratio 0.21, 6.9 pushes); not
// told, the model stays in the world frame and lags the turning axis
// (measured 17.4 deg off the cart's axis at the end, ratio 0.24).
TEST(ResponseFrame, TheSkillLearnsARailsAxisInItsBodyFrameWhenTheYawIsMeasured) {
  RailCart cart;
  cart.body_axis = 0.3;
  cart.turn_per_m = 1.0;
  const RunResult told = pushCart(cart, true, 12.0);
  const RunResult blind = pushCart(cart, false, 12.0);
  std::printf("[measured] told the yaw: cart turned to %.2f rad, frame %.2f rad, body axis %.1f deg off, ratio %.2f,"
              " %.1f pushes; not told: frame %.2f rad\n",
              told.yaw, told.frame_yaw, deg(axisMisalignment(told.body_axis_estimate, cart.body_axis)), told.ratio,
              told.evidence, blind.frame_yaw);
  std::printf("[measured] not told: world axis %.1f deg off the cart's, ratio %.2f\n",
              deg(axisMisalignment(blind.body_axis_estimate, cart.body_axis + blind.yaw)), blind.ratio);
  EXPECT_GT(std::abs(told.yaw), 0.2);  // it did turn
  EXPECT_NEAR(told.frame_yaw, told.yaw, 1e-3);  // the last tick's yaw (the cart moved on after it)
  EXPECT_GT(told.evidence, 3.0);
  EXPECT_LT(told.ratio, 0.4);
  const double told_err = axisMisalignment(told.body_axis_estimate, cart.body_axis);
  const double blind_err = axisMisalignment(blind.body_axis_estimate, cart.body_axis + blind.yaw);
  EXPECT_NEAR(told_err, 0.0, 6.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(blind.frame_yaw, 0.0);
  EXPECT_GT(std::abs(blind_err), 10.0 * kPi / 180.0);
}
