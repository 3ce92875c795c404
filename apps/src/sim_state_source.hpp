#pragma once
// The simulated world as the push loop's state source, in lockstep: each
// tick steps the physics by one control period (applying the command the
// driver set), then senses — perfectly, through the noise model, or through
// the rendered overhead camera and the real perception ("vision").
#include <functional>
#include <memory>

#include "sim/overhead_renderer.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"
#include "recorder.hpp"
#include "tick_state.hpp"

namespace cp::app {

/// Turns a rendered frame (and the odometry) into the tick's estimates; the
/// vision pipeline implements it.
using FrameTracker = std::function<void(const cv::Mat& frame, double t, const std::array<double, 7>& odometry,
                                        TickState& out)>;

class SimStateSource : public StateSource {
 public:
  /// Perfect or noisy sensing (no camera).
  SimStateSource(sim::World& world, double dt, std::unique_ptr<sim::SensingModel> sensing);
  /// Vision: every tick renders the camera and hands the frame to `tracker`.
  SimStateSource(sim::World& world, double dt, sim::OverheadRenderer& renderer, FrameTracker tracker);

  bool next(TickState& out) override;
  /// Records every rendered frame and the odometry (vision mode).
  void setRecorder(Recorder* recorder) { recorder_ = recorder; }

 private:
  sim::World& world_;
  double dt_;
  bool first_ = true;
  std::unique_ptr<sim::SensingModel> sensing_;
  sim::OverheadRenderer* renderer_ = nullptr;
  FrameTracker tracker_;
  Recorder* recorder_ = nullptr;
};

}  // namespace cp::app
