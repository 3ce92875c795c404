// [ours] The object's own disc in Eq. 2 (target_object_reserve): where the
// object is large against the corridor, Eq. 2's d_max bound (the robot's
// geometry alone) admits push lines whose chord takes the object's disc past
// the edge, on the inside of a bend.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "checkworld/box2d_push_world.hpp"
#include "control/controller_factory.hpp"
#include "control/target_point.hpp"
#include "core/angles.hpp"
#include "narrow_sine_trial.hpp"
#include "unit_sine_path.hpp"

using namespace cp;
using namespace cp::control;

namespace {
constexpr double kRR = 0.23;

Path sinePath() { return cp::control_test::unitSinePath(); }

/// How far (m) the object's disc, moved along the segment O-T, gets past the
/// corridor's edge at worst (<= 0: inside), sampled every centimetre.
double chordExcess(const Corridor& c, const Vec2& o, const Vec2& t, double r_o) {
  double worst = -std::numeric_limits<double>::infinity();
  const int n = std::max(1, static_cast<int>(std::ceil((t - o).norm() / 0.01)));
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = o + (static_cast<double>(k) / n) * (t - o);
    worst = std::max(worst, c.path().project(p).distance + r_o - 0.5 * c.width());
  }
  return worst;
}
}  // namespace

TEST(ObjectDMax, TheObjectsDiscKeepsItsReserveInside) {
  // w = 1.0 m, r_O 0.28, reserve 0.05: 0.5 - 0.28 - 0.05 = 0.17 m.
  EXPECT_NEAR(objectDMax(1.0, 0.28, 0.05), 0.17, 1e-12);
  // w = 1.4 m, r_O 0.10: 0.55 m (far above Eq. 2's bound there).
  EXPECT_NEAR(objectDMax(1.4, 0.10, 0.05), 0.55, 1e-12);
  // An object wider than the corridor leaves no feasible d_max.
  EXPECT_LT(objectDMax(0.5, 0.3, 0.05), 0.0);
  // Off: no bound.
  EXPECT_TRUE(std::isinf(objectDMax(1.0, 0.28, 0.0)));
  EXPECT_TRUE(std::isinf(objectDMax(1.0, 0.28, -0.1)));
  // Wider corridors and smaller objects never give less.
  EXPECT_LT(objectDMax(1.0, 0.28, 0.05), objectDMax(1.2, 0.28, 0.05));
  EXPECT_LT(objectDMax(1.0, 0.28, 0.05), objectDMax(1.0, 0.20, 0.05));
}

TEST(ObjectDMax, ALargeObjectsChordStaysInsideTheSinesBends) {
  // The protocol's sine at w = 1.0 m, an object of r_O 0.28 on the path,
  // target_margin 0.15 and target_min_d_max 0.05 as in `ours`: Eq. 2 alone
  // lets d_max reach 0.27 m, so chords across the bends take the disc past
  // the edge; with the object's reserve (0.05 m) every feasible chord keeps
  // it inside.
  const Path path = sinePath();
  const double r_o = 0.28;
  const Corridor c(path, 1.0, kRR, r_o);
  TargetPointConfig eq2;
  eq2.margin = 0.15;
  eq2.min_d_max = 0.05;
  TargetPointConfig with_object = eq2;
  with_object.object_reserve = 0.05;
  int n = 0, out_eq2 = 0, out_object = 0, feasible = 0;
  double worst_eq2 = -1.0, worst_object = -1.0, look_object = 0.0;
  for (double s = 0.2; s < path.length() - 0.3; s += 0.1) {
    const Vec2 o = path.pointAt(s);
    TargetPointSelector a(c, eq2), b(c, with_object);
    const TargetPoint ta = a.select(o), tb = b.select(o);
    ++n;
    const double ea = chordExcess(c, o, ta.point, r_o), eb = chordExcess(c, o, tb.point, r_o);
    worst_eq2 = std::max(worst_eq2, ea);
    worst_object = std::max(worst_object, eb);
    out_eq2 += ea > 0.0;
    out_object += eb > 0.0;
    feasible += tb.feasible;
    look_object += tb.lookahead;
    if (tb.feasible) {
      EXPECT_LE(tb.d_max, objectDMax(1.0, r_o, 0.05) + 1e-9) << s;
    }
  }
  std::printf("[measured] %d objects on the sine: chord past the edge %d (Eq. 2) / %d (object's reserve), "
              "worst %.3f / %.3f m, feasible %d, mean lookahead %.2f m\n",
              n, out_eq2, out_object, worst_eq2, worst_object, feasible, look_object / n);
  EXPECT_GT(out_eq2, 0);
  EXPECT_GT(worst_eq2, 0.02);
  EXPECT_EQ(out_object, 0);
  // The push still has somewhere to go: most objects get a target
  // decimetres ahead that satisfies both bounds.
  EXPECT_GT(feasible, 0.9 * n);
  EXPECT_GT(look_object / n, 0.3);
}

