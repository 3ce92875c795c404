#include "pipeline/sim_state_source.hpp"

#include <algorithm>

#include "core/clock.hpp"

namespace cp::pipeline {

SimStateSource::SimStateSource(sim::World& world, double dt, std::unique_ptr<sim::SensingModel> sensing)
    : world_(world), dt_(dt), sensing_(std::move(sensing)) {}

SimStateSource::SimStateSource(sim::World& world, double dt, sim::OverheadRenderer& renderer,
                               VisionTracker& tracker)
    : SimStateSource(world, dt, std::vector<sim::OverheadRenderer*>{&renderer}, nullptr, tracker) {}

SimStateSource::SimStateSource(sim::World& world, double dt, sim::OverheadRenderer* overhead,
                               sim::OnboardRenderer* onboard, VisionTracker& tracker)
    : SimStateSource(world, dt, overhead ? std::vector<sim::OverheadRenderer*>{overhead}
                                         : std::vector<sim::OverheadRenderer*>{},
                     onboard, tracker) {}

SimStateSource::SimStateSource(sim::World& world, double dt, std::vector<sim::OverheadRenderer*> fixed,
                               sim::OnboardRenderer* onboard, VisionTracker& tracker)
    : world_(world), dt_(dt), onboard_(onboard), tracker_(&tracker) {
  for (sim::OverheadRenderer* r : fixed) {
    FixedFeed f;
    f.renderer = r;
    fixed_.push_back(std::move(f));
  }
}

void SimStateSource::setFixedTiming(std::size_t i, double latency_s, double hz) {
  FixedFeed& f = fixed_.at(i);
  f.line.latency = latency_s;
  f.period = hz > 0.0 ? 1.0 / hz : 0.0;
}

bool SimStateSource::due(double period, double& next, double now) const {
  if (now + 0.5 * dt_ < next) return false;
  next = next < -1e200 ? now + period : next + period;
  if (next < now) next = now + period;
  return true;
}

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
  for (FixedFeed& f : fixed_)
    if (due(f.period, f.next, now)) f.line.in_flight.push_back({f.renderer->render(world_), now});
  if (onboard_ && due(onboard_period_, next_onboard_, now)) {
    cv::Mat view = onboard_->render(world_);
    if (blackout_ && blackout_(now)) view.setTo(cv::Scalar(90, 90, 90));
    onboard_view_.in_flight.push_back({view, now});
  }
  // (With several cameras the stage times add up.) The recording holds the
  // first fixed camera (its first video) and the onboard one.
  bool fed = false;
  for (std::size_t i = 0; i < fixed_.size(); ++i)
    fed |= deliver(fixed_[i].line, i == 0 && recorder_ ? 0 : -1, now, [&](const cv::Mat& view, double exposure) {
      tracker_->updateFixed(i, view, exposure, now, out);
    });
  const int onboard_video = recorder_ ? recorder_->cameraIndex("onboard") : -1;
  fed |= deliver(onboard_view_, onboard_video, now,
                 [&](const cv::Mat& view, double exposure) { tracker_->updateOnboard(view, exposure, now, out); });
  if (!fed) tracker_->refresh(now, out);  // between frames: predicted
  // The tick's picture: the first fixed camera's view when there is one,
  // else the last onboard view, held between its frames. Shared, not copied
  // (PushSession copies before it draws, and every render is a new image).
  out.frame = fixed_.empty() ? onboard_view_.last : fixed_.front().line.last;
  return true;
}

template <class Feed>
bool SimStateSource::deliver(DelayLine& line, int record, double now, const Feed& feed) {
  bool fed = false;
  // Half a microsecond: an arrival due at this tick is not missed by rounding.
  while (!line.in_flight.empty() && line.in_flight.front().exposure + line.latency <= now + 5e-7) {
    const DelayLine::Exposed f = std::move(line.in_flight.front());
    line.in_flight.pop_front();
    // Recorded at its arrival, as live: a replay subtracts the latency again.
    if (record >= 0) recorder_->recordFrame(static_cast<std::size_t>(record), f.view, f.exposure + line.latency);
    feed(f.view, f.exposure);
    line.last = f.view;
    fed = true;
  }
  return fed;
}

void SimStateSource::applySceneCameras(const Scene& scene) {
  setOnboardRate(scene.sim.onboard_fps);
  const std::vector<const CameraSection*> fixed = scene.fixedCameras();
  for (std::size_t i = 0; i < fixed.size() && i < fixed_.size(); ++i)
    setFixedTiming(i, fixed[i]->latency, fixed[i]->sim.fps);
  const CameraSection* on = scene.onboardCamera();
  onboard_view_.latency = on ? on->latency : 0.0;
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
