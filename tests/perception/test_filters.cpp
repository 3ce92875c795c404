// State estimation: the robot's Kalman filter with odometry, latency and
// dropouts; the object's constant-velocity tracker with outlier gating; ages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/angles.hpp"
#include "perception/state_estimator.hpp"

namespace cp::perception {
namespace {

// The true robot path: an arc at 0.15 m/s turning at 0.3 rad/s.
cp::Pose2 truePose(double t) {
  const double v = 0.15, w = 0.3;
  return {1.0 + v / w * std::sin(w * t), 2.0 + v / w * (1 - std::cos(w * t)), wrapAngle(w * t)};
}

struct RunResult {
  double max_error_in_dropout = 0;
  double max_error_outside = 0;
  double max_fix_age = 0;
  double sum_sq_outside = 0;
  int n_outside = 0;
  double rmsOutside() const { return n_outside ? std::sqrt(sum_sq_outside / n_outside) : 0.0; }
};

// Odometry at 50 Hz with a 3 % scale error and a 0.02 rad/s heading bias
// (wheel slip); camera fixes at 30 Hz with 3 mm / 0.01 rad noise, delivered
// `latency` s after capture; frames [drop_from, drop_from + drop_count) lost.
RunResult runRobotScenario(bool use_odometry, double latency, int drop_from, int drop_count, unsigned seed) {
  RobotPoseFilter filter;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n_pos(0, 0.003), n_yaw(0, 0.01), n_odo(0, 0.0005);
  const double t_end = 6.0, odo_dt = 0.02, cam_dt = 1.0 / 30;
  struct Pending {
    double deliver, stamp;
    cp::Pose2 z;
  };
  std::vector<Pending> fixes;
  for (int k = 0; k * cam_dt < t_end; ++k) {
    if (k >= drop_from && k < drop_from + drop_count) continue;
    const double t = k * cam_dt;
    const cp::Pose2 p = truePose(t);
    fixes.push_back({t + latency, t, {p.x + n_pos(rng), p.y + n_pos(rng), wrapAngle(p.yaw + n_yaw(rng))}});
  }
  const double drop_start = drop_from * cam_dt, drop_end = (drop_from + drop_count) * cam_dt + latency;
  cp::Pose2 odom{0, 0, 0};
  cp::Pose2 prev_true = truePose(0);
  std::size_t next_fix = 0;
  RunResult r;
  for (double t = 0; t <= t_end; t += odo_dt) {
    const cp::Pose2 now_true = truePose(t);
    // Odometry integrates the true robot-frame increment with scale error and bias.
    const cp::Vec2 d = prev_true.rotateToLocal(now_true.position() - prev_true.position()) * 1.03;
    const double dyaw = angleDiff(now_true.yaw, prev_true.yaw) + 0.02 * odo_dt;
    odom = {odom.x + std::cos(odom.yaw) * d.x() - std::sin(odom.yaw) * d.y() + n_odo(rng),
            odom.y + std::sin(odom.yaw) * d.x() + std::cos(odom.yaw) * d.y() + n_odo(rng), wrapAngle(odom.yaw + dyaw)};
    prev_true = now_true;
    if (use_odometry) filter.addOdometry(t, odom);
    while (next_fix < fixes.size() && fixes[next_fix].deliver <= t + 1e-9) {
      filter.addFix(fixes[next_fix].stamp, fixes[next_fix].z);
      ++next_fix;
    }
    const RobotEstimate e = filter.estimate(t);
    if (!e.valid || t < 0.5) continue;
    const double err = (e.pose.position() - now_true.position()).norm();
    const bool in_dropout = t >= drop_start && t <= drop_end;
    (in_dropout ? r.max_error_in_dropout : r.max_error_outside) =
        std::max(in_dropout ? r.max_error_in_dropout : r.max_error_outside, err);
    if (in_dropout) r.max_fix_age = std::max(r.max_fix_age, e.fix_age);
    if (!in_dropout) {
      r.sum_sq_outside += err * err;
      ++r.n_outside;
    }
    EXPECT_TRUE(std::isfinite(e.pose.x) && std::isfinite(e.pose.yaw));
  }
  return r;
}

TEST(RobotPoseFilter, TenFrameDropoutStaysWithinTwoCentimetresWithOdometry) {
  const RunResult with = runRobotScenario(true, 0.06, 90, 10, 1);
  const RunResult without = runRobotScenario(false, 0.06, 90, 10, 1);
  std::printf("dropout of 10 frames, 60 ms latency: max error with odometry %.4f m (outside the dropout %.4f m), "
              "without odometry %.4f m; fix age reached %.3f s\n",
              with.max_error_in_dropout, with.max_error_outside, without.max_error_in_dropout, with.max_fix_age);
  EXPECT_LT(with.max_error_in_dropout, 0.02);
  EXPECT_LT(with.rmsOutside(), 0.005);
  EXPECT_GT(with.max_fix_age, 0.3);
  // Odometry is what bridges the gap.
  EXPECT_GT(without.max_error_in_dropout, with.max_error_in_dropout);
}

TEST(RobotPoseFilter, LateFixesAreAppliedAtTheirOwnStamp) {
  const RunResult late = runRobotScenario(true, 0.15, 1000, 0, 2);
  const RunResult none = runRobotScenario(true, 0.0, 1000, 0, 2);
  std::printf("no dropout: 150 ms latency rms %.4f m (max %.4f m); no latency rms %.4f m (max %.4f m)\n",
              late.rmsOutside(), late.max_error_outside, none.rmsOutside(), none.max_error_outside);
  // With fixes of 3 mm noise, the fused error stays at the fixes' noise level
  // whether they arrive at once or 150 ms late.
  EXPECT_LT(late.rmsOutside(), 0.005);
  EXPECT_LT(late.max_error_outside, 0.015);
  EXPECT_LT(late.rmsOutside(), none.rmsOutside() * 1.5 + 0.001);
}

TEST(RobotPoseFilter, RejectsAHalfMetreJumpAndRestartsWhenItPersists) {
  RobotFilterParams p;
  RobotPoseFilter f(p);
  double t = 0;
  for (; t < 1.0; t += 0.02) {
    f.addOdometry(t, {0, 0, 0});
    f.addFix(t, {1.0, 1.0, 0.2});
  }
  EXPECT_EQ(f.addFix(t, {1.5, 1.0, 0.2}), FixResult::RejectedOutlier);
  EXPECT_LT((f.estimate(t).pose.position() - cp::Vec2(1.0, 1.0)).norm(), 0.005);
  int restarted_after = -1;
  for (int i = 0; i < p.max_consecutive_rejections + 2 && restarted_after < 0; ++i) {
    t += 0.02;
    f.addOdometry(t, {0, 0, 0});
    if (f.addFix(t, {1.5, 1.0, 0.2}) == FixResult::Reinitialised) restarted_after = i + 2;
  }
  EXPECT_EQ(restarted_after, p.max_consecutive_rejections + 1);
  EXPECT_LT((f.estimate(t).pose.position() - cp::Vec2(1.5, 1.0)).norm(), 0.01);
}

TEST(RobotPoseFilter, BadAndOldFixesNeverPoisonTheEstimate) {
  RobotPoseFilter f;
  EXPECT_FALSE(f.estimate(0).valid);
  EXPECT_EQ(f.addFix(0.0, {NAN, 0, 0}), FixResult::RejectedInvalid);
  EXPECT_FALSE(f.estimate(0).valid);
  for (double t = 0; t < 3.0; t += 0.02) f.addOdometry(t, {0, 0, 0});
  EXPECT_EQ(f.addFix(2.9, {1, 2, 0}), FixResult::Initialised);
  EXPECT_EQ(f.addFix(0.1, {1, 2, 0}), FixResult::RejectedTooOld);
  f.addOdometry(3.0, {NAN, 0, 0});
  const RobotEstimate e = f.estimate(3.0);
  ASSERT_TRUE(e.valid);
  EXPECT_TRUE(isFinite(e.pose));
  EXPECT_NEAR(e.pose.x, 1.0, 1e-9);
}

TEST(RobotPoseFilter, StalenessRisesWhileNothingIsSeen) {
  RobotPoseFilter f;
  f.addFix(1.0, {0, 0, 0});
  const RobotEstimate a = f.estimate(1.1), b = f.estimate(2.0);
  EXPECT_NEAR(a.fix_age, 0.1, 1e-9);
  EXPECT_NEAR(b.fix_age, 1.0, 1e-9);
  EXPECT_GT(b.covariance(0, 0), a.covariance(0, 0));
  EXPECT_GT(b.age(), a.age());
}

TEST(ObjectTracker, RejectsAHalfMetreOutlierAndFollowsAPush) {
  ObjectTracker tr;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.003);
  double t = 0;
  int rejected = 0;
  double worst = 0;
  for (int k = 0; k < 120; ++k, t += 1.0 / 30) {
    const cp::Vec2 truth(2.0 + 0.1 * t, 1.0);  // pushed at 0.1 m/s
    cp::Vec2 z = truth + cp::Vec2(n(rng), n(rng));
    if (k == 60) z += cp::Vec2(0.5, 0.0);  // one wild fix
    const FixResult r = tr.addFix(t, z);
    if (k == 60) {
      EXPECT_EQ(r, FixResult::RejectedOutlier);
    }
    if (r == FixResult::RejectedOutlier) ++rejected;
    if (k > 10) worst = std::max(worst, (tr.estimate(t).position - truth).norm());
  }
  std::printf("object: %d fixes rejected, worst error %.4f m, velocity %.3f m/s\n", rejected, worst,
              tr.estimate(t).velocity.x());
  EXPECT_EQ(rejected, 1);
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(tr.estimate(t).velocity.x(), 0.1, 0.03);
}

TEST(ObjectTracker, AgeRisesAndExtrapolationStops) {
  ObjectTracker tr;
  for (int k = 0; k <= 30; ++k) tr.addFix(k / 30.0, {0.2 * k / 30.0, 0.0});  // 0.2 m/s
  const ObjectEstimate e1 = tr.estimate(1.1), e2 = tr.estimate(3.0), e3 = tr.estimate(10.0);
  EXPECT_NEAR(e1.age, 0.1, 1e-9);
  EXPECT_NEAR(e2.age, 2.0, 1e-9);
  EXPECT_GT(e2.position_covariance(0, 0), e1.position_covariance(0, 0));
  // Beyond the extrapolation horizon the object stays where it was heading.
  EXPECT_NEAR(e2.position.x(), e3.position.x(), 1e-9);
  EXPECT_LT(e3.position.x(), 0.2 + 0.2 * 0.5 + 0.02);
  EXPECT_EQ(e3.velocity, cp::Vec2::Zero());
}

// Two cameras with their own latencies: the onboard webcam's fixes (stamped
// 0.15 s before they arrive) come after the overhead camera's newer ones.
// Filtered in at their stamps they count almost as if they had come in
// order; dropped as too old (history_seconds 0: what the tracker did
// before), the estimate is the noisy overhead camera's alone.
TEST(ObjectTracker, ALateFixFromASlowerCameraIsFilteredInNotDropped) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1.0);
  struct Fix {
    double arrival, stamp;
    cp::Vec2 z;
    double sigma;
  };
  std::vector<Fix> fixes;
  const auto truth = [](double t) { return cp::Vec2(1.0 + 0.1 * t, 2.0); };
  for (int k = 0; k < 90; ++k) {  // overhead, 30 Hz, no latency, noisy
    const double t = k / 30.0;
    fixes.push_back({t, t, truth(t) + 0.02 * cp::Vec2(n(rng), n(rng)), 0.02});
  }
  for (int k = 0; k < 30; ++k) {  // onboard, 10 Hz, 0.15 s late, precise
    const double t = 0.05 + k / 10.0;
    fixes.push_back({t + 0.15, t, truth(t) + 0.004 * cp::Vec2(n(rng), n(rng)), 0.004});
  }
  const auto run = [&](bool by_arrival, double history_seconds) {
    std::vector<Fix> order = fixes;
    std::stable_sort(order.begin(), order.end(), [&](const Fix& a, const Fix& b) {
      return by_arrival ? a.arrival < b.arrival : a.stamp < b.stamp;
    });
    ObjectTrackerParams p;
    p.history_seconds = history_seconds;
    ObjectTracker tr(p);
    int late_accepted = 0;
    double err = 0;
    int m = 0;
    double newest = -1;
    for (const Fix& f : order) {
      const bool late = f.stamp < newest;
      const FixResult r = tr.addFix(f.stamp, f.z, f.sigma);
      if (late && r == FixResult::Accepted) ++late_accepted;
      newest = std::max(newest, f.stamp);
      if (f.stamp > 1.0) err += (tr.estimate(newest).position - truth(newest)).norm(), ++m;
    }
    return std::make_pair(late_accepted, err / m);
  };
  const double keep = ObjectTrackerParams{}.history_seconds;
  const auto [late_in_order, err_in_order] = run(false, keep);
  const auto [late_by_arrival, err_by_arrival] = run(true, keep);
  const auto [late_dropped, err_dropped] = run(true, 0.0);
  std::printf("[measured] mean object error after 1 s: fixes in stamp order %.4f m; by arrival (onboard 0.15 s "
              "late): filtered in at their stamps %.4f m (%d late fixes), dropped as too old %.4f m\n",
              err_in_order, err_by_arrival, late_by_arrival, err_dropped);
  EXPECT_EQ(late_in_order, 0);
  EXPECT_EQ(late_dropped, 0);
  EXPECT_GE(late_by_arrival, 28);  // every onboard fix (the first may come before any overhead one)
  EXPECT_LT(err_by_arrival, 0.8 * err_dropped);
  // The same information, so the same estimate once the late fix is in.
  ObjectTracker a, b;
  a.addFix(0.0, {0, 0});
  a.addFix(0.1, {0.01, 0});
  a.addFix(0.2, {0.02, 0}, 0.002);
  b.addFix(0.0, {0, 0});
  b.addFix(0.2, {0.02, 0}, 0.002);
  EXPECT_EQ(b.addFix(0.1, {0.01, 0}), FixResult::Accepted);
  EXPECT_LT((a.estimate(0.3).position - b.estimate(0.3).position).norm(), 1e-9);
  EXPECT_LT((a.estimate(0.3).velocity - b.estimate(0.3).velocity).norm(), 1e-9);
}

