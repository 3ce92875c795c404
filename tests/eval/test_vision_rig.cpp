// The cameras of `eval --sensing vision --camera onboard|both`: the tags the
// protocol world gets for a camera on the robot (anchors on posts around the
// path, tags on the object's faces), that the onboard camera sees anchors
// along the whole path, and one onboard trial end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"
#include "eval/vision_rig.hpp"
#include "sim/object_set.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::eval;

using cp::test::defaultObjects;

namespace {
Vec2 facing(const TagMount3d& t) {
  const Eigen::Vector3d n = t.T_parent_tag.linear().col(2);
  return {n.x(), n.y()};
}
Vec2 centreOf(const TagMount3d& t) { return t.T_parent_tag.translation().head<2>(); }
}  // namespace

TEST(ProtocolAnchors, StandOutsideEveryCorridorFacingThePath) {
  const ProtocolAnchorParams p;
  for (const std::string name : {"straight", "sine"}) {
    const Path path = protocolPath(name);
    const auto anchors = protocolAnchors(path, p);
    ASSERT_GE(anchors.size(), 12u) << name;
    std::set<int> ids;
    for (const auto& a : anchors) {
      ids.insert(a.id);
      EXPECT_GE(a.id, p.first_id);
      EXPECT_EQ(a.mount, perception::AnchorTag::Mount::Wall);
      const Vec2 at(a.x, a.y);
      // Beyond the widest corridor of the protocol (1.8 m: 0.9 m each side).
      EXPECT_GT((path.project(at).point - at).norm(), 1.4) << name << " anchor " << a.id;
      // Facing the nearest path point (into the box), not away from it.
      const Vec2 n(std::cos(a.yaw), std::sin(a.yaw));
      EXPECT_GT(n.dot(path.project(at).point - at), 0.0) << name << " anchor " << a.id;
    }
    EXPECT_EQ(ids.size(), anchors.size()) << "ids are unique";
  }
}

TEST(ObjectFaceTags, OneTagPerFaceSizedToTheObject) {
  // The large box (0.30 x 0.25, 0.25 high): a 0.12 m tag on each of its four
  // sides, facing out, centred on the side, at 0.9 height - size / 2.
  const auto box = objectFaceTags(cp::test::defaultObject("large_box"), {});
  ASSERT_EQ(box.size(), 4u);
  std::set<int> ids;
  for (const auto& t : box) {
    ids.insert(t.id);
    EXPECT_DOUBLE_EQ(t.size, 0.12);
    EXPECT_NEAR(t.T_parent_tag.translation().z(), 0.9 * 0.25 - 0.06, 1e-9);
    const Vec2 c = centreOf(t), n = facing(t);
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(c.dot(n)), std::abs(n.x()) > 0.5 ? 0.15 : 0.125, 1e-3) << "on the side";
    EXPECT_NEAR(std::abs(c.x() * n.y() - c.y() * n.x()), 0.0, 1e-3) << "centred";
    EXPECT_GT(c.dot(n), 0.0) << "facing out";
  }
  EXPECT_EQ(ids.size(), 4u);
  // The tin of the paper's set (r = 0.06 m, 0.12 m high): four cards
  // touching its round side, as large as its height allows.
  const auto tin = objectFaceTags(cp::test::defaultObject("small_cylinder"), {});
  ASSERT_EQ(tin.size(), 4u);
  for (const auto& t : tin) {
    EXPECT_NEAR(t.size, 0.096, 1e-9);
    EXPECT_NEAR(centreOf(t).norm(), 0.06, 1e-6);
    EXPECT_NEAR(centreOf(t).normalized().dot(facing(t)), 1.0, 1e-9);
  }
  // The L of two boxes: no tag on the sides inside the L, none twice where
  // the boxes share a side (no two tags of one direction overlap).
  const sim::ObjectSpec& l = cp::test::defaultObject("l_shape");
  const auto ls = objectFaceTags(l, {});
  EXPECT_GE(ls.size(), 6u);
  for (std::size_t i = 0; i < ls.size(); ++i) {
    const Vec2 body = centreOf(ls[i]) + l.bounding_centre;
    EXPECT_FALSE(l.contains(body + 0.005 * facing(ls[i]))) << "tag " << ls[i].id << " faces into the object";
    for (std::size_t j = 0; j < i; ++j) {
      if (facing(ls[i]).dot(facing(ls[j])) < 0.999) continue;
      EXPECT_GE((centreOf(ls[i]) - centreOf(ls[j])).norm(), 0.5 * (ls[i].size + ls[j].size) - 1e-3)
          << "tags " << ls[j].id << " and " << ls[i].id << " overlap";
    }
  }
}

