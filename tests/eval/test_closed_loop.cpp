// Closed-loop trials of the skill (`ours`, the product's default) in the
// simulated world: the paper's protocol at a few settings, fixed seeds, and
// bit-for-bit reproducibility.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "control/controller_factory.hpp"
#include "control/object_response.hpp"
#include "control/reactive_controller.hpp"
#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"
#include "sim/object_set.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"
#include "ours_in_world.hpp"

using namespace cp;
using namespace cp::eval;

using cp::test::defaultObjects;

namespace {
TrialResult run(const std::string& path, double width, const std::string& object, std::uint64_t seed) {
  TrialConfig cfg;
  const TrialSpec spec{"ours", path, width, object, 0, seed};
  const TrialResult r = runTrial(spec, cp::test::defaultObject(object), cfg);
  std::printf("[measured] %s w=%.1f %s seed=%llu: delivered=%d violated=%d time=%.1fs error=%.3fm (%s)\n",
              path.c_str(), width, object.c_str(), static_cast<unsigned long long>(seed), r.delivered,
              r.corridor_violated, r.time_s, r.final_error_m, r.reason.c_str());
  return r;
}
}  // namespace

class ClosedLoop : public ::testing::TestWithParam<std::tuple<std::string, double, std::string>> {};

TEST_P(ClosedLoop, SkillDeliversWithoutViolation) {
  const auto& [path, width, object] = GetParam();
  for (std::uint64_t seed : {11u, 12u}) {
    const TrialResult r = run(path, width, object, seed);
    EXPECT_TRUE(r.delivered) << "seed " << seed << ": " << r.reason;
    EXPECT_FALSE(r.corridor_violated) << "seed " << seed << ": max violation " << r.max_violation_m;
  }
}

INSTANTIATE_TEST_SUITE_P(
    TableIProtocol, ClosedLoop,
    ::testing::Values(std::make_tuple("straight", 1.6, "small_cylinder"), std::make_tuple("straight", 1.6, "large_box"),
                      std::make_tuple("straight", 1.6, "long_box_offset_com"), std::make_tuple("sine", 1.8, "small_cylinder"),
                      std::make_tuple("sine", 1.8, "large_box"), std::make_tuple("sine", 1.8, "long_box_offset_com"),
                      // The rail that no push direction turns: delivered because the robot
                      // steers it by turning (control/README.md, "Steering by turning"); with
                      // push_yaw_steer_gain 0 all four of these trials end "no progress".
                      std::make_tuple("straight", 1.4, "wheeled_toy"), std::make_tuple("sine", 1.4, "wheeled_toy")));

TEST(ClosedLoopDeterminism, SameSeedSameTrialBitForBit) {
  const TrialResult a = run("sine", 1.6, "large_box", 7);
  const TrialResult b = run("sine", 1.6, "large_box", 7);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.robot_path_m, b.robot_path_m);
  EXPECT_EQ(a.object_path_m, b.object_path_m);
  EXPECT_EQ(a.final_error_m, b.final_error_m);
  const TrialResult c = run("sine", 1.6, "large_box", 8);
  EXPECT_NE(a.robot_path_m, c.robot_path_m);  // the seed does change the trial
}

// `eval --sensing vision`: the trial renders its overhead camera every tick
// and runs the real perception (detector, floor poses, state estimator)
// through the same session as `run`; the embedded scene's tags.
TEST(ClosedLoopVision, ATrialWithTheRenderedCameraDelivers) {
  TrialConfig cfg;
  cfg.sensing = "vision";
  const pipeline::Scene scene = pipeline::loadScene(pipeline::defaultScenePath());
  cfg.vision.tags = scene.tags;
  cfg.vision.perception = scene.perception;
  const TrialSpec spec{"ours", "straight", 1.6, "large_box", 0, 21};
  const TrialResult r = runTrial(spec, cp::test::defaultObject("large_box"), cfg);
  std::printf("[measured] vision trial: delivered=%d violated=%d time=%.1fs error=%.3fm (%s)\n", r.delivered,
              r.corridor_violated, r.time_s, r.final_error_m, r.reason.c_str());
  EXPECT_TRUE(r.delivered) << r.reason;
  EXPECT_GT(r.time_s, 5.0) << "the push ran (the camera saw robot and object)";
}