// Closed loop in control's check world: large objects (bounding radius
// 0.27-0.28 m: 0.22 m of room to each edge at w = 1.0 m) on the sine at
// w = 1.0 m, seed 42, the `ours` preset as it is (nothing set) against the
// same preset with the object's reserve off (Eq. 2 alone, as before):
// before, every one of the four was delivered with its disc 0.035-0.063 m
// past the edge on the inside of a bend; with the reserve, 0.020-0.027 m
// inside, and the robot inside too.
namespace {
std::vector<cp::checkworld::ObjectSpec> largeObjects() {
  std::vector<cp::checkworld::ObjectSpec> v;
  //          name            box    radius hx    hy    mass fric com_y fric_y
  v.push_back({"large_disc", false, 0.28, 0.1, 0.1, 2.0, 0.4, 0.0, 0.0});
  v.push_back({"large_drifting", false, 0.27, 0.1, 0.1, 1.5, 0.5, 0.0, 0.06});
  v.push_back({"large_box", true, 0.0, 0.20, 0.19, 2.0, 0.5, 0.0, 0.0});
  v.push_back({"large_offset_box", true, 0.0, 0.20, 0.18, 2.0, 0.5, 0.06, 0.0});
  return v;
}

struct Tally {
  int delivered = 0, inside = 0, robot_inside = 0;
  double worst_object = -1.0;
};

Tally runLarge(const char* label, const SkillParams& p) {
  Tally t;
  for (const auto& obj : largeObjects()) {
    const auto r = cp::control_test::narrowSineTrial(obj, p);
    std::printf("[measured] %s, sine w = 1.0, %-16s %s, object %.3f m, robot %.3f m past the edge, %.0f s\n", label,
                obj.name.c_str(), r.end_state.c_str(), r.max_object_violation, r.max_robot_violation, r.time);
    t.delivered += r.delivered;
    t.inside += r.delivered && r.max_object_violation <= 0.0;
    t.robot_inside += r.max_robot_violation <= 0.0;
    t.worst_object = std::max(t.worst_object, r.max_object_violation);
  }
  return t;
}
}  // namespace

TEST(ObjectRoomClosedLoop, OursKeepsALargeObjectInsideTheSineAtOneMetre) {
  SkillParams before;
  before.target_object_reserve = 0.0;
  before.explicit_keys = {"target_object_reserve"};
  const Tally old_law = runLarge("Eq. 2 alone", before);
  const Tally now = runLarge("ours", SkillParams{});
  std::printf("[measured] delivered with the object inside: %d of 4 (Eq. 2 alone), %d of 4 (ours)\n", old_law.inside,
              now.inside);
  EXPECT_EQ(now.delivered, 4);
  EXPECT_EQ(now.inside, 4);
  // The robot's own disc stays inside too (as corridor_guard_room keeps it).
  EXPECT_EQ(now.robot_inside, 4);
}

TEST(ObjectDMax, NeverLeavesAReplansNarrowCorridorWithoutATarget) {
  // The embedded scene's large box (r_O 0.195) in a replan 0.39 m wide:
  // no push keeps its disc 5 cm inside (objectDMax < 0), so the bound stays
  // at target_min_d_max and the selector chooses as Eq. 2 alone does.
  ASSERT_LT(objectDMax(0.39, 0.195, 0.05), 0.0);
  const Corridor c(Path({{0.0, 0.0}, {4.0, 0.0}}).resampled(0.05), 0.39, kRR, 0.195);
  TargetPointConfig eq2;
  eq2.margin = 0.15;
  eq2.min_d_max = 0.05;
  TargetPointConfig with_object = eq2;
  with_object.object_reserve = 0.05;
  for (double y : {0.0, 0.02, 0.04}) {
    TargetPointSelector a(c, eq2), b(c, with_object);
    const TargetPoint ta = a.select({1.0, y}), tb = b.select({1.0, y});
    EXPECT_EQ(ta.index, tb.index) << y;
    EXPECT_EQ(ta.feasible, tb.feasible) << y;
  }
}
