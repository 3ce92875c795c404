// A room tidied with the real perception in the loop (`tidy --sensing
// vision`): the embedded room, three objects with goals, each read from the
// rendered overhead camera by its own tag before its plan and each pushed on
// the rendered camera with the vision tracker following its tag; simulated
// time, lockstep. An object a push shoved is planned from where the camera
// sees it next; an object whose tag the camera cannot read is a runtime
// fault naming it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/errors.hpp"
#include "pipeline/tidy_session.hpp"
#include "tidy_scene.hpp"
#include "tidy_shove.hpp"

using namespace cp;
using namespace cp::pipeline;

TEST(TidyVision, ThreeObjectsAreDeliveredWithTheRenderedCameraInTheLoop) {
  const std::string dir = test::tidyDir("vision");
  const Scene scene = loadScene(test::writeTidyScene(dir, test::kVisionObjects));
  const TidyRoom room = tidyRoomOfScene(scene);
  ASSERT_EQ(room.objects.size(), 3u);
  test::PlanStarts plans;
  TidyOptions opts;
  opts.push_outputs = false;
  opts.sensing = "vision";
  opts.run.observers.push_back(&plans);
  const auto t0 = std::chrono::steady_clock::now();
  const TidyResult r = runTidy(scene, room, opts, dir + "/out");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[measured] tidy --sensing vision: %d of 3 delivered in %.1f s simulated, %.1f s wall\n", r.delivered,
              r.time_s, wall);
  RecordProperty("wall_s", std::to_string(wall));
  RecordProperty("simulated_s", std::to_string(r.time_s));
  EXPECT_FALSE(r.runtime_fault) << r.fault;
  EXPECT_EQ(r.delivered, 3);
  EXPECT_EQ(exitCodeOf(r), 0);
  for (const ObjectOutcome& o : r.objects) {
    EXPECT_TRUE(o.delivered) << o.name << ": " << o.reason;
    EXPECT_LT((o.final_position - o.goal).norm(), scene.goal_tolerance) << o.name;
  }
  // Each plan starts where the camera saw its object before the push.
  ASSERT_EQ(plans.starts.size(), plans.truth.size());
  ASSERT_GE(plans.starts.size(), 3u);
  double worst = 0.0;
  for (std::size_t k = 0; k < plans.starts.size(); ++k) {
    const double e = (plans.starts[k] - plans.truth[k]).norm();
    std::printf("[measured] push %zu: sighted %.4f m from the truth, %d ticks with a camera frame\n", k, e,
                plans.framed[k]);
    worst = std::max(worst, e);
    EXPECT_GT(plans.framed[k], 30) << "push " << k << " did not run on the camera";
  }
  RecordProperty("worst_sighting_error_m", std::to_string(worst));
  // Measured: at most 0.7 mm (the room's views: 1 mm); the noise model's
  // sigma alone is 5 mm.
  EXPECT_LT(worst, 0.005);
}

TEST(TidyVision, AnObjectWhoseTagIsNotSeenIsARuntimeFaultNamingIt) {
  // The tin's top (0.12 m across) is smaller than the room's 0.16 m tags:
  // its tag is cut at the top's edge and never decoded.
  const std::string dir = test::tidyDir("vision_unseen");
  const Scene scene = loadScene(test::writeTidyScene(dir, R"(objects:
  - {tag: 1, name: box, object: large_box, start: [1.10, 1.0], goal: [2.0, 1.0]}
  - {tag: 2, name: tin, object: small_cylinder, start: [1.0, 2.6], goal: [1.0, 3.4]}
)"));
  const TidyRoom room = tidyRoomOfScene(scene);
  TidyOptions opts;
  opts.push_outputs = false;
  opts.sensing = "vision";
  try {
    runTidy(scene, room, opts, dir + "/out");
    FAIL() << "no fault";
  } catch (const RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("object 'tin' (tag 2) not seen by the overhead camera"), std::string::npos)
        << e.what();
  }
}

TEST(TidyVision, AShovedObjectIsPlannedFromWhereTheCameraNowSeesIt) {
  // As TidySession's case with the noise model, the plan of the shoved
  // object from where the camera sees it after the first push.
  TidyOptions opts;
  opts.sensing = "vision";
  const test::Shove s = test::tidyWithAShove("vision_nudge", "[2.4, 1.3]", opts);
  std::printf("[measured] nudged %.3f m by the first push; its plan starts %.4f m from where it lay\n", s.shoved_m,
              s.plan_from_lay_m);
  // Measured: shoved 0.105 m, its plan starting 0.3 mm from where it lay.
  EXPECT_GT(s.shoved_m, 0.05) << "the first push did not shove the second object";
  EXPECT_LT(s.plan_from_lay_m, 0.005);
  EXPECT_GT(s.plan_from_start_m, 0.05);
}
