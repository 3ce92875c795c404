// The overhead camera of `eval --sensing vision` loses a low object behind
// the robot: the tin (0.12 m high) pushed away from the camera's nadir has
// its top tag covered by the robot's 0.30 m body (perspective), for the rest
// of the straight path. The tracker must carry it through (contact
// prediction, trusted while the robot hides its tag), re-acquire it when the
// robot backs off, and still report an object gone from where the camera
// should see it as stale. Rendered frames through the real perception, the
// world stepped at 10 Hz (about 3 s of CPU).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "eval/protocol.hpp"
#include "eval/trial_runner.hpp"
#include "eval/vision_rig.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::eval;

TEST(OverheadOcclusion, TheTinHiddenBehindTheRobotIsCarriedReacquiredAndStillMissedWhenGone) {
  const sim::ObjectSpec& tin = cp::test::defaultObject("small_cylinder");
  const Path path = protocolPath("straight");  // (0, 0) to (pi, 0): the camera over x = pi / 2
  VisionRig rig = makeVisionRig(path, tin, embeddedVisionSetup("overhead"), {}, 0.23, 7);
  ASSERT_TRUE(rig.overhead && rig.tracker);
  const double nadir_x = 0.5 * path.length();
  const double stale = TrialConfig{}.scene.robot.safety.state_timeout;

  // The tin 0.4 m before the nadir, the robot touching it from behind.
  sim::WorldParams wp;
  const double contact = wp.robot_radius + tin.bounding_radius;
  const Vec2 tin0(nadir_x - 0.4, 0.0);
  sim::World world(wp, tin, nullptr, {tin0.x() - contact - 0.002, 0.0, 0.0},
                   pipeline::bodyOriginFor(tin, {tin0.x(), tin0.y(), 0.4}), 7);
  rig.tracker->setBackground(rig.overhead->renderBackground());
  pipeline::SimStateSource source(world, 0.1, rig.overhead.get(), nullptr, *rig.tracker);
  pipeline::TickState st;

  // 1. Push it 1.5 m along x at 0.25 m/s: past the nadir the robot hides it.
  world.setCommand({0.25, 0.0, 0.0});
  double last_seen_x = -1, worst_judged_age = 0, worst_error = 0;
  int frames_hidden = 0, frames = 0;
  while (world.objectCentre().x() < tin0.x() + 1.5) {
    // Keeping the object centred as the controller would, on the estimate
    // (a round object pushed open loop slides off the robot's round front).
    if (st.object_ok && st.robot_ok) world.setCommand({0.25, std::clamp(2.0 * (st.object.y() - st.robot.y), -0.1, 0.1), 0.0});
    ASSERT_TRUE(source.next(st));
    ++frames;
    if (st.object_age < 1e-6) last_seen_x = st.true_object->x();
    if (st.object_absence_allowance > 0.0) ++frames_hidden;
    if (st.t > 0.5) worst_judged_age = std::max(worst_judged_age, st.judgedObjectAge());
    ASSERT_TRUE(st.object_ok);
    worst_error = std::max(worst_error, (st.object - *st.true_object).norm());
  }
  const double pushed_blind = world.objectCentre().x() - last_seen_x;
  std::printf("[measured] tag last seen %.3f m past the nadir; %.2f m pushed unseen (%d of %d frames the robot "
              "hides it); worst judged age %.2f s (stale above %.2f s), worst estimate error %.4f m\n",
              last_seen_x - nadir_x, pushed_blind, frames_hidden, frames, worst_judged_age, stale, worst_error);
  // The cause: the tag stops being seen just past the nadir, with the
  // robot between it and the camera, not at the image's edge.
  EXPECT_GT(last_seen_x - nadir_x, 0.0);
  EXPECT_LT(last_seen_x - nadir_x, 0.4);
  // Longer than twice the contact distance: the prediction must not fall
  // back to the last fix behind the robot.
  EXPECT_GT(pushed_blind, 2.0 * contact + 0.3);
  EXPECT_LT(worst_judged_age, stale) << "the object was judged lost while the robot hid it";
  // Blind, the tin slides off the line of centres a little (the prediction
  // keeps it on it): less than its radius, i.e. the robot still pushes it.
  EXPECT_LT(worst_error, tin.bounding_radius);

  // 2. The robot backs off 0.5 m: the tin comes out from behind it and is
  // seen again, where it is.
  world.setCommand({-0.25, 0.0, 0.0});
  double reacquired_after = -1;
  const double backoff_start = st.t;
  while (st.t < backoff_start + 2.0) {
    ASSERT_TRUE(source.next(st));
    if (reacquired_after < 0 && st.object_age < 1e-6) reacquired_after = st.t - backoff_start;
  }
  world.setCommand({});
  ASSERT_TRUE(source.next(st));
  const double error_seen = (st.object - *st.true_object).norm();
  std::printf("[measured] backing off: tag seen again after %.1f s, estimate error %.4f m\n", reacquired_after,
              error_seen);
  EXPECT_GE(reacquired_after, 0.0) << "never re-acquired";
  EXPECT_LT(error_seen, 0.01);

  // 3. The tin taken away (out of the image) where the camera sees its
  // place: no allowance, the estimate goes stale as before.
  world.setObjectPose({20.0, 20.0, 0.0});
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(source.next(st));
  std::printf("[measured] tin gone in view: judged age %.2f s after 1 s, allowance %.1f s\n", st.judgedObjectAge(),
              st.object_absence_allowance);
  EXPECT_EQ(st.object_absence_allowance, 0.0);
  EXPECT_GT(st.judgedObjectAge(), stale);
}
