#pragma once
// How `run` on a room senses it: the overhead camera's stream (the scene's
// overhead camera, `run --camera`) through the real perception, as `tidy
// --sensing vision` looks at the rendered room (tidy_vision_sensing.hpp).
//
// - Looking at the room (`sensed`, once between two pushes): frames of the
//   stream go to RoomSighting (every object by its own tag) and to a
//   tracker of the robot's tag fused with its odometry, until every object
//   still in the room and the robot were seen in the last frames (at most
//   kLookTime). What was seen goes to the world (LiveTidyWorld). An object
//   not seen is a runtime fault naming it, unless it lies beside the robot
//   (kept where it was last seen: unseen_object.hpp); one whose last sighting lay
//   inside a receptacle that takes objects away counts as taken away.
// - Each push (`pushSource`) runs on the stream (CameraStateSource) with a
//   VisionTracker on the pushed object's tag, behind RoomRangeFilter (the
//   other objects where the camera saw them, looked at again every second
//   of the push), the robot at rest until the tracker has the robot and
//   the object (at most the run's --wait).
// - The watchers `run` has, every tick of a look, a drive and a push: the
//   robot's link (robot unreachable), the dead-man switch's supervisor,
//   odometry plausibility, the camera (lost, or silent while the push
//   fails): the source ends, the session stops the robot and ends as a
//   runtime fault (exit 3). `watch()` is the observer every push's session
//   must get (TidyOptions::run.observers) for the odometry and battery.
// - Recording (`recorder`, when given): every frame a look or a push reads
//   from the stream and every odometry sample, into one recording of the
//   whole run (frames between two of them, while the run plans, are not
//   read and so not recorded).
#include <memory>

#include "perception/frame_source.hpp"
#include "pipeline/recorder.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/session_observer.hpp"
#include "pipeline/tidy_live_world.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_sensing.hpp"

namespace cp::pipeline {

class LiveTidySensing : public TidySensing {
 public:
  /// `frames`: the overhead camera's stream. InputError naming the camera
  /// when the scene has no overhead one. `recorder` (may be null) records
  /// the stream as the recorder's camera 0, and the odometry. Everything
  /// given must outlive it.
  LiveTidySensing(const Scene& scene, const TidyRoom& room, LiveTidyWorld& world, perception::FrameSource& frames,
                  double wait_timeout, Recorder* recorder = nullptr);
  ~LiveTidySensing() override;

  Vec2 sensed(int j) override;
  StateSource& pushSource(int k, int pushed) override;

  /// The observer of every push's session: odometry plausibility (a fault
  /// the next tick reports) and the battery's warning.
  SessionObserver& watch();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::pipeline