TEST(ObjectTracker, ALateFixIsGatedAtItsStampAndTooOldOnesAreDropped) {
  ObjectTrackerParams p;
  p.history_seconds = 0.5;
  ObjectTracker tr(p);
  for (int k = 0; k <= 30; ++k) tr.addFix(k / 30.0, {1.0, 1.0});
  // Late and wild: refused, without disturbing the estimate.
  EXPECT_EQ(tr.addFix(0.9, {1.5, 1.0}), FixResult::RejectedOutlier);
  EXPECT_LT((tr.estimate(1.0).position - cp::Vec2(1.0, 1.0)).norm(), 1e-3);
  // Older than the kept history.
  EXPECT_EQ(tr.addFix(0.3, {1.0, 1.0}), FixResult::RejectedTooOld);
  // A late fix never moves the age back: the newest stamp stays the newest.
  EXPECT_EQ(tr.addFix(0.8, {1.001, 1.0}), FixResult::Accepted);
  EXPECT_NEAR(tr.estimate(1.2).age, 0.2, 1e-9);
}

TEST(StateEstimator, StaleWhenNothingIsSeenAndRadiusSaysWhereItCameFrom) {
  StateEstimatorParams p;
  p.configured_object_radius = 0.17;
  StateEstimator est(p);
  EXPECT_TRUE(est.state(0).stale(0.5));
  OverheadObservation obs;
  obs.stamp = 1.0;
  obs.robot_seen = true;
  obs.robot = {1, 1, 0};
  obs.object_seen = true;
  obs.object_tag.tag_centre = {2, 1};
  obs.object_tag.tag_yaw = kPi / 2;
  est.addObservation(obs);
  EXPECT_FALSE(est.state(1.2).stale(0.5));
  EXPECT_TRUE(est.state(1.6).stale(0.5));
  EXPECT_DOUBLE_EQ(est.state(1.2).object_radius, 0.17);
  EXPECT_FALSE(est.state(1.2).radius_from_image);

  ObjectFootprint bad;
  bad.reason = "object touches the robot";
  est.setFootprint(bad);
  EXPECT_DOUBLE_EQ(est.state(1.2).object_radius, 0.17);
  EXPECT_NE(est.state(1.2).radius_note.find("touches"), std::string::npos);

  ObjectFootprint good;
  good.trustworthy = true;
  good.reason = "segmented footprint";
  good.radius = 0.21;
  good.offset_tag = {0.1, 0.0};  // the circle's centre lies 0.1 m along the tag's top
  est.setFootprint(good);
  obs.stamp = 1.5;
  est.addObservation(obs);
  const PerceptionState s = est.state(1.5);
  EXPECT_DOUBLE_EQ(s.object_radius, 0.21);
  EXPECT_TRUE(s.radius_from_image);
  // Tag yaw pi/2: the offset points to world +y. The tracker moves towards
  // the new centre (a 0.1 m step passes the gate), not onto the tag.
  EXPECT_GT(s.object.position.y(), 1.0);
}

