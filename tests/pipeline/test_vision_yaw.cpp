// The object's yaw from its tag on the vision path: the embedded scene
// (data/scene.yaml, its overhead camera rendered, the real perception) in
// lockstep, the first 20 s simulated of the push (the robot reaches the box
// and pushes it, which turns it). On every tick whose yaw fix is fresh (at
// most 0.1 s old) the estimate is compared with the simulator's truth; before
// perception estimated the yaw, TickState::object_yaw was NaN on every tick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/angles.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_observer.hpp"
#include "pipeline/sim_push.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

struct YawProbe : SessionObserver {
  int object_ticks = 0;  // ticks with an object estimate
  int fresh = 0;         // of those, with a yaw fix at most 0.1 s old
  double sum2 = 0.0, worst = 0.0;
  double true_turn = 0.0;  // rad, how far the truth turned from the first tick
  double first_true = kNaN;
  void onTick(const TickRecord& t) override {
    const TickState& s = t.state;
    if (!s.object_ok || !s.true_object_yaw) return;
    ++object_ticks;
    if (std::isnan(first_true)) first_true = *s.true_object_yaw;
    true_turn = std::max(true_turn, std::abs(angleDiff(*s.true_object_yaw, first_true)));
    if (!std::isfinite(s.object_yaw) || s.object_yaw_age > 0.1) return;
    ++fresh;
    const double e = std::abs(angleDiff(s.object_yaw, *s.true_object_yaw));
    sum2 += e * e;
    worst = std::max(worst, e);
  }
};

}  // namespace

TEST(VisionYaw, TheObjectsYawFromItsTagFollowsTheTruth) {
  Scene scene = loadScene(std::filesystem::path(CP_SOURCE_DIR) / "data" / "scene.yaml");
  scene.sim.time_limit = 20.0;
  const auto out = std::filesystem::path(CP_BINARY_DIR) / "test_out" / "vision_yaw";
  std::filesystem::create_directories(out);
  YawProbe probe;
  SimRunOptions opts;
  opts.sensing = "vision";
  opts.run.headless = true;
  opts.run.overlay_video = false;
  opts.run.observers.push_back(&probe);
  runSimulatedPush(scene, opts, out);
  const double rms = probe.fresh ? std::sqrt(probe.sum2 / probe.fresh) : kNaN;
  std::printf("[measured] embedded scene, vision, first 20 s: yaw fresh on %d of %d ticks, error rms %.4f rad "
              "(%.2f deg), worst %.4f rad (%.2f deg); the box turned up to %.3f rad\n",
              probe.fresh, probe.object_ticks, rms, rms * 180.0 / kPi, probe.worst, probe.worst * 180.0 / kPi,
              probe.true_turn);
  ASSERT_GT(probe.object_ticks, 100);
  // The overhead camera sees the box's top tag on most ticks.
  EXPECT_GT(probe.fresh, probe.object_ticks / 2);
  // Measured: rms 0.010 rad, worst 0.051 rad (the box turned 0.83 rad).
  EXPECT_LT(rms, 0.02);
  EXPECT_LT(probe.worst, 0.09);
}
