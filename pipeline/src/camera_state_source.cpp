#include "pipeline/camera_state_source.hpp"

#include <cstdio>

#include "core/clock.hpp"

namespace cp::pipeline {

CameraStateSource::CameraStateSource(perception::FrameSource& frames, VisionTracker& tracker, robot_io::Driver* driver,
                                 Recorder* recorder, const CameraSourceParams& params)
    : frames_(frames), tracker_(tracker), driver_(driver), recorder_(recorder), params_(params) {}

bool CameraStateSource::next(TickState& out) {
  perception::Frame frame;
  const bool got = frames_.read(frame);
  const double now = monotonicNow();
  out.t = now;
  now_ = now;
  out.frame.release();
  out.times = StageTimes{};
  if (!got) {
    if (frames_.isFinite()) {
      reason_ = "end of " + frames_.describe();
      return false;
    }
    if (stall_start_ < 0) stall_start_ = now;
    if (now - stall_start_ > params_.camera_lost_timeout) {
      reason_ = "camera lost (" + frames_.describe() + "): " + frames_.lastError();
      return false;
    }
    tracker_.refresh(now, out);  // a stale tick: the ages grow, the safety layer stops the robot
    return true;
  }
  stall_start_ = -1.0;
  if (driver_) {
    // Each sample once: the poller's latest is read again at every frame
    // until the next arrives (odometry.csv holds each stamp once).
    if (const auto o = driver_->odometry(); o && onRecordedClock(o->stamp) > last_odometry_stamp_) {
      last_odometry_stamp_ = onRecordedClock(o->stamp);
      const std::array<double, 7> odo{o->x, o->y, o->phi, o->vx, o->vy, o->omega, static_cast<double>(o->seq)};
      tracker_.addOdometry(o->stamp, odo);
      if (recorder_) recorder_->recordOdometry(o->stamp, odo);
    }
    // The robot's own distance sensors and bumper, for the collision monitor:
    // what is near the robot, also where the camera does not see.
    const robot_io::RangeScan scan = driver_->rangeScan();
    out.movers.ranges = scan.readings;
    out.movers.ranges_stamp = scan.stamp;
    out.movers.bumper = driver_->bumper();
  }
  if (recorder_) recorder_->recordFrame(0, frame.image, frame.stamp);
  out.frame = frame.image;
  // The first camera: the overhead one, or the onboard one when it is the
  // only camera (VisionTracker::update routes it).
  tracker_.update(frame.image, frame.stamp - params_.latency, now, out);
  if (second_) {
    perception::Frame other;
    if (second_->read(other)) {
      if (const int i = recorder_ ? recorder_->cameraIndex("onboard") : -1; i > 0)
        recorder_->recordFrame(static_cast<std::size_t>(i), other.image, other.stamp);
      tracker_.updateOnboard(other.image, other.stamp - second_latency_, now, out);
    }
  }
  for (const FixedCamera& c : more_fixed_) {
    perception::Frame other;
    if (c.frames->read(other)) tracker_.updateFixed(c.index, other.image, other.stamp - c.latency, now, out);
  }
  return true;
}

std::optional<std::string> CameraStateSource::inputFault() const {
  if (stall_start_ < 0 || now_ - stall_start_ < params_.silence_is_fault) return std::nullopt;
  char silent[32];
  std::snprintf(silent, sizeof silent, "%.1f", now_ - stall_start_);
  const std::string error = frames_.lastError();
  return "camera lost (" + frames_.describe() + "): no frame for " + silent + " s" + (error.empty() ? "" : ": " + error);
}

}  // namespace cp::pipeline
