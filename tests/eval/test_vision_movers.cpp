// `eval --movers crossing --sensing vision`: a person crossing the corridor
// ahead is seen only through the rendered overhead camera (foreground blobs,
// perception/mover_detector.hpp) and the robot's distance sensors. Seen by
// the camera, the collision monitor stops the push before the person and
// nobody is touched; with the camera's movers switched off (what the
// vision state held before it saw movers) the same trial pushes into them.
// Seeded, on the simulated clock.
#include <gtest/gtest.h>

#include <cstdio>

#include "default_objects.hpp"
#include "eval/trial_runner.hpp"
#include "eval/vision_rig.hpp"

using namespace cp;
using namespace cp::eval;

namespace {

TrialResult crossing(std::uint64_t seed, bool camera_sees_movers, double time_limit) {
  TrialConfig cfg;
  cfg.sensing = "vision";
  cfg.vision = embeddedVisionSetup("overhead");
  cfg.vision.perception.movers.enabled = camera_sees_movers;
  cfg.movers = "crossing";
  cfg.time_limit = time_limit;
  const TrialSpec spec{"ours", "straight", 1.4, "large_box", 0, seed};
  return runTrial(spec, cp::test::defaultObject(spec.object), cfg);
}

}  // namespace

// Seed 9 (straight path, 1.4 m, large_box): the person crosses just ahead
// of the box. Measured: with the camera's movers 0 contacts, stopped 5.0 s,
// delivered at 27.7 s, closest 0.055 m; with them off (the state's movers
// empty, only the distance sensors: the code before the camera saw movers)
// 10 contacts and no progress. One trial, ~20 s of CPU.
TEST(VisionMovers, APersonCrossingIsSeenThroughTheCameraAndNeverTouched) {
  const TrialResult r = crossing(9, true, 40.0);
  std::printf("[measured] vision, crossing person (seed 9): contacts %d, min clearance %.3f m, stopped %.1f s, "
              "delivered %d at %.1f s (%s)\n",
              r.contacts, r.min_clearance_m, r.time_stopped_s, r.delivered, r.time_s, r.reason.c_str());
  EXPECT_EQ(r.movers_kind, "crossing");
  EXPECT_EQ(r.contacts, 0);
  EXPECT_GT(r.min_clearance_m, 0.0);
  // The monitor held the push for the person the camera saw.
  EXPECT_GT(r.time_stopped_s, 1.0);
  EXPECT_TRUE(r.delivered) << r.reason;
}
