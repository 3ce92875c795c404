#pragma once
// The in-process simulated robot behind the Driver interface: the integrator
// wires the callbacks to sim::World (setCommand, odometry, bumper). Calls go
// straight through on the caller's thread, so the callbacks must be cheap and
// thread-safe if the driver is shared with a StopGuard.
#include <functional>
#include <memory>
#include <optional>

#include "robot_io/driver.hpp"

namespace cp::robot_io {

/// `send` receives every command (zeros on stop); `odom` returns the latest
/// odometry (stamp set by the callee, or -1 for "stamp it now"); `bumper`
/// the bumper; `ranges` the distance sensors (stamp likewise). Null
/// callbacks are allowed: odometry() then returns nullopt, bumper() false,
/// rangeScan() an empty scan, and a null `send` makes commands no-ops. The
/// state is always Connected.
std::unique_ptr<Driver> makeCallbackDriver(std::function<void(const cp::Twist2&)> send,
                                           std::function<std::optional<Odometry>()> odom,
                                           std::function<bool()> bumper,
                                           std::function<RangeScan()> ranges = {});

}  // namespace cp::robot_io