// The onboard camera of data/scene_onboard.yaml, pushing along either path
// (the robot 0.35 m behind the object, facing along the path), sees at
// least three anchors at every point, each at least 20 px wide and face on
// enough to be read (geometry only: the closed-loop trial below detects them).
TEST(ProtocolAnchors, TheOnboardCameraSeesThemAllAlongThePath) {
  const VisionTrialSetup setup = embeddedVisionSetup("onboard");
  const sim::ObjectSpec& object = cp::test::defaultObject("small_cylinder");
  for (const std::string name : {"straight", "sine"}) {
    const Path path = protocolPath(name);
    const VisionRig rig = makeVisionRig(path, object, setup, {}, 0.23, 1);
    ASSERT_TRUE(rig.onboard && rig.tracker && !rig.overhead);
    const CameraIntrinsics& K = rig.onboard->intrinsics();
    int fewest = 1 << 20;
    double fewest_at = 0;
    for (double s = 0.0; s <= path.length(); s += 0.1) {
      const Vec2 tan = path.tangentAt(s);
      const Vec2 r = path.pointAt(s) - 0.35 * tan;
      const Pose2 robot{r.x(), r.y(), std::atan2(tan.y(), tan.x())};
      const Eigen::Vector3d cam = rig.onboard->cameraPose(robot).translation();
      int seen = 0;
      for (const auto& a : rig.tags.anchors) {
        const Eigen::Isometry3d T = a.pose();
        const Eigen::Vector3d c = T.translation(), n = T.linear().col(2), right = T.linear().col(0);
        const Eigen::Vector3d to_cam = (cam - c).normalized();
        if (n.dot(to_cam) < 0.4) continue;  // seen from behind or too obliquely (> 66 deg)
        cv::Point2d l, rt;
        if (!rig.onboard->project(c - 0.5 * a.size * right, robot, l) ||
            !rig.onboard->project(c + 0.5 * a.size * right, robot, rt))
          continue;
        const auto inside = [&](const cv::Point2d& q) { return q.x >= 0 && q.y >= 0 && q.x < K.width && q.y < K.height; };
        if (inside(l) && inside(rt) && std::hypot(rt.x - l.x, rt.y - l.y) >= 20.0) ++seen;
      }
      if (seen < fewest) fewest = seen, fewest_at = s;
    }
    std::printf("[measured] %s: at least %d anchors in the onboard view all along the path (fewest at s = %.1f m), "
                "%zu anchors\n",
                name.c_str(), fewest, fewest_at, rig.tags.anchors.size());
    EXPECT_GE(fewest, 3) << name << " at s = " << fewest_at;
  }
}

TEST(VisionSetup, ABadCameraIsRefusedNamingTheOption) {
  try {
    embeddedVisionSetup("ceiling");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--camera"), std::string::npos) << e.what();
  }
}

// `eval --sensing vision --camera onboard`: only the camera on the robot is
// rendered, its view runs the real perception (face tags for the
// object, the protocol's anchors for the robot's pose, odometry between),
// through the same session as `run`.
TEST(ClosedLoopVision, AnOnboardTrialDelivers) {
  TrialConfig cfg;
  cfg.sensing = "vision";
  cfg.vision = embeddedVisionSetup("onboard");
  // Half the eval's 10 Hz: the rendered view is most of the cost (about
  // 19 s of CPU instead of 34 s for this trial, as much as the overhead
  // trial in test_closed_loop.cpp); between frames the estimates are predicted.
  cfg.scene.sim.onboard_fps = 5.0;
  const TrialSpec spec{"ours", "straight", 1.6, "large_box", 0, 21};
  const TrialResult r = runTrial(spec, cp::test::defaultObject(spec.object), cfg);
  std::printf("[measured] onboard vision trial (straight, 1.6 m, large_box): delivered=%d violated=%d "
              "time=%.1fs error=%.3fm (%s); mean estimate error robot %.3f m, object %.3f m\n",
              r.delivered, r.corridor_violated, r.time_s, r.final_error_m, r.reason.c_str(),
              r.robot_estimate_error_m, r.object_estimate_error_m);
  EXPECT_TRUE(r.delivered) << r.reason;
  EXPECT_GT(r.time_s, 5.0) << "the push ran (the camera saw the object and anchors)";
  EXPECT_LT(r.object_estimate_error_m, 0.10);
}
