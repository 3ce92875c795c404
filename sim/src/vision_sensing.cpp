#include "sim/vision_sensing.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace cp::sim {

namespace {

class VisionSensing final : public SensingModel {
 public:
  VisionSensing(std::unique_ptr<OverheadRenderer> r, FrameEstimator e, const VisionSensingParams& p)
      : renderer_(std::move(r)), estimator_(std::move(e)), p_(p) {}

  Observation sense(const World& world) override {
    const double now = world.time();
    // Capture at most one frame per call: the world is only seen as it is now.
    if (now + 1e-9 >= next_capture_) {
      Observation o = estimator_(renderer_->render(world), now);
      o.t = now;
      pending_.push_back({now + p_.latency, o});
      next_capture_ = std::floor(now / p_.frame_period + 1e-9) * p_.frame_period + p_.frame_period;
    }
    while (!pending_.empty() && pending_.front().first <= now + 1e-9) {
      Observation o = pending_.front().second;
      // A lost target keeps its last estimate, so nothing downstream sees garbage.
      if (!o.robot_seen && has_latest_) o.robot = latest_.robot;
      if (!o.object_seen && has_latest_) {
        o.object = latest_.object;
        o.object_radius = latest_.object_radius;
      }
      latest_ = o;
      has_latest_ = true;
      pending_.pop_front();
    }
    if (!has_latest_) {  // nothing delivered yet: report blind, at the true start time
      Observation blind;
      blind.t = now;
      blind.robot_seen = blind.object_seen = false;
      return blind;
    }
    return latest_;
  }

 private:
  std::unique_ptr<OverheadRenderer> renderer_;
  FrameEstimator estimator_;
  VisionSensingParams p_;
  double next_capture_ = 0.0;
  std::deque<std::pair<double, Observation>> pending_;
  Observation latest_;
  bool has_latest_ = false;
};

}  // namespace

std::unique_ptr<SensingModel> makeVisionSensing(std::unique_ptr<OverheadRenderer> renderer, FrameEstimator estimator,
                                                const VisionSensingParams& params) {
  if (!renderer) throw InputError("vision sensing: no renderer");
  if (!estimator) throw InputError("vision sensing: no frame estimator");
  if (!(params.frame_period > 0.0) || !std::isfinite(params.frame_period))
    throw InputError("vision sensing: frame_period must be > 0");
  if (!(params.latency >= 0.0) || !std::isfinite(params.latency))
    throw InputError("vision sensing: latency must be >= 0");
  return std::make_unique<VisionSensing>(std::move(renderer), std::move(estimator), params);
}

}  // namespace cp::sim
