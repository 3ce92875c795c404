#include "pipeline/wall_clock_pacer.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "core/clock.hpp"

namespace cp::pipeline {

double pacingDelay(double sim_t0, double wall_t0, double sim_t, double wall_now, double speed) {
  if (!(speed > 0.0) || !std::isfinite(speed)) return 0.0;
  const double due = wall_t0 + (sim_t - sim_t0) / speed;
  return due > wall_now ? due - wall_now : 0.0;
}

WallClockPacer::WallClockPacer(double speed, Clock now, Sleep sleep)
    : speed_(speed), now_(now ? std::move(now) : Clock(monotonicNow)),
      sleep_(sleep ? std::move(sleep) : Sleep([](double s) {
        std::this_thread::sleep_for(std::chrono::duration<double>(s));
      })) {}

void WallClockPacer::onTick(const TickRecord& tick) {
  if (!(speed_ > 0.0) || !std::isfinite(speed_)) return;
  const double sim_t = tick.state.t;
  const double wall = now_();
  // The first tick anchors the schedule; so does a loop that fell behind.
  const double lag = anchored_ ? wall - (wall_t0_ + (sim_t - sim_t0_) / speed_) : 0.0;
  if (!anchored_ || lag > kMaxLagS) {
    anchored_ = true;
    sim_t0_ = sim_t;
    wall_t0_ = wall;
    return;
  }
  const double wait = pacingDelay(sim_t0_, wall_t0_, sim_t, wall, speed_);
  if (wait > 0.0) sleep_(wait);
}

}  // namespace cp::pipeline
