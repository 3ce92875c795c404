#pragma once
// The simulated world as the push loop's state source, in lockstep: each
// tick steps the physics by one control period (applying the command the
// driver set), then senses — perfectly, through the noise model, or through
// the rendered cameras (any number of fixed ones, the onboard one) and the real perception
// ("vision"). Every tick also carries the movers' picture (TickState::movers):
// the robot's distance sensors and bumper from the world, and with perfect or
// noisy sensing the movers' ground truth (vision leaves the movers to be seen
// in the frames: none here).
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/recorder.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tick_state.hpp"
#include "pipeline/vision_tracker.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/random.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

class SimStateSource : public StateSource {
 public:
  /// Perfect or noisy sensing (no camera).
  SimStateSource(sim::World& world, double dt, std::unique_ptr<sim::SensingModel> sensing);
  /// Vision: every tick renders the camera and hands the frame (with the
  /// world's odometry) to the tracker.
  SimStateSource(sim::World& world, double dt, sim::OverheadRenderer& renderer, VisionTracker& tracker);
  /// Vision with either camera or both (at least one non-null): each tick
  /// renders each view and hands it to the tracker; the tick's frame is the
  /// overhead one when there is one.
  SimStateSource(sim::World& world, double dt, sim::OverheadRenderer* overhead, sim::OnboardRenderer* onboard,
                 VisionTracker& tracker);
  /// Vision with any number of fixed cameras (renderer i is the tracker's
  /// fixed camera i, SimulatedRoom::fixedRenderers) and the onboard one, if
  /// any (at least one camera): each renders at its own rate, its frames reach
  /// the tracker after its own latency; the tick's frame is the first fixed
  /// camera's when there is one.
  SimStateSource(sim::World& world, double dt, std::vector<sim::OverheadRenderer*> fixed,
                 sim::OnboardRenderer* onboard, VisionTracker& tracker);
  /// Renders the onboard view at most this often (Hz; a real onboard
  /// webcam is slower than the control loop); between its frames the
  /// estimates are predicted. <= 0: every tick.
  void setOnboardRate(double hz) { onboard_period_ = hz > 0.0 ? 1.0 / hz : 0.0; }
  /// s from exposure to arrival, per camera (the scene's `latency`): a frame
  /// rendered at exposure reaches the tracker at the first tick at least
  /// this much later, stamped with its exposure (arrival - latency), as a
  /// real camera's frame does. 0: at once.
  /// (The first fixed camera's, and the onboard one's.)
  void setLatency(double overhead_s, double onboard_s) {
    if (!fixed_.empty()) fixed_.front().line.latency = overhead_s;
    onboard_view_.latency = onboard_s;
  }
  /// Fixed camera i: its latency (s) and its rate (Hz; <= 0: every tick).
  void setFixedTiming(std::size_t i, double latency_s, double hz);
  /// The scene's camera timing: the onboard camera's rate (sim.onboard_fps),
  /// each fixed camera's rate (its sim.fps) and each camera's latency.
  void applySceneCameras(const Scene& scene);
  /// Test hook: while it returns true for the world's time, the onboard view
  /// is blanked (the object and every tag out of sight).
  void setOnboardBlackout(std::function<bool(double)> blackout) { blackout_ = std::move(blackout); }
  /// Perfect or noisy sensing: white noise (m, 1-sigma per axis, seeded) on
  /// the movers' positions, like the noise model puts on the object's
  /// (sim.noise.position_sigma). 0 (the default): their true positions.
  void setMoverNoise(double position_sigma, std::uint64_t seed) {
    mover_sigma_ = position_sigma;
    mover_rng_ = sim::Rng(seed);
  }

  bool next(TickState& out) override;
  bool settle(double seconds, TickState& out) override;
  /// Vision: the tracker's counts (the renderer drops no frame); sensing: none.
  std::optional<PerceptionCounts> perceptionCounts() const override {
    if (!tracker_) return std::nullopt;
    return tracker_->counts(0);
  }
  /// Records every frame of each camera as it arrives, stamped with its
  /// arrival (the recording's latency says how much earlier it was taken),
  /// into the recorder's camera of its mount, and the odometry of every tick
  /// (vision mode).
  void setRecorder(Recorder* recorder) { recorder_ = recorder; }

 private:
  /// One simulated camera's frames between exposure and arrival.
  struct DelayLine {
    double latency = 0.0;
    struct Exposed {
      cv::Mat view;
      double exposure;
    };
    std::deque<Exposed> in_flight;
    cv::Mat last;  ///< the last view that arrived (the tick's picture between frames)
  };
  void truth(TickState& out) const;
  /// The distance sensors and bumper, and (sensing modes) the movers.
  void movers(TickState& out);
  /// One simulated fixed camera: its renderer, cadence and frames in flight.
  struct FixedFeed {
    sim::OverheadRenderer* renderer = nullptr;
    double period = 0.0;
    double next = -1e300;
    DelayLine line;
  };
  /// True when a camera of this period renders at `now` (and steps `next`):
  /// on the camera's own cadence, not the loop's, without drifting.
  bool due(double period, double& next, double now) const;
  /// Hands the tracker every frame of `line` that has arrived by `now`, oldest
  /// first, through `feed` (the tracker's update of that camera); `record`
  /// the recorder's camera index (-1: not recorded). False when none had.
  template <class Feed>
  bool deliver(DelayLine& line, int record, double now, const Feed& feed);

  sim::World& world_;
  double dt_;
  bool first_ = true;
  std::unique_ptr<sim::SensingModel> sensing_;
  std::vector<FixedFeed> fixed_;
  sim::OnboardRenderer* onboard_ = nullptr;
  std::function<bool(double)> blackout_;
  double onboard_period_ = 0.0;
  double next_onboard_ = -1e300;
  DelayLine onboard_view_;
  VisionTracker* tracker_ = nullptr;
  Recorder* recorder_ = nullptr;
  double mover_sigma_ = 0.0;
  sim::Rng mover_rng_{1};
};

}  // namespace cp::pipeline
