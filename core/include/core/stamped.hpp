#pragma once
// A value with the monotonic time (seconds) at which it was true, so that
// consumers can tell how old it is and refuse stale input.

namespace cp {

template <typename T>
struct Stamped {
  T value{};
  double stamp = -1.0;  ///< seconds on the monotonic clock; < 0 means "never set"
  bool valid() const { return stamp >= 0.0; }
  double age(double now) const { return valid() ? now - stamp : 1e300; }
};

}  // namespace cp
