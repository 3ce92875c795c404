#pragma once
// Monotonic time in seconds. Simulation and replay pass their own time
// explicitly; only live I/O reads the wall.
#include <chrono>

namespace cp {

inline double monotonicNow() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace cp
