// The embedded scene itself (data/scene.yaml, its default options: the large
// box across the room, ours) through the whole `sim` pipeline with the
// perfect and the noisy sensing models: it must deliver with both. Before
// `fit_fallback_range` (control/README.md) it ended "no progress" 0.4 m
// short with either: Eq. 2 found no target near the goal, the fallback (the
// nearest waypoint ahead, beside the off-path box) needed a pushing pose
// outside the corridor, and the corridor guard held the robot there. Seeded by the scene (sim.seed), lockstep;
// overlay video off to keep it short.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "pipeline/scene.hpp"
#include "pipeline/session_observer.hpp"
#include "pipeline/sim_push.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

struct LastResult : SessionObserver {
  SessionResult result;
  bool ended = false;
  void onEnd(const SessionResult& r) override {
    result = r;
    ended = true;
  }
};

SessionResult runEmbedded(const std::string& sensing) {
  const Scene scene = loadScene(std::filesystem::path(CP_SOURCE_DIR) / "data" / "scene.yaml");
  const auto out = std::filesystem::path(CP_BINARY_DIR) / "test_out" / ("embedded_scene_" + sensing);
  std::filesystem::create_directories(out);
  LastResult last;
  SimRunOptions opts;
  opts.sensing = sensing;
  opts.run.headless = true;
  opts.run.overlay_video = false;
  opts.run.observers.push_back(&last);
  const int code = runSimulatedPush(scene, opts, out);
  EXPECT_TRUE(last.ended);
  std::printf("[measured] embedded scene, %s sensing: exit %d, %s after %.1f s simulated, final error %.3f m, "
              "robot path %.2f m, object path %.2f m, corridor %s\n",
              sensing.c_str(), code, last.result.reason.c_str(), last.result.time_s, last.result.final_error_m,
              last.result.robot_path_m, last.result.object_path_m,
              last.result.corridor_violated ? "violated" : "kept");
  EXPECT_EQ(code, 0);
  return last.result;
}

}  // namespace

// Delivered within the scene's tolerance, the corridor kept, and in
// simulated time under 3x the straight-line bound (the 5.15 m plan at
// V_max = 0.15 m/s takes 34 s; the failing runs crept or stalled for 90 s).
void expectDelivered(const SessionResult& r) {
  EXPECT_TRUE(r.delivered) << r.reason;
  EXPECT_FALSE(r.corridor_violated);
  EXPECT_LE(r.final_error_m, 0.1);
  EXPECT_LT(r.time_s, 3.0 * 5.15 / 0.15);
}

TEST(EmbeddedScene, DeliversWithPerfectSensing) { expectDelivered(runEmbedded("perfect")); }

TEST(EmbeddedScene, DeliversWithNoisySensing) { expectDelivered(runEmbedded("noisy")); }
