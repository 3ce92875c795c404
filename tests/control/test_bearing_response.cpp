// The bearing-keyed response model of `ours` (control/bearing_response.hpp):
// synthetic pushes through a known piecewise response (a disc pushing a box
// cart's faces passes on the face's normal within its friction cone, the
// cart's casters then roll it mostly along their axis), seeded noise. It
// recovers the cart's per-face response where the linear mobility of
// object_response.hpp, learned from the same pushes, does not; and the
// choice of bearing pushes the cart the wanted way, or first turns it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "control/bearing_response.hpp"
#include "control/object_response.hpp"
#include "core/angles.hpp"
#include "core/geometry.hpp"

using namespace cp;
using namespace cp::control;

namespace {

Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }
double heading(const Vec2& v) { return std::atan2(v.y(), v.x()); }
double deg(double rad) { return rad * 180.0 / kPi; }

/// A box cart (half-sizes 0.15 x 0.10 m) on casters: easy axis at `axis`
/// in its body frame, the motion across it `ratio` times the motion along.
struct Cart {
  double hx = 0.15, hy = 0.10, axis = 0.785, ratio = 0.15;
  double cone = 0.3;      // rad: the bumper's friction cone about the face normal
  double turn_gain = 12.0;  // rad/m per metre of lever arm x unit force: how it turns

  /// Pushed from contact bearing b (body frame): the motion's direction and the turn per metre.
  void respond(double b, Vec2& motion, double& rotation) const {
    const Vec2 r = unit(b);
    // The face the line from the centre at bearing b meets, its inward
    // normal, and the contact point on it.
    const bool x_face = std::abs(r.x()) * hy >= std::abs(r.y()) * hx;
    const Vec2 n = x_face ? Vec2(r.x() > 0 ? -1.0 : 1.0, 0.0) : Vec2(0.0, r.y() > 0 ? -1.0 : 1.0);
    const double s = x_face ? hx / std::abs(r.x()) : hy / std::abs(r.y());
    const Vec2 p = s * r;
    // The force: the push direction -b clamped into the cone about n.
    const double off = std::clamp(angleDiff(b + kPi, heading(n)), -cone, cone);
    const Vec2 f = unit(heading(n) + off);
    const Vec2 e = unit(axis), h(-e.y(), e.x());
    motion = (e * e.dot(f) + ratio * h * h.dot(f)).normalized();
    rotation = turn_gain * (p.x() * f.y() - p.y() * f.x());
  }
};

/// Pushes from bearings drawn uniformly round the cart, with Gaussian noise
/// on the motion's direction and on the rotation, into both models (the
/// linear model learns push -b to motion, as the skill feeds it).
void pushAround(const Cart& cart, BearingResponse& bearing, ObjectResponse* linear, std::mt19937_64& rng, int n,
                double nominal = 0.0, double spread = kPi) {
  std::uniform_real_distribution<double> db(nominal - spread, nominal + spread);
  std::normal_distribution<double> dir_noise(0.0, 3.0 * kPi / 180.0), rot_noise(0.0, 0.05);
  for (int i = 0; i < n; ++i) {
    const double b = db(rng);
    Vec2 d;
    double w = 0.0;
    cart.respond(b, d, w);
    const Vec2 d_noisy = unit(heading(d) + dir_noise(rng));
    bearing.observe(b, d_noisy, w + rot_noise(rng));
    if (linear) linear->observe(unit(b + kPi), d_noisy);
  }
}

/// Angle from bearing b to the nearest corner of the cart (rad).
double cornerDistance(const Cart& c, double b) {
  const double a = std::atan2(c.hy, c.hx);
  double best = kPi;
  for (double corner : {a, kPi - a, -a, -kPi + a}) best = std::min(best, std::abs(angleDiff(b, corner)));
  return best;
}

}  // namespace

