#pragma once
// Paces a lockstep (simulated) push to the wall clock, so that an operator
// watching the console sees it at the robot's pace: `sim --speed X` runs X
// seconds of simulated time per wall second (1: real time; 0: unpaced, as
// fast as the machine goes). An observer: each tick it sleeps until the
// wall clock has caught up with the tick's simulated time.
#include <functional>

#include "pipeline/session_observer.hpp"

namespace cp::pipeline {

/// Seconds to wait before going on after a tick at simulated time `sim_t`,
/// when pacing began at simulated time `sim_t0` and wall time `wall_t0` and
/// the wall clock now reads `wall_now`: the wall must reach
/// wall_t0 + (sim_t - sim_t0) / speed. 0 when unpaced (speed <= 0 or not
/// finite) or when the loop is at or behind its schedule.
double pacingDelay(double sim_t0, double wall_t0, double sim_t, double wall_now, double speed);

class WallClockPacer : public SessionObserver {
 public:
  using Clock = std::function<double()>;        ///< s, monotonic
  using Sleep = std::function<void(double s)>;  ///< waits s seconds

  /// A loop that falls more than this behind its schedule (a slow tick, the
  /// machine busy) is paced from where it is instead of racing to catch up:
  /// the operator sees the push at the set speed, never a burst.
  static constexpr double kMaxLagS = 0.25;

  /// `speed` as pacingDelay(); the clock and the sleep are the monotonic wall
  /// clock and a thread sleep unless a test passes its own.
  explicit WallClockPacer(double speed, Clock now = {}, Sleep sleep = {});

  void onTick(const TickRecord& tick) override;
  double speed() const { return speed_; }

 private:
  double speed_;
  Clock now_;
  Sleep sleep_;
  bool anchored_ = false;
  double sim_t0_ = 0.0, wall_t0_ = 0.0;
};

}  // namespace cp::pipeline
