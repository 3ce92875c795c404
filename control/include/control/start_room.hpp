#pragma once
// [ours] The room past the corridor's edge a robot keeps from where it was
// put (corridor_start_room). A robot put beside an object at the path's
// first waypoint lies outside a narrow corridor, whose end is round: at
// w = 1.0 m the pushing pose behind an object on the first waypoint is
// 0.2 m past that end for every object of r_O >= 0.05 m. Pulled inside at
// once (the corridor guard), the robot pushes from 40 deg off behind and
// drives the object to the far edge before the first 0.3 m of the path.
// The judge (pipeline/push_judge.hpp) does not blame a disc for where it
// was put until it has been inside once; the guard may keep the same
// rule: as far out as the robot started, until it is first inside.
namespace cp::control {

class StartRoom {
 public:
  void reset() {
    started_ = false;
    room_ = 0.0;
  }
  /// One tick with `excess` (m): how far the robot's disc lies past the
  /// corridor's edge (<= 0: inside). Returns room(): the first tick's excess
  /// (at least 0) until a tick with excess <= 0, then 0 for good. A
  /// non-finite excess is ignored.
  double update(double excess);
  /// m: how far past the edge the guard may let the robot go.
  double room() const { return room_; }

 private:
  bool started_ = false;
  double room_ = 0.0;
};

}  // namespace cp::control
