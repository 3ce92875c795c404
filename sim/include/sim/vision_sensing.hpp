#pragma once
// Vision in the loop without sim depending on perception: this sensing model
// renders the overhead camera at the camera's frame rate and hands each frame
// to an estimator that the caller supplies (apps / eval wire the real
// perception pipeline in). The estimate becomes visible to the controller
// `latency` seconds after the frame was captured, like a real camera and
// detector; between frames the last estimate is held.
#include <deque>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>

#include "sim/overhead_renderer.hpp"
#include "sim/sensing.hpp"

namespace cp::sim {

struct VisionSensingParams {
  double frame_period = 1.0 / 30.0;  ///< s, camera frame interval (> 0)
  double latency = 0.03;             ///< s, capture-to-estimate delay (processing, transport), >= 0
};

/// Turns one rendered frame (BGR, captured at time t) into an observation.
/// It sets robot_seen / object_seen itself; the t it returns is ignored (the
/// capture time is used).
using FrameEstimator = std::function<Observation(const cv::Mat& frame, double t)>;

/// `renderer` is owned by the model. Throws cp::InputError on bad params or
/// an empty estimator.
std::unique_ptr<SensingModel> makeVisionSensing(std::unique_ptr<OverheadRenderer> renderer, FrameEstimator estimator,
                                                const VisionSensingParams& params);

}  // namespace cp::sim
