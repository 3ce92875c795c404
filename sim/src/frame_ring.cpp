#include "sim/frame_ring.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace cp::sim {

namespace {
// s: the simulated clock is a sum of physics steps, so an arrival computed
// as exposure + latency may miss the step it falls on by a rounding error.
constexpr double kClockTolerance = 1e-6;
}  // namespace

FrameRing::FrameRing(double latency, std::size_t capacity) : latency_(latency), capacity_(capacity) {
  if (!(latency >= 0.0) || !std::isfinite(latency))
    throw InputError("frame ring: latency must be >= 0 s (got " + std::to_string(latency) + ")");
  if (capacity < 1) throw InputError("frame ring: capacity must be >= 1");
}

void FrameRing::push(double exposure, std::vector<unsigned char> jpeg) {
  frames_.push_back({exposure, std::move(jpeg)});
  // Keep the newest frame servable at `exposure` and every later one.
  while (frames_.size() > 1 && arrival(frames_[1]) <= exposure + kClockTolerance) frames_.pop_front();
  while (frames_.size() > capacity_) frames_.pop_front();
}

const StampedJpeg* FrameRing::servable(double now) const {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it)
    if (arrival(*it) <= now + kClockTolerance) return &*it;
  return nullptr;
}

FrameRing::Pick FrameRing::pick(double now, double horizon) const {
  for (const StampedJpeg& f : frames_) {  // oldest first: the first arrival
    const double at = arrival(f);
    if (at > now + kClockTolerance && at <= now + horizon + kClockTolerance) return {&f, at};
  }
  if (const StampedJpeg* f = servable(now)) return {f, now};
  if (!frames_.empty()) return {&frames_.front(), arrival(frames_.front())};
  return {};
}

}  // namespace cp::sim
