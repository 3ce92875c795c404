#pragma once
// `corridor_push robot jog`: drive a Robotino briefly through the safety
// limits, then stop it, with every guard a push has: the dead-man switch
// armed before anything moves (disarmed only after a confirmed stop), the
// stop guard zeroing the driver on SIGINT/SIGTERM, a failed link or a lost
// supervisor ending the jog at once.
#include <optional>

#include "robot_io/driver.hpp"
#include "robot_io/jog_loop.hpp"
#include "robot_io/robot_config.hpp"

namespace cp::robot_io {

struct JogResult {
  bool interrupted = false;       ///< ended by SIGINT/SIGTERM (the robot stopped)
  std::optional<Odometry> start;  ///< odometry before and after (nullopt: none received)
  std::optional<Odometry> end;
};

/// Jogs the robot of `config` (robot.rest, robot.safety) with `params`,
/// waiting up to `connect_wait` s for it to answer. cp::RuntimeFault, after
/// the robot is stopped, when it is unreachable, its link fails, the stop
/// cannot be confirmed or the supervisor is lost.
JogResult jogRobot(const RobotConfig& config, const JogLoopParams& params, double connect_wait);

}  // namespace cp::robot_io
