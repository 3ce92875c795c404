#include "sim_state_source.hpp"

namespace cp::app {

SimStateSource::SimStateSource(sim::World& world, double dt, std::unique_ptr<sim::SensingModel> sensing)
    : world_(world), dt_(dt), sensing_(std::move(sensing)) {}

SimStateSource::SimStateSource(sim::World& world, double dt, sim::OverheadRenderer& renderer, FrameTracker tracker)
    : world_(world), dt_(dt), renderer_(&renderer), tracker_(std::move(tracker)) {}

bool SimStateSource::next(TickState& out) {
  if (!first_) world_.step(dt_);
  first_ = false;
  const double now = world_.time();
  out.t = now;
  out.true_robot = world_.robotPose();
  out.true_object = world_.objectCentre();
  if (sensing_) {
    const sim::Observation obs = sensing_->sense(world_);
    out.frame.release();
    // The sensing model holds the last value through a dropout; its age grows.
    if (obs.robot_seen) out.robot = obs.robot, out.robot_age = now - obs.t;
    else out.robot_age += dt_;
    if (obs.object_seen) out.object = obs.object, out.object_radius = obs.object_radius, out.object_age = now - obs.t;
    else out.object_age += dt_;
    out.robot_ok = out.robot_age < 1e8;
    out.object_ok = out.object_age < 1e8;
    return true;
  }
  out.frame = renderer_->render(world_);
  const auto odometry = world_.odometry();
  if (recorder_) {
    recorder_->recordFrame(out.frame, now);
    recorder_->recordOdometry(now, odometry);
  }
  tracker_(out.frame, now, odometry, out);
  return true;
}

}  // namespace cp::app