TEST(StateEstimator, OnboardObjectIsPlacedThroughTheRobotEstimate) {
  StateEstimator est;
  OnboardObservation obs;
  obs.stamp = 1.0;
  obs.object_seen = true;
  obs.object = {0.8, 0.1, 0.0};  // robot frame
  est.addObservation(obs);
  EXPECT_FALSE(est.state(1.0).object.valid);  // no robot pose yet: cannot place it
  obs.robot_in_world_seen = true;
  obs.robot_in_world = {2.0, 1.0, kPi / 2};
  est.addObservation(obs);
  const PerceptionState s = est.state(1.0);
  ASSERT_TRUE(s.object.valid);
  EXPECT_NEAR(s.object.position.x(), 2.0 - 0.1, 1e-6);
  EXPECT_NEAR(s.object.position.y(), 1.0 + 0.8, 1e-6);
}

// A blind push much longer than the gap (the overhead camera loses a low
// object behind the robot for a metre or more): the object stays in front
// of the robot however far it drives, it does not fall back to its last fix
// once the robot is more than twice the contact distance past it.
TEST(StateEstimator, ABlindPushOfAMetreKeepsTheObjectInFrontOfTheRobot) {
  StateEstimatorParams p;
  p.contact_prediction_after = 0.2;
  p.configured_object_radius = 0.06;
  StateEstimator se(p);
  se.addOdometry(0.0, {0, 0, 0});
  se.addRobotFix(0.0, {0, 0, 0});
  se.addObjectFix(0.0, {0.29, 0.0});
  double worst = 0;
  for (int k = 1; k <= 100; ++k) {
    se.addOdometry(0.1 * k, {0.01 * k, 0, 0});  // 0.1 m/s for 10 s: 1 m
    if (k % 5 == 0) worst = std::max(worst, std::abs(se.state(0.1 * k).object.position.x() - (0.29 + 0.01 * k)));
  }
  std::printf("[measured] 1 m blind push: object at x %.3f (true 1.29), worst error on the way %.4f m\n",
              se.state(10.0).object.position.x(), worst);
  EXPECT_LT(worst, 0.01);
}

