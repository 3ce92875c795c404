#pragma once
// [ours] A latch on the push's progress: it closes after `after` seconds in
// which the remaining way has not dropped by `progress_min`, and opens again
// once the way has dropped by `release` since it closed. The skill uses one
// (stall_room_time) to let the robot past the corridor's edge, where it cannot
// fit beside the object, only while the push is stuck without that room.
namespace cp::control {

class StallLatch {
 public:
  /// after <= 0: never closes.
  StallLatch(double after = 0.0, double progress_min = 0.02, double release = 0.1)
      : after_(after), progress_min_(progress_min), release_(release) {}
  void reset();
  /// One tick at time t (s) with `remaining` (m) of the way left; returns closed().
  bool update(double t, double remaining);
  /// The robot was held (a safety function) for dt s: no progress was possible, the clock stands.
  void hold(double dt) { t_best_ += dt; }
  bool closed() const { return closed_; }

 private:
  double after_, progress_min_, release_;
  bool closed_ = false;
  bool started_ = false;
  double best_ = 0.0;    // m, the least remaining way since the last progress
  double t_best_ = 0.0;  // s, when it was reached
};

}  // namespace cp::control
