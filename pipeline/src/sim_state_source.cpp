#include "pipeline/sim_state_source.hpp"

#include <algorithm>

#include "core/clock.hpp"

namespace cp::pipeline {

SimStateSource::SimStateSource(sim::World& world, double dt, std::unique_ptr<sim::SensingModel> sensing)
    : world_(world), dt_(dt), sensing_(std::move(sensing)) {}

SimStateSource::SimStateSource(sim::World& world, double dt, sim::OverheadRenderer& renderer,
                               VisionTracker& tracker)
    : world_(world), dt_(dt), renderer_(&renderer), tracker_(&tracker) {}

SimStateSource::SimStateSource(sim::World& world, double dt, sim::OverheadRenderer* overhead,
                               sim::OnboardRenderer* onboard, VisionTracker& tracker)
    : world_(world), dt_(dt), renderer_(overhead), onboard_(onboard), tracker_(&tracker) {}

void SimStateSource::truth(TickState& out) const {
  out.t = world_.time();
  out.true_robot = world_.robotPose();
  out.true_object = world_.objectCentre();
}

void SimStateSource::record(const std::string& mount, const cv::Mat& frame, double stamp) {
  if (!recorder_) return;
  if (const int i = recorder_->cameraIndex(mount); i >= 0) recorder_->recordFrame(static_cast<std::size_t>(i), frame, stamp);
}

bool SimStateSource::next(TickState& out) {
  if (!first_) world_.step(dt_);
  first_ = false;
  const double now = world_.time();
  truth(out);
  out.times = StageTimes{};
  if (sensing_) {
    const double t0 = monotonicNow();
    const sim::Observation obs = sensing_->sense(world_);
    out.frame.release();
    // The sensing model holds the last value through a dropout; its age grows.
    if (obs.robot_seen) out.robot = obs.robot, out.robot_age = now - obs.t;
    else out.robot_age += dt_;
    if (obs.object_seen) out.object = obs.object, out.object_radius = obs.object_radius, out.object_age = now - obs.t;
    else out.object_age += dt_;
    out.robot_ok = out.robot_age < 1e8;
    out.object_ok = out.object_age < 1e8;
    out.times.estimate_ms = 1e3 * (monotonicNow() - t0);
    return true;
  }
  const auto odometry = world_.odometry();
  tracker_->addOdometry(now, odometry);
  if (recorder_) recorder_->recordOdometry(now, odometry);
  out.frame.release();
  if (renderer_) {
    out.frame = renderer_->render(world_);
    record("overhead", out.frame, now);
    tracker_->update(out.frame, now, now, out);
  }
  if (onboard_ && now + 0.5 * dt_ < next_onboard_) {
    tracker_->refresh(now, out);  // between onboard frames: predicted
    // The video holds the last view: shared, not copied (PushSession copies
    // before it draws, and every render is a new image).
    if (!renderer_ && !last_view_.empty()) out.frame = last_view_;
  } else if (onboard_) {
    // On the camera's own cadence (not the loop's), without drifting.
    next_onboard_ = next_onboard_ < -1e200 ? now + onboard_period_ : next_onboard_ + onboard_period_;
    if (next_onboard_ < now) next_onboard_ = now + onboard_period_;
    // (The onboard stage times add to the overhead ones.)
    cv::Mat view = onboard_->render(world_);
    if (blackout_ && blackout_(now)) view.setTo(cv::Scalar(90, 90, 90));
    record("onboard", view, now);
    tracker_->updateOnboard(view, now, now, out);
    if (!renderer_) {
      last_view_ = view;
      out.frame = view;
    }
  }
  return true;
}

bool SimStateSource::settle(double seconds, TickState& out) {
  // The safety layer has zeroed the command; the world runs on so that an
  // object still sliding is judged where it comes to rest.
  world_.setCommand(Twist2{});
  for (double t = 0.0; t < seconds; t += dt_) world_.step(dt_);
  truth(out);
  return true;
}

}  // namespace cp::pipeline