TEST(BearingResponse, StartsAsTheIsotropicPrior) {
  BearingResponse m;
  for (int i = 0; i < BearingResponse::kBins; ++i) {
    const BearingPrediction p = m.atBin(i);
    EXPECT_NEAR(angleDiff(heading(p.direction), BearingResponse::binBearing(i) + kPi), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(p.rotation, 0.0);
    EXPECT_DOUBLE_EQ(p.evidence, 0.0);
  }
  // Between bins too, and bad input is ignored.
  EXPECT_NEAR(angleDiff(heading(m.predict(0.1).direction), 0.1 + kPi), 0.0, 0.01);
  m.observe(std::nan(""), Vec2::UnitX(), 0.0);
  m.observe(0.0, Vec2::Zero(), 0.0);
  EXPECT_DOUBLE_EQ(m.evidence(), 0.0);
}

// The diagonal cart (easy axis 0.785 rad in the body frame, ratio 0.15), 120
// pushes from bearings within 1.2 rad of pi (its -x face and the
// neighbouring ends of its +-y faces, as the skill pushes a cart from behind
// and relocates round it), 3 deg of direction noise and 0.05 rad/m of
// rotation noise. At every bin with evidence (at least 5 pushes) away from
// the corners (where the face touched changes within a kernel's width) the
// bearing model's direction is within 15 deg of the truth and its rotation
// within 0.3 rad/m; the linear mobility learned from the same pushes (memory
// and prior alike) is more than 30 deg off at some of them: a face passes on
// its normal whatever the push's angle, and the +y face rolls the cart the
// other way along its axis than the -y face, which no 2x2 map from the push
// direction can hold.
TEST(BearingResponse, RecoversABoxCartsPerFaceResponseWhereTheLinearModelDoesNot) {
  const Cart cart;
  BearingResponseConfig bc;
  bc.memory = 100.0;
  bc.width = 0.12;
  BearingResponse bearing(bc);
  ObjectResponseConfig lc;
  lc.memory = 100.0;
  lc.prior_weight = bc.prior_weight;
  ObjectResponse linear(lc);
  std::mt19937_64 rng(24);
  pushAround(cart, bearing, &linear, rng, 120, kPi, 1.2);

  double worst_bearing = 0.0, worst_linear = 0.0, worst_rotation = 0.0;
  int compared = 0;
  for (int i = 0; i < BearingResponse::kBins; ++i) {
    const double b = BearingResponse::binBearing(i);
    const BearingPrediction p = bearing.atBin(i);
    if (cornerDistance(cart, b) < 0.12 || p.evidence < 5.0) continue;
    Vec2 truth;
    double w = 0.0;
    cart.respond(b, truth, w);
    const double e_b = std::abs(angleDiff(heading(p.direction), heading(truth)));
    const Vec2 lin = linear.predictedMotion(unit(b + kPi));
    const double e_l = std::abs(angleDiff(heading(lin), heading(truth)));
    std::printf("[measured] bearing %5.2f rad (%4.1f pushes): truth %6.1f deg %5.2f rad/m, bearing model %5.1f deg off "
                "%5.2f rad/m, linear %5.1f deg off\n",
                b, p.evidence, deg(heading(truth)), w, deg(e_b), p.rotation, deg(e_l));
    worst_bearing = std::max(worst_bearing, e_b);
    worst_rotation = std::max(worst_rotation, std::abs(p.rotation - w));
    worst_linear = std::max(worst_linear, e_l);
    ++compared;
  }
  std::printf("[measured] %d bins: bearing model worst %.1f deg (rotation %.3f rad/m off), linear model worst %.1f deg "
              "(its axis %.1f deg, ratio %.2f)\n",
              compared, deg(worst_bearing), worst_rotation, deg(worst_linear), deg(linear.axisAngle()), linear.ratio());
  ASSERT_GE(compared, 6);
  EXPECT_LT(worst_bearing, 15.0 * kPi / 180.0);
  EXPECT_LT(worst_rotation, 0.3);
  EXPECT_GT(worst_linear, 30.0 * kPi / 180.0);
}

// Forgetting is local: pushes on one face do not wear away what was learned
// on the opposite one.
TEST(BearingResponse, PushingOneFaceKeepsWhatWasLearnedOnAnother) {
  BearingResponse m;
  for (int i = 0; i < 20; ++i) m.observe(0.0, unit(2.0), 1.0);  // from +x: moves at 2 rad, turns +1 rad/m
  const double before = m.atBin(0).evidence;
  for (int i = 0; i < 200; ++i) m.observe(kPi, unit(0.0), 0.0);  // from -x
  const BearingPrediction p = m.atBin(0);
  std::printf("[measured] evidence at bearing 0: %.2f before, %.2f after 200 pushes at pi\n", before, p.evidence);
  EXPECT_GT(p.evidence, 0.95 * before);
  EXPECT_NEAR(angleDiff(heading(p.direction), 2.0), 0.0, 0.2);
  EXPECT_GT(p.rotation, 0.7);
}

// With the prior alone the choice is the push from behind (straight at the
// wanted direction); the switching cost keeps the robot where it is among
// equal choices.
TEST(BearingChoice, ThePriorPushesFromBehind) {
  const BearingResponse m;
  const BearingChoiceConfig c;
  const double yaw = 0.4;
  const BearingChoice ch = chooseBearing(m, yaw, unit(1.0), 1.0 + kPi - yaw, c);
  EXPECT_NEAR(angleDiff(ch.bearing, 1.0 + kPi - yaw), 0.0, kPi / BearingResponse::kBins + 1e-9);
  EXPECT_LT(ch.error, 0.14);
}

// Learned on the diagonal cart from all round: with the turn left out
// (lookahead 0) the bearing chosen moves it (through the true response)
// within 8 deg of the best any allowed bearing achieves, for the easy axis
// from -45 to 45 deg off the way; and with its easy axis nearly across the
// way (1.0-1.2 rad off, where no push moves it along the way; push lines up
// to 1.4 rad off the way allowed) the chosen bearing is one whose true
// rotation turns the axis towards the way, at least as fast as the choice
// by the match alone (lookahead 0; measured: 1.0 rad off on one side, 0.53
// rad/m by the match alone, 1.14 rad/m with the turn predicted).
TEST(BearingChoice, PushesTheCartTheWantedWayOrFirstTurnsIt) {
  const Cart cart;
  BearingResponseConfig bc;
  bc.memory = 100.0;
  bc.width = 0.12;
  BearingResponse m(bc);
  std::mt19937_64 rng(5);
  pushAround(cart, m, nullptr, rng, 200);
  BearingChoiceConfig c;
  c.explore = 0.0;
  c.switch_cost = 0.0;
  c.lookahead = 0.0;
  const Vec2 wanted = Vec2::UnitX();
  double worst = 0.0;
  for (double off = -0.75; off <= 0.751; off += 0.25) {
    const double yaw = -cart.axis + off;  // the easy axis lies `off` from the way
    const BearingChoice ch = chooseBearing(m, yaw, wanted, 0.0, c);
    Vec2 d;
    double w = 0.0;
    cart.respond(ch.bearing, d, w);
    double best = kPi;
    for (int i = 0; i < 720; ++i) {
      const double b = -kPi + i * kPi / 360.0;
      if (std::abs(angleDiff(b + kPi + yaw, 0.0)) > c.max_steer) continue;
      Vec2 db;
      double wb = 0.0;
      cart.respond(b, db, wb);
      best = std::min(best, std::abs(angleDiff(yaw + heading(db), 0.0)));
    }
    const double err = std::abs(angleDiff(yaw + heading(d), 0.0));
    std::printf("[measured] axis %5.1f deg off the way: chosen moves it %5.1f deg off, the best %5.1f deg\n", deg(off),
                deg(err), deg(best));
    worst = std::max(worst, err - best);
  }
  EXPECT_LT(worst, 8.0 * kPi / 180.0);

  c.max_steer = 1.4;
  for (double across : {1.2, -1.2, 1.0, -1.0}) {
    const double yaw = -cart.axis + across;
    double rot[2] = {0.0, 0.0};
    for (int with_turn = 0; with_turn < 2; ++with_turn) {
      c.lookahead = with_turn ? 0.5 : 0.0;
      const BearingChoice ch = chooseBearing(m, yaw, wanted, 0.0, c);
      Vec2 d;
      cart.respond(ch.bearing, d, rot[with_turn]);
      std::printf("[measured] axis %4.0f deg off the way, lookahead %.1f m: bearing %5.2f rad, true rotation %5.2f rad/m\n",
                  deg(across), c.lookahead, ch.bearing, rot[with_turn]);
    }
    // The axis lies at yaw + axis = across: turning it towards the way is a rotation of the other sign.
    EXPECT_LT(rot[1] * across, -0.1);
    // The predicted turn never chooses a slower turn than the match alone.
    EXPECT_GE(-rot[1] * across, -rot[0] * across - 1e-9);
  }
}
