#pragma once
// The unit tests' sine, y = sin(x) for x in [0, 2 pi] resampled every
// 5 cm: the target point's tests and the object's-room tests place objects
// and corridors along this one path.
#include <vector>

#include "core/angles.hpp"
#include "core/path.hpp"

namespace cp::control_test {

inline Path unitSinePath() {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 200; ++i) {
    const double x = 2.0 * kPi * i / 200.0;
    pts.emplace_back(x, std::sin(x));
  }
  return Path(pts).resampled(0.05);
}

}  // namespace cp::control_test
