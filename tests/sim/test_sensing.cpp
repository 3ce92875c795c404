// Sensing models: perfect is the truth; noisy is seeded, late by its latency,
// noisy by its sigma, and drops out at its rate.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/sensing.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

namespace {
const ObjectSpec& box() {
  return cp::test::defaultObject("large_box");
}
}  // namespace

TEST(Sensing, PerfectIsTheTruth) {
  World w(WorldParams{}, box(), nullptr, Pose2{0, 0, 0}, Pose2{1, 0.5, 0.3}, 1);
  auto s = makePerfectSensing();
  w.setCommand({0.1, 0, 0.1});
  w.step(1.0);
  const Observation o = s->sense(w);
  EXPECT_EQ(o.t, w.time());
  EXPECT_EQ(o.robot.x, w.robotPose().x);
  EXPECT_EQ(o.object, w.objectCentre());
  EXPECT_EQ(o.object_radius, w.objectRadius());
  EXPECT_EQ(o.object_yaw, w.objectPose().yaw);
  EXPECT_TRUE(o.robot_seen && o.object_seen);
}

// The object's yaw (what its tag gives) with the yaw sigma's noise, and the
// same position noise draw for draw whatever that sigma (its own stream).
TEST(Sensing, NoisyReportsTheObjectsYawWithItsSigma) {
  NoiseParams np, wide;
  np.latency = wide.latency = 0.0;
  np.yaw_sigma = 0.01;
  wide.yaw_sigma = 0.2;
  World w(WorldParams{}, box(), nullptr, Pose2{0, 0, 0}, Pose2{1, 0.5, 0.3}, 1);
  auto s = makeNoisySensing(np, 5), s_wide = makeNoisySensing(wide, 5);
  double sum2 = 0.0;
  for (int k = 0; k < 500; ++k) {
    w.step(0.02);
    const Observation o = s->sense(w), o_wide = s_wide->sense(w);
    ASSERT_TRUE(std::isfinite(o.object_yaw));
    sum2 += std::pow(angleDiff(o.object_yaw, w.objectPose().yaw), 2);
    EXPECT_EQ(o.object, o_wide.object);
    EXPECT_EQ(o.robot.x, o_wide.robot.x);
  }
  EXPECT_NEAR(std::sqrt(sum2 / 500.0), 0.01, 0.003);
}

TEST(Sensing, NoisyHasItsLatencyNoiseAndDropouts) {
  NoiseParams np;
  np.latency = 0.1;
  np.position_sigma = 0.01;
  np.dropout_prob = 0.1;
  World w(WorldParams{}, box(), nullptr, Pose2{0, 0, 0}, Pose2{3, 3, 0}, 1);
  auto s = makeNoisySensing(np, 9);
  w.setCommand({0.2, 0, 0});
  std::vector<double> truth_x;
  double sum = 0.0, sum2 = 0.0;
  int n = 0, robot_drops = 0, object_drops = 0;
  for (int k = 0; k < 2000; ++k) {
    w.step(0.02);
    truth_x.push_back(w.robotPose().x);
    const Observation o = s->sense(w);
    if (k > 100) {
      EXPECT_NEAR(o.t, w.time() - 0.1, 1e-9);
      robot_drops += !o.robot_seen;
      object_drops += !o.object_seen;
      if (o.robot_seen) {
        const double err = o.robot.x - truth_x[truth_x.size() - 1 - 5];  // 5 ticks = 0.1 s ago
        sum += err;
        sum2 += err * err;
        ++n;
      }
    }
  }
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  std::cout << "noise sigma " << sigma << ", robot dropouts " << robot_drops << ", object dropouts "
            << object_drops << "\n";
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(sigma, 0.01, 0.001);
  EXPECT_NEAR(robot_drops / 1899.0, 0.1, 0.025);
  EXPECT_NEAR(object_drops / 1899.0, 0.1, 0.025);
}

TEST(Sensing, NoisyIsSeeded) {
  auto run = [](std::uint64_t seed) {
    World w(WorldParams{}, box(), nullptr, Pose2{0, 0, 0}, Pose2{1, 0, 0}, 1);
    auto s = makeNoisySensing(NoiseParams{}, seed);
    std::vector<double> xs;
    for (int k = 0; k < 50; ++k) {
      w.step(0.05);
      xs.push_back(s->sense(w).object.x());
    }
    return xs;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(Sensing, BadNoiseParametersAreInputErrors) {
  NoiseParams np;
  np.dropout_prob = 1.5;
  EXPECT_THROW(makeNoisySensing(np, 1), InputError);
  np = NoiseParams{};
  np.position_sigma = -1;
  EXPECT_THROW(makeNoisySensing(np, 1), InputError);
}
