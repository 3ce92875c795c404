#pragma once
// The robot's battery watched while a push runs: the operator is told once,
// in the log (and so on the console's log panel), when the robot says its
// battery is low. A Robotino that reports batteryLow shuts itself down a
// little later, which the link watch would then report as a lost robot; the
// warning comes first and says why. It does not stop the push: stopping
// early is no safer than finishing, and the robot's own shutdown stops it.
#include <optional>
#include <string>

#include "pipeline/session_observer.hpp"
#include "robot_io/driver.hpp"

namespace cp::pipeline {

/// The warning for this reading, nullopt when the battery is not low. Pure.
std::optional<std::string> batteryWarning(const std::optional<robot_io::PowerState>& power);

class BatteryWatch : public SessionObserver {
 public:
  explicit BatteryWatch(robot_io::Driver& driver) : driver_(driver) {}
  void onTick(const TickRecord& tick) override;
  /// The warning given, if one was.
  const std::optional<std::string>& warned() const { return warned_; }

 private:
  robot_io::Driver& driver_;
  std::optional<std::string> warned_;
};

}  // namespace cp::pipeline
