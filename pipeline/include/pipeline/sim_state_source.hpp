#pragma once
// The simulated world as the push loop's state source, in lockstep: each
// tick steps the physics by one control period (applying the command the
// driver set), then senses — perfectly, through the noise model, or through
// the rendered overhead camera and the real perception ("vision").
#include <functional>
#include <memory>

#include "pipeline/recorder.hpp"
#include "pipeline/tick_state.hpp"
#include "pipeline/vision_tracker.hpp"
#include "sim/overhead_renderer.hpp"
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

  bool next(TickState& out) override;
  bool settle(double seconds, TickState& out) override;
  /// Vision: the tracker's counts (the renderer drops no frame); sensing: none.
  std::optional<PerceptionCounts> perceptionCounts() const override {
    if (!tracker_) return std::nullopt;
    return tracker_->counts(0);
  }
  /// Records every rendered frame and the odometry (vision mode).
  void setRecorder(Recorder* recorder) { recorder_ = recorder; }

 private:
  void truth(TickState& out) const;

  sim::World& world_;
  double dt_;
  bool first_ = true;
  std::unique_ptr<sim::SensingModel> sensing_;
  sim::OverheadRenderer* renderer_ = nullptr;
  VisionTracker* tracker_ = nullptr;
  Recorder* recorder_ = nullptr;
};

}  // namespace cp::pipeline
