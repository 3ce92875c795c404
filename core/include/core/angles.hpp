#pragma once
// Angle helpers. Every angle in the project is radians, wrapped to (-pi, pi].
#include <numbers>

namespace cp {

constexpr double kPi = std::numbers::pi;

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

/// Signed smallest rotation from `from` to `to`, in (-pi, pi].
double angleDiff(double to, double from);


constexpr double deg2rad(double d) { return d * kPi / 180.0; }
constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

}  // namespace cp
