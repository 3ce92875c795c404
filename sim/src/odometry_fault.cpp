#include "sim/odometry_fault.hpp"

#include <spdlog/spdlog.h>

#include "core/clock.hpp"
#include "core/errors.hpp"

namespace cp::sim {

OdometryFault parseOdometryFault(const std::string& text, const std::string& option) {
  if (text == "none") return OdometryFault::None;
  if (text == "jump") return OdometryFault::Jump;
  if (text == "freeze") return OdometryFault::Freeze;
  if (text == "backwards") return OdometryFault::Backwards;
  throw InputError(option + ": must be none, jump, freeze or backwards (got '" + text + "')");
}

const char* toString(OdometryFault f) {
  switch (f) {
    case OdometryFault::None: return "none";
    case OdometryFault::Jump: return "jump";
    case OdometryFault::Freeze: return "freeze";
    case OdometryFault::Backwards: return "backwards";
  }
  return "unknown";
}

OdometryFaultBackend::OdometryFaultBackend(RobotBackend& inner, OdometryFault fault, double after)
    : inner_(inner), fault_(fault), after_(after) {
  if (!(after >= 0.0 && after <= 3600.0))
    throw InputError("odometry fault: the start must be within 0..3600 s after the first motion (got " +
                     std::to_string(after) + ")");
}

void OdometryFaultBackend::setVelocity(const cp::Twist2& v) {
  {
    std::lock_guard lock(mutex_);
    if (first_motion_ < 0.0 && !v.isZero()) first_motion_ = monotonicNow();
  }
  inner_.setVelocity(v);
}

std::array<double, 7> OdometryFaultBackend::odometry() {
  std::array<double, 7> o = inner_.odometry();
  std::lock_guard lock(mutex_);
  if (fault_ == OdometryFault::None || first_motion_ < 0.0 || monotonicNow() < first_motion_ + after_) return o;
  if (!active_) {
    active_ = true;
    frozen_ = o;
    seq_ = o[6];
    // With the monotonic time, the clock the command log uses (process tests).
    spdlog::info("sim-server: odometry fault '{}' from now on (seq {:.0f}) at {:.6f}", toString(fault_), o[6],
                 monotonicNow());
  }
  switch (fault_) {
    case OdometryFault::Jump: o[0] += kJump; break;
    case OdometryFault::Freeze: o = *frozen_; break;
    case OdometryFault::Backwards: o[6] = seq_ > 0.0 ? (seq_ -= 1.0) : 0.0; break;
    case OdometryFault::None: break;
  }
  return o;
}

bool OdometryFaultBackend::active() const {
  std::lock_guard lock(mutex_);
  return active_;
}

}  // namespace cp::sim
