// Online adaptation (Sec. V-A/B): the push Gaussian and mu_gamma, alone and
// inside the controller pushing a synthetic object that drifts to one side.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/adaptation.hpp"
#include "control/controller_factory.hpp"
#include "core/angles.hpp"

using namespace cp;
using namespace cp::control;

TEST(Adaptation, StartsAtThePrior) {
  const AlphaGaussian g{SkillParams{}};
  EXPECT_DOUBLE_EQ(g.mu(), kPi);
  EXPECT_NEAR(g.sigma(), kPi / 3, 1e-12);
  EXPECT_DOUBLE_EQ(GammaMean{SkillParams{}}.mu(), 0.0);
}

TEST(Adaptation, MuGammaConvergesToAConsistentDrift) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  GammaMean m{SkillParams{}};
  for (int i = 0; i < 300; ++i) m.observe(0.25 + noise(rng));
  EXPECT_NEAR(m.mu(), 0.25, 0.03);
}

TEST(Adaptation, SigmaStaysWithinItsBoundsUnderNoisyInput) {
  SkillParams p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> any(-kPi, kPi);
  std::normal_distribution<double> near_pi(kPi, 0.01);
  AlphaGaussian g(p);
  for (int i = 0; i < 2000; ++i) {
    g.observe(i < 1000 ? any(rng) : near_pi(rng));  // wild, then almost constant
    ASSERT_GE(g.sigma(), p.sigma_alpha_min - 1e-12);
    ASSERT_LE(g.sigma(), p.sigma_alpha_max + 1e-12);
    ASSERT_TRUE(std::isfinite(g.mu()));
  }
  EXPECT_NEAR(g.sigma(), p.sigma_alpha_min, 1e-9);  // constant input: down to the floor (prior forgotten)
}

TEST(Adaptation, AKeptPriorHoldsSigmaAboveTheFloor) {
  SkillParams p;
  p.forget_prior = false;
  AlphaGaussian g(p);
  for (int i = 0; i < 1000; ++i) g.observe(kPi - 0.1);
  // 5 prior observations of variance (pi/3)^2 against ~50 remembered ones.
  const double expected = std::sqrt(p.prior_weight * p.sigma_alpha0 * p.sigma_alpha0 / (p.prior_weight + 50.0));
  EXPECT_NEAR(g.sigma(), expected, 0.02);
  EXPECT_GT(g.sigma(), p.sigma_alpha_min);
}

TEST(Adaptation, OneOutlierDoesNotCollapseOrThrowTheGaussian) {
  SkillParams p;
  AlphaGaussian g(p);
  g.observe(kPi - 1.5);  // one wild first observation
  EXPECT_GT(g.sigma(), 0.5 * p.sigma_alpha0);
  EXPECT_LT(std::abs(angleDiff(g.mu(), kPi)), 0.3);
  // After consistent data, one outlier moves mu and sigma only a little.
  for (int i = 0; i < 200; ++i) g.observe(kPi - 0.2);
  const double mu = g.mu(), sigma = g.sigma();
  g.observe(0.5);
  EXPECT_LT(std::abs(angleDiff(g.mu(), mu)), 0.1);
  EXPECT_LT(g.sigma(), sigma + 0.5);
  EXPECT_GT(g.sigma(), 0.5 * sigma);
}

TEST(Adaptation, LearnsTheMeanOfAlphasAcrossTheWrap) {
  AlphaGaussian g{SkillParams{}};
  for (int i = 0; i < 400; ++i) g.observe(i % 2 ? kPi - 0.1 : -kPi + 0.05);  // both sides of pi
  EXPECT_LT(std::abs(angleDiff(g.mu(), kPi - 0.025)), 0.02);
}