// The overhead camera over (0, 0), 2.2 m up; the robot (r 0.23, 0.30 high)
// touching a tin (top tag 0.072 m at 0.12 m): from the tin's nadir side it
// hides nothing of the tag; between the nadir and the tin it hides it (from
// 0.13 m before the nadir on: its top looks larger than its base); 0.2 m
// before the nadir, pushing towards it, only the tin's rim.
TEST(StateEstimator, TheOverheadViewSaysWhenTheRobotHidesTheObjectsTag) {
  StateEstimatorParams p;
  p.contact_prediction_after = 0.2;
  p.configured_object_radius = 0.06;
  TagMount tag;
  tag.size = 0.072;
  tag.height = 0.12;
  const auto hidden = [&](double robot_x, double object_x) {
    StateEstimator se(p);
    se.setOverheadView({0.0, 0.0, 2.2}, 0.30, tag);
    se.addOdometry(0.0, {0, 0, 0});
    se.addRobotFix(0.0, {robot_x, 0, 0});
    se.addObjectFix(0.0, {object_x, 0.0});
    return se.state(0.0).object_hidden_by_robot;
  };
  EXPECT_FALSE(hidden(-0.4, -0.4 + 0.29)) << "the object between the robot and the nadir";
  EXPECT_TRUE(hidden(-0.4, -0.4 - 0.29)) << "the robot between the nadir and the object";
  EXPECT_TRUE(hidden(0.5, 0.5 + 0.29)) << "the same on the other side";
  EXPECT_FALSE(hidden(-0.2, -0.2 + 0.29)) << "0.2 m before the nadir, pushing towards it: only the tin's rim";
  EXPECT_FALSE(hidden(0.5, 0.5 + 0.6)) << "far enough ahead of the robot";
  StateEstimator none(p);  // no overhead view (onboard only): never hidden
  none.addOdometry(0.0, {0, 0, 0});
  none.addRobotFix(0.0, {0.5, 0, 0});
  none.addObjectFix(0.0, {0.79, 0.0});
  EXPECT_FALSE(none.state(0.0).object_hidden_by_robot);
}

}  // namespace
}  // namespace cp::perception
