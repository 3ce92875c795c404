#pragma once
// Is the robot's odometry believable? Three rules, each a pure function, and
// a checker that applies them to a stream of samples and the commands of the
// control loop:
//
//  - jump: between two samples the pose moved farther than the robot can
//    drive (its declared speed limits times speed_margin, over the samples'
//    stamp difference plus stamp_slack, plus distance/angle slack);
//  - seq: the robot's sequence number went backwards;
//  - frozen: since the pose last changed, the commands have asked for
//    motion for frozen_time in all (a tick's command counts until the next
//    tick, for at most command_hold).
//
// A violating sample is not taken as the reference for the next one (the
// next is compared with the last plausible sample), so a one-off glitch
// costs one violation and a lasting one (odometry reset, relocated, running
// backwards) violates at every sample. Each violation warns; the checker
// faults at the max_violations-th violation within violation_window (a frozen
// odometry violates once per tick while it stays frozen). The caller stops
// the robot on the fault (a runtime fault, exit 3).
//
//   robot_io::OdometryPlausibility check(robot_io::plausibilityFor(scene.robot.safety));
//   every new sample:  check.addSample(odometry);
//   every tick:        check.tick(sent_command, now);  if (check.fault()) stop;
#include <deque>
#include <optional>
#include <string>

#include "core/geometry.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/safety_layer.hpp"

namespace cp::robot_io {

struct PlausibilityParams {
  /// m/s and rad/s: the fastest the robot is ever commanded (SafetyParams).
  double max_speed = 0.3;
  double max_angular_speed = 1.5;
  /// Factor on both speeds: overshoot of the drive, a shove, the odometry's
  /// own scale error.
  double speed_margin = 2.0;
  /// s added to the stamp difference: live stamps are the samples' arrival,
  /// which jitters by up to one request (request_timeout 0.4 s by default).
  double stamp_slack = 0.5;
  /// m and rad always allowed between two samples (the odometry's resolution).
  double distance_slack = 0.05;
  double angle_slack = 0.1;
  /// s of motion commands the pose may stay unchanged through (a real robot
  /// answers a command within about 0.1 s).
  double frozen_time = 1.0;
  /// s a tick's command counts for at most: longer gaps between ticks count
  /// this much, as the driver zeros a command not renewed (command_ttl).
  double command_hold = 0.25;
  /// A command at least this fast asks for motion (m/s, rad/s).
  double moving_speed = 0.05;
  double moving_angular_speed = 0.2;
  /// Less than this between samples counts as unchanged (m, rad): at
  /// moving_speed the robot covers 50 mm in frozen_time.
  double still_distance = 1e-3;
  double still_angle = 1e-3;
  /// The fault: this many violations within violation_window seconds.
  int max_violations = 3;
  double violation_window = 1.0;
};

/// The rules' limits for a robot with these safety limits.
PlausibilityParams plausibilityFor(const SafetyParams& safety);

/// Throws cp::InputError naming the parameter unless each value is finite
/// and in its range (speeds and times > 0, max_violations >= 1).
void validate(const PlausibilityParams& params);

/// The pose change from `prev` to `cur` is farther (or turns more) than the
/// robot can go in their stamp difference: what moved, how far, in what
/// time, and the bound. nullopt when plausible (or when `cur` is not later).
std::optional<std::string> checkJump(const Odometry& prev, const Odometry& cur, const PlausibilityParams& params);

/// `cur.seq` is below `prev.seq`: both numbers. Equal is fine (a re-read).
std::optional<std::string> checkSeq(const Odometry& prev, const Odometry& cur);

/// The pose has been unchanged for `unchanged_for` s, and in that time the
/// commands asked for motion for `commanded_for` s: frozen when both reach
/// frozen_time. `pose`: where it is frozen, for the message.
std::optional<std::string> checkFrozen(double unchanged_for, double commanded_for, const Odometry& pose,
                                       const PlausibilityParams& params);

/// True when `cmd` asks for motion (moving_speed, moving_angular_speed).
bool asksForMotion(const Twist2& cmd, const PlausibilityParams& params);
/// True when `cur` is where `ref` was (still_distance, still_angle).
bool isStill(const Odometry& ref, const Odometry& cur, const PlausibilityParams& params);

class OdometryPlausibility {
 public:
  /// Throws cp::InputError naming a bad parameter (validate()).
  explicit OdometryPlausibility(const PlausibilityParams& params);

  /// A sample as it arrived; one whose stamp is not later than the last one
  /// seen is a re-read and ignored. Returns the violation, if any.
  std::optional<std::string> addSample(const Odometry& sample);
  /// Once per control tick: `commanded` is what the robot was sent (it
  /// counts until the next tick), `now` the samples' clock. Returns the
  /// frozen violation, if any.
  std::optional<std::string> tick(const Twist2& commanded, double now);

  /// Set at the max_violations-th violation within violation_window: what was
  /// implausible, the values, and how often; kept from then on.
  const std::optional<std::string>& fault() const { return fault_; }
  long violations() const { return violations_; }
  const PlausibilityParams& params() const { return params_; }

 private:
  /// Counts a violation at `t`, warns, and faults at the limit.
  void violate(const std::string& what, double t);

  PlausibilityParams params_;
  std::optional<Odometry> last_seen_;  // the newest sample (re-reads are skipped)
  std::optional<Odometry> accepted_;   // the last plausible sample, what the next is compared with
  std::optional<Odometry> still_ref_;  // the pose the odometry has stayed at
  double still_since_ = 0.0;           // when it arrived there (sample stamp)
  double commanded_for_ = 0.0;         // s of motion commands since then
  double last_tick_ = -1.0;            // the previous tick's time; < 0: none yet
  bool last_moving_ = false;           // the previous tick's command asked for motion
  std::deque<double> recent_;          // times of the violations within the window
  long violations_ = 0;
  std::optional<std::string> fault_;
};

}  // namespace cp::robot_io
