#pragma once
// The robot's odometry watched for plausibility while a push runs (run,
// sim --robot-url, replay): a session observer that hands, each tick, the
// samples new since the last tick and the command the robot was sent to
// robot_io::OdometryPlausibility (jump, seq backwards, frozen while
// commanded). Its fault() is a session fault: the push stops, exit 3.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/session_observer.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/odometry_plausibility.hpp"

namespace cp::pipeline {

class OdometryWatch : public SessionObserver {
 public:
  /// The samples new at tick time `now`, oldest first.
  using Feed = std::function<std::vector<robot_io::Odometry>(double now)>;
  /// Throws cp::InputError on bad parameters.
  OdometryWatch(const robot_io::PlausibilityParams& params, Feed feed);

  void onTick(const TickRecord& tick) override;
  /// What was implausible, with the values; nullopt while all is well.
  const std::optional<std::string>& fault() const { return check_.fault(); }

 private:
  robot_io::OdometryPlausibility check_;
  Feed feed_;
};

/// Live: the driver's latest sample whenever it is a new one.
OdometryWatch::Feed driverOdometryFeed(robot_io::Driver& driver);

/// Replay: the recorded samples (odometry.csv rows: t, then x, y, phi, vx,
/// vy, omega, seq) stamped up to each tick, as the replay feeds them.
OdometryWatch::Feed recordedOdometryFeed(std::vector<std::pair<double, std::array<double, 7>>> samples);

}  // namespace cp::pipeline