namespace {
// A kinematic world: the robot moves as commanded; when its disc overlaps the
// object's, the object is pushed out along the contact normal rotated by
// `drift` (an object that consistently slides to one side).
struct DriftRun {
  double mu_gamma = 0.0;
  double mean_gamma = 0.0;      // second half of the run
  double mean_abs_gamma = 0.0;
  double rms_unexpected = 0.0;  // rms of gamma - mu_gamma: the motion the object was not expected to make
  double final_lateral = 0.0;   // object's distance from the straight path at the end
  double progress = 0.0;
};

DriftRun pushDrifting(const std::string& controller, double drift, unsigned seed, int drift_from_tick = 0,
                      int measure_ticks = 600) {
  const double r_r = 0.23, r_o = 0.12;
  const Corridor corridor(Path({Vec2(0, 0), Vec2(12, 0)}).resampled(0.05), 1.8, r_r, r_o);
  auto ctrl = makeController(controller, SkillParams{});
  ctrl->reset(corridor, Vec2(12, 0));
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.002);
  Pose2 robot{-0.40, 0.0, 0.0};
  Vec2 object(0, 0);
  DriftRun run;
  double sum = 0.0, sum_abs = 0.0, sum_sq = 0.0;
  int n = 0;
  const double dt = 0.05;
  const int ticks = 1200;
  for (int k = 0; k < ticks; ++k) {
    SkillInput in{k * dt, Pose2{robot.x + noise(rng), robot.y + noise(rng), robot.yaw},
                  object + Vec2(noise(rng), noise(rng)), r_o, true};
    const SkillOutput out = ctrl->step(in);
    const Vec2 v = robot.rotateToWorld(Vec2(out.cmd.vx, out.cmd.vy));
    robot.x += v.x() * dt;
    robot.y += v.y() * dt;
    robot.yaw = wrapAngle(robot.yaw + out.cmd.wz * dt);
    const Vec2 d = object - robot.position();
    const double pen = r_r + r_o - d.norm();
    if (pen > 0.0) {
      const Vec2 nrm = d.normalized();
      const double dr = k >= drift_from_tick ? drift : 0.0;
      const double c = std::cos(dr), s = std::sin(dr);
      object += pen * Vec2(c * nrm.x() - s * nrm.y(), s * nrm.x() + c * nrm.y());
    }
    if (k >= std::max(drift_from_tick, ticks / 2) && k < std::max(drift_from_tick, ticks / 2) + measure_ticks &&
        std::isfinite(out.gamma)) {
      sum += out.gamma;
      sum_abs += std::abs(out.gamma);
      sum_sq += (out.gamma - out.mu_gamma) * (out.gamma - out.mu_gamma);
      ++n;
    }
    run.mu_gamma = out.mu_gamma;
  }
  run.mean_gamma = n ? sum / n : 0.0;
  run.mean_abs_gamma = n ? sum_abs / n : 0.0;
  run.rms_unexpected = n ? std::sqrt(sum_sq / n) : 0.0;
  run.final_lateral = std::abs(object.y());
  run.progress = object.x();
  return run;
}
}  // namespace

// Eq. 6 acts on gamma - mu_gamma: it corrects deviations from the expected
// motion. Measured in the first 5-20 s after a drift appears (mid-push).
// Note: no_compensation also drops the Eq. 7 speed modulation.
TEST(Adaptation, ControllerLearnsADriftAndCompensationReducesTheError) {
  const double drift = 0.3;  // rad: the object slides 17 degrees off the push direction
  const DriftRun steady = pushDrifting("no_compensation", drift, 5);
  std::printf("steady drift, no_compensation: mu_gamma %.3f  mean gamma %.3f  progress %.2f m\n", steady.mu_gamma,
              steady.mean_gamma, steady.progress);
  // mu_gamma learns the drift the robot experiences: same sign, at least half
  // the drift, and the running mean of the gammas it saw.
  EXPECT_GT(steady.mu_gamma, 0.5 * drift);
  EXPECT_NEAR(steady.mu_gamma, steady.mean_gamma, 0.1);
  EXPECT_GT(steady.progress, 2.0);
  for (int window : {100, 200, 400}) {  // ticks of 0.05 s after the drift starts
    const DriftRun with = pushDrifting("paper", drift, 5, 600, window);
    const DriftRun without = pushDrifting("no_compensation", drift, 5, 600, window);
    std::printf("%4.0f s after the drift starts: paper mean|gamma| %.3f rms(gamma-mu_gamma) %.3f | "
                "no_compensation %.3f %.3f\n",
                window * 0.05, with.mean_abs_gamma, with.rms_unexpected, without.mean_abs_gamma,
                without.rms_unexpected);
    EXPECT_LT(with.mean_abs_gamma, without.mean_abs_gamma) << window;
    EXPECT_LT(with.rms_unexpected, without.rms_unexpected) << window;
  }
}
