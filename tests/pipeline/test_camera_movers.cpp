// The live state source (CameraStateSource: a camera and no background
// image, as `run` has) hands the loop the movers its overhead camera sees:
// a person walking into the embedded room appears in TickState::movers as
// one disc near where they were when the frame was taken, stamped with the
// frame's capture time; the robot and the object never do. The camera here
// is the simulator's renderer behind the FrameSource interface, stamped on
// the monotonic clock like a device; the assertions are on what the frames
// show, not on how fast they come.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "core/clock.hpp"
#include "pipeline/camera_state_source.hpp"
#include "pipeline/recording.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/vision_tracker.hpp"

namespace cp::pipeline {
namespace {

/// A 30 Hz camera on the simulated world: frame k shows the world k / 30 s on
/// and is stamped with its exposure on the monotonic clock.
class RenderedCamera : public perception::FrameSource {
 public:
  RenderedCamera(sim::World& world, sim::OverheadRenderer& renderer) : world_(world), renderer_(renderer) {}
  bool read(perception::Frame& frame) override {
    // Frame k is exposed at start + k / 30 s, the world stepped to it; a
    // loaded machine delivers it late (like a camera's latency), never early.
    if (start_ < 0.0) start_ = monotonicNow();
    const double exposure = start_ + index_ * kPeriod;
    while (monotonicNow() < exposure) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (index_ > 0) world_.step(kPeriod);
    frame.image = renderer_.render(world_);
    frame.stamp = exposure;
    frame.index = index_++;
    shown_.push_back({onRecordedClock(exposure), world_.movers()});
    return true;
  }
  std::string describe() const override { return "the simulator's overhead camera"; }
  /// The movers' truth in the frame stamped `stamp`.
  const std::vector<sim::MoverState>* truthAt(double stamp) const {
    for (const auto& s : shown_)
      if (s.first == stamp) return &s.second;
    return nullptr;
  }

 private:
  sim::World& world_;
  sim::OverheadRenderer& renderer_;
  static constexpr double kPeriod = 1.0 / 30.0;
  int index_ = 0;
  double start_ = -1.0;
  std::vector<std::pair<double, std::vector<sim::MoverState>>> shown_;
};

TEST(CameraStateSourceMovers, APersonWalkingInIsOneStampedMoverAndTheRobotAndObjectAreNone) {
  Scene scene = loadScene(std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  auto room = makeSimulatedRoom(scene, true);
  ASSERT_TRUE(room->renderer);
  auto tracker = makeVisionTracker(scene);  // no background: the detector learns one
  RenderedCamera camera(*room->world, *room->renderer);
  CameraSourceParams params;
  params.latency = 0.0;
  CameraStateSource source(camera, *tracker, nullptr, nullptr, params);
  TickState st;
  // The empty room with robot and object first (what the background learns).
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(source.next(st));
    EXPECT_TRUE(st.movers.movers.empty()) << "frame " << i << ": the robot or the object taken for a mover";
  }
  ASSERT_TRUE(st.robot_ok && st.object_ok);
  // A person walks across the room ahead of the object, 0.9 m/s.
  sim::MoverSpec person;
  person.radius = 0.25;
  person.start = {3.0, 0.6};
  sim::MoverWaypoint to;
  to.position = {3.0, 4.4};
  to.speed = 0.9;
  person.route = {to};
  room->world->addMover(person);
  int with_mover = 0;
  double worst = 0.0;
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(source.next(st));
    ASSERT_LE(st.movers.movers.size(), 1u) << "frame " << i;
    if (st.movers.movers.empty()) continue;
    ++with_mover;
    const MovingObstacle& m = st.movers.movers[0];
    const std::vector<sim::MoverState>* truth = camera.truthAt(m.stamp);
    ASSERT_NE(truth, nullptr) << "stamp " << m.stamp << " is no frame's";
    const double e = (m.position - truth->at(0).position).norm();
    worst = std::max(worst, e);
    // Until the track has a heading the person's shape is a disc: off by up
    // to (1 - depth_share) x radius along the bearing (walking straight at
    // the nadir, as here), and the new track's velocity has not settled (it
    // lags by up to the 3 frames' walk, 9 cm); then within a few cm.
    EXPECT_LT(e, with_mover <= 3 ? 0.45 * 0.25 + 0.09 : 0.05) << "frame " << i;
    EXPECT_NEAR(m.radius, 0.25, 0.05);
  }
  std::printf("[measured] live source: the person a mover in %d of 40 frames, worst centre error %.3f m\n",
              with_mover, worst);
  // Reported from the third frame that shows them on.
  EXPECT_GE(with_mover, 38);
  // The velocity of the last frames: walking +y at 0.9 m/s.
  ASSERT_EQ(st.movers.movers.size(), 1u);
  EXPECT_NEAR(st.movers.movers[0].velocity.y(), 0.9, 0.3);
}

}  // namespace
}  // namespace cp::pipeline