// What `ours` learns of an object's response (control/object_response.hpp)
// in the simulator's physics: the skill pushes along the sine (w = 1.4 m,
// perfect sensing, 30 Hz, the controller stepping sim::World directly) and,
// on every push tick once it has learned from 3 pushes, its estimate is
// compared with the truth. The caster cart whose easy axis lies on its
// diagonal (0.30 x 0.20 m, 1.2 kg, ratio 0.15, axis 0.785 rad in its body
// frame), from five start yaws: measured, pooled median axis error 17.1 deg
// over 1554 push ticks, median learned ratio 0.29 (the truth 0.15: the push
// direction it learns from is R->O, and the force a face passes on is not;
// while the robot relocates the cart turns unseen); an isotropic box of the
// same size: median ratio 0.95. The cart is not delivered (control/README.md,
// "Learning each object's response").
namespace {
struct Learned {
  std::vector<double> axis_error, ratio;
  double median(std::vector<double> v) const {
    std::sort(v.begin(), v.end());
    return v.empty() ? kNaN : v[v.size() / 2];
  }
};

sim::ObjectSpec boxObject(const std::string& name, double lx, double ly, double mass, double ratio, double axis) {
  sim::ObjectSpec s;
  s.name = name;
  sim::ObjectPart part;
  part.vertices = {{-lx / 2, -ly / 2}, {lx / 2, -ly / 2}, {lx / 2, ly / 2}, {-lx / 2, ly / 2}};
  s.parts = {part};
  s.mass = mass;
  s.friction.coefficient = 0.4;
  s.friction.easy_axis_ratio = ratio;
  s.friction.easy_axis_yaw = axis;
  s.bounding_radius = std::hypot(lx / 2, ly / 2);
  return s;
}

void learnAlongTheSine(const sim::ObjectSpec& spec, double start_yaw, Learned& out, bool print) {
  cp::test::OursInWorld setup(spec, start_yaw);
  sim::World& world = setup.world();
  constexpr double kDt = 1.0 / 30.0;
  for (int k = 0; k < 90 * 30; ++k) {
    const double t = k * kDt;
    const control::SkillOutput o = setup.controller().step(
        control::SkillInput{t, world.robotPose(), world.objectCentre(), spec.bounding_radius, true});
    if (o.state == control::PushState::Done || o.state == control::PushState::Failed) break;
    const control::ObjectResponse& m = setup.ours().response();
    const double truth = world.objectPose().yaw + spec.friction.easy_axis_yaw;
    if (m.evidence() >= 3.0 && o.state == control::PushState::Push) {
      out.axis_error.push_back(std::abs(control::axisMisalignment(m.axisAngle(), truth)));
      out.ratio.push_back(m.ratio());
    }
    if (print && k % 150 == 0)
      std::printf("[measured] %s t=%4.0fs object (%.2f, %.2f) true axis %6.1f deg, learned %6.1f deg, ratio %.2f, %4.1f pushes\n",
                  spec.name.c_str(), t, world.objectCentre().x(), world.objectCentre().y(),
                  180.0 / kPi * control::axisMisalignment(truth, 0.0), 180.0 / kPi * m.axisAngle(), m.ratio(),
                  m.evidence());
    world.setCommand(o.cmd);
    world.step(kDt);
  }
}
}  // namespace

TEST(ClosedLoopResponse, OursLearnsTheDiagonalCartsRollingAxisAndTellsItFromABox) {
  const sim::ObjectSpec cart = boxObject("diagonal_cart", 0.30, 0.20, 1.2, 0.15, 0.785);
  const sim::ObjectSpec box = boxObject("isotropic_box", 0.30, 0.25, 2.0, 1.0, 0.0);
  Learned on_cart, on_box;
  for (double yaw : {0.3, 1.0, -0.5, 2.0, -1.2}) {
    learnAlongTheSine(cart, yaw, on_cart, yaw == 2.0);
    learnAlongTheSine(box, yaw, on_box, false);
  }
  const double cart_error = on_cart.median(on_cart.axis_error), cart_ratio = on_cart.median(on_cart.ratio);
  const double box_ratio = on_box.median(on_box.ratio);
  std::printf("[measured] diagonal cart: median axis error %.1f deg over %zu push ticks, median ratio %.2f; box: median ratio %.2f\n",
              180.0 / kPi * cart_error, on_cart.axis_error.size(), cart_ratio, box_ratio);
  ASSERT_GT(on_cart.axis_error.size(), 200u);
  EXPECT_LT(cart_error, 30.0 * kPi / 180.0);
  EXPECT_LT(cart_ratio, 0.5);
  EXPECT_GT(box_ratio, 0.85);
}
