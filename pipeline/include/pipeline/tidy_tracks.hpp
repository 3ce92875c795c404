#pragma once
// The tracks of a tidy run for its room figure: during each push, where the
// robot and the pushed object were seen, a point every `spacing` metres of
// their motion (a 10 x 5 m room with ten boxes stays a few thousand points
// whatever the control rate). A push's tracks begin with a break (NaN), so
// the robot's drive between pushes is not drawn as a straight line.
#include <vector>

#include "core/geometry.hpp"
#include "pipeline/session_observer.hpp"

namespace cp::pipeline {

class TidyTrackRecorder : public SessionObserver {
 public:
  /// Appends to `robot` and `object`, which must outlive the session.
  TidyTrackRecorder(std::vector<Vec2>& robot, std::vector<Vec2>& object, double spacing = 0.02);
  void onTick(const TickRecord& tick) override;

 private:
  static void add(std::vector<Vec2>& track, const Vec2& p, double spacing, bool& fresh);
  std::vector<Vec2>& robot_;
  std::vector<Vec2>& object_;
  double spacing_;
  bool robot_fresh_ = true, object_fresh_ = true;
};

}  // namespace cp::pipeline
