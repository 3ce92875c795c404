#pragma once
// The last few encoded frames of one camera, stamped with their exposure on
// the simulated clock, for a camera whose frames arrive `latency` after they
// were exposed (the scene camera's `latency`): a frame exposed at t is
// servable from t + latency on, and what a viewer gets at any moment is the
// newest servable frame. sim-server's world backend keeps one per camera
// (RobotinoWorldBackend); frames are encoded once, when pushed. Not
// thread-safe: the backend holds its lock.
#include <cstddef>
#include <deque>
#include <vector>

namespace cp::sim {

struct StampedJpeg {
  double exposure = 0.0;  ///< s, simulated time the frame shows
  std::vector<unsigned char> jpeg;
};

class FrameRing {
 public:
  /// `latency` s (>= 0, finite) from exposure to arrival; at most `capacity`
  /// frames (>= 1) kept, the oldest dropped first. Throws cp::InputError on
  /// bad values.
  explicit FrameRing(double latency = 0.0, std::size_t capacity = 64);

  double latency() const { return latency_; }
  /// A frame exposed at `exposure` (no earlier than the newest one's). Frames
  /// older than the newest servable at `exposure` are dropped: no viewer can
  /// get them any more.
  void push(double exposure, std::vector<unsigned char> jpeg);
  /// The newest frame with exposure + latency <= now; null when none is.
  const StampedJpeg* servable(double now) const;

  /// What a viewer asking at `now` is to get, and from when: the first frame
  /// still on its way that arrives within `horizon` s (the camera's frame
  /// period: a stream polling at that rate gets every frame at its arrival,
  /// even with a latency of several periods), else the newest that has
  /// arrived (at `now`), else the first still on its way (the first frame
  /// of a camera). `frame` is null when the ring is empty.
  struct Pick {
    const StampedJpeg* frame = nullptr;
    double at = 0.0;  ///< s, when it is served: `now`, or the frame's arrival
  };
  Pick pick(double now, double horizon) const;
  const StampedJpeg* newest() const { return frames_.empty() ? nullptr : &frames_.back(); }
  const StampedJpeg* oldest() const { return frames_.empty() ? nullptr : &frames_.front(); }
  /// s, when `f` arrives: its exposure + latency.
  double arrival(const StampedJpeg& f) const { return f.exposure + latency_; }
  std::size_t size() const { return frames_.size(); }
  void clear() { frames_.clear(); }

 private:
  double latency_;
  std::size_t capacity_;
  std::deque<StampedJpeg> frames_;  // oldest first
};

}  // namespace cp::sim
