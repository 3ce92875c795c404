#include "pipeline/tidy_tracks.hpp"

#include "core/angles.hpp"

namespace cp::pipeline {

TidyTrackRecorder::TidyTrackRecorder(std::vector<Vec2>& robot, std::vector<Vec2>& object, double spacing)
    : robot_(robot), object_(object), spacing_(spacing) {}

void TidyTrackRecorder::add(std::vector<Vec2>& track, const Vec2& p, double spacing, bool& fresh) {
  if (!isFinite(p)) return;
  if (fresh) {
    if (!track.empty()) track.emplace_back(kNaN, kNaN);
    track.push_back(p);
    fresh = false;
    return;
  }
  if ((p - track.back()).norm() >= spacing) track.push_back(p);
}

void TidyTrackRecorder::onTick(const TickRecord& tick) {
  const TickState& s = tick.state;
  // Only what was seen this tick or just before: a stale estimate is where
  // the object was, not where it is.
  if (s.robot_age < 0.5) add(robot_, s.robot.position(), spacing_, robot_fresh_);
  if (s.object_age < 0.5) add(object_, s.object, spacing_, object_fresh_);
}

}  // namespace cp::pipeline
