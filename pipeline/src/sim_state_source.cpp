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
  out.true_object_yaw = world_.objectPose().yaw;
  out.true_movers.clear();
  const std::vector<sim::MoverState> movers = world_.movers();
  for (std::size_t i = 0; i < movers.size(); ++i)
    out.true_movers.push_back({static_cast<int>(i), movers[i].position, movers[i].velocity, movers[i].radius, out.t});
}

void SimStateSource::movers(TickState& out) {
  const double now = world_.time();
  MoverPicture& m = out.movers;
  m.ranges = world_.rangeReadings();
  m.ranges_stamp = now;
  m.bumper = world_.bumperPressed();
  m.movers.clear();
  if (!sensing_) return;  // vision: movers are for the camera to find
  const std::vector<sim::MoverState> truth = world_.movers();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    MovingObstacle o;
    o.id = static_cast<int>(i);
    o.position = truth[i].position;
    if (mover_sigma_ > 0.0)
      o.position += Vec2(mover_rng_.normal(mover_sigma_), mover_rng_.normal(mover_sigma_));
    o.velocity = truth[i].velocity;
    o.radius = truth[i].radius;
    o.stamp = now;
    m.movers.push_back(o);
  }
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
  movers(out);
  out.times = StageTimes{};
  if (sensing_) {
    const double t0 = monotonicNow();
    const sim::Observation obs = sensing_->sense(world_);
    out.frame.release();
    // The sensing model holds the last value through a dropout; its age grows.
    if (obs.robot_seen) out.robot = obs.robot, out.robot_age = now - obs.t;
    else out.robot_age += dt_;
    if (obs.object_seen)
      out.object = obs.object, out.object_radius = obs.object_radius, out.object_yaw = obs.object_yaw,
      out.object_age = out.object_yaw_age = now - obs.t;
    else out.object_age += dt_, out.object_yaw_age += dt_;
    out.robot_ok = out.robot_age < 1e8;
    out.object_ok = out.object_age < 1e8;
    out.times.estimate_ms = 1e3 * (monotonicNow() - t0);
    return true;
  }
  const auto odometry = world_.odometry();
  tracker_->addOdometry(now, odometry);
  if (recorder_) recorder_->recordOdometry(now, odometry);
  out.frame.release();
  if (renderer_) overhead_.in_flight.push_back({renderer_->render(world_), now});
  if (onboard_ && !(now + 0.5 * dt_ < next_onboard_)) {
    // On the camera's own cadence (not the loop's), without drifting.
    next_onboard_ = next_onboard_ < -1e200 ? now + onboard_period_ : next_onboard_ + onboard_period_;
    if (next_onboard_ < now) next_onboard_ = now + onboard_period_;
    cv::Mat view = onboard_->render(world_);
    if (blackout_ && blackout_(now)) view.setTo(cv::Scalar(90, 90, 90));
    onboard_view_.in_flight.push_back({view, now});
  }
  // (With both cameras the onboard stage times add to the overhead ones.)
  const bool fed_overhead = deliver(overhead_, false, now, out);
  const bool fed_onboard = deliver(onboard_view_, true, now, out);
  if (!fed_overhead && !fed_onboard) tracker_->refresh(now, out);  // between frames: predicted
  // The tick's picture: the overhead view when there is one, else the last
  // onboard view, held between its frames. Shared, not copied (PushSession
  // copies before it draws, and every render is a new image).
  out.frame = renderer_ ? overhead_.last : onboard_view_.last;
  return true;
}

bool SimStateSource::deliver(DelayLine& line, bool onboard, double now, TickState& out) {
  bool fed = false;
  // Half a microsecond: an arrival due at this tick is not missed by rounding.
  while (!line.in_flight.empty() && line.in_flight.front().exposure + line.latency <= now + 5e-7) {
    const DelayLine::Exposed f = std::move(line.in_flight.front());
    line.in_flight.pop_front();
    // Recorded at its arrival, as live: a replay subtracts the latency again.
    record(onboard ? "onboard" : "overhead", f.view, f.exposure + line.latency);
    if (onboard) tracker_->updateOnboard(f.view, f.exposure, now, out);
    else tracker_->update(f.view, f.exposure, now, out);
    line.last = f.view;
    fed = true;
  }
  return fed;
}

void SimStateSource::applySceneCameras(const Scene& scene) {
  setOnboardRate(scene.sim.onboard_fps);
  const CameraSection* over = scene.overheadCamera();
  const CameraSection* on = scene.onboardCamera();
  setLatency(over ? over->latency : 0.0, on ? on->latency : 0.0);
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
