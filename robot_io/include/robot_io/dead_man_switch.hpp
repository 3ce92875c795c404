#pragma once
// A dead-man switch outside the process that may die. A crash (SIGSEGV,
// abort, SIGKILL, the OOM killer) runs none of our stop paths, so a small
// supervisor process (corridor_push_deadman) holds the robot's address and
// one end of a socket pair whose other end only this process holds. When
// that closes without a clean "disarm" (the kernel closes it when the process
// dies, however it dies), the supervisor POSTs zeros to /data/omnidrive for
// zero_duration at zero_hz, each on a fresh connection, then exits. After a
// clean disarm it exits quietly.
//
//   auto deadman = robot_io::armDeadManSwitch(scene.robot.rest);  // before moving
//   ... drive ...
//   driver.stopAndWait(...);  // the robot is stopped
//   deadman->disarm();        // clean end: the supervisor exits quietly
//
// The supervisor is started with posix_spawn (no fork in a threaded process),
// in its own process group (a Ctrl-C in the terminal reaches only us), and
// found next to this executable (/proc/self/exe) unless a path is given.
#include <filesystem>
#include <memory>
#include <string>

#include "robot_io/robotino_rest.hpp"

namespace cp::robot_io {

struct DeadManParams {
  /// Robot base URL, "http://host[:port]"; checked like RestParams::url.
  std::string url;
  /// Robotino client id sent as ?sid= with the zeros.
  std::string sid = "corridor_push";
  /// s. How long the supervisor keeps sending zeros once the parent is gone.
  double zero_duration = 0.5;
  /// Hz. Rate of those zeros.
  double zero_hz = 20.0;
  /// s. Overall limit of each zero POST (connect + reply).
  double request_timeout = 0.1;
  /// s. Longest wait for the supervisor to report that it is ready.
  double ready_timeout = 2.0;
  /// The supervisor executable; empty: defaultSupervisorPath().
  std::filesystem::path supervisor;
};

class DeadManSwitch {
 public:
  /// Spawns the supervisor and waits until it is ready (armed() is then
  /// true). Throws cp::InputError on a bad URL, sid or parameter, and
  /// cp::RuntimeFault when the supervisor is missing or does not start.
  explicit DeadManSwitch(const DeadManParams& params);
  /// Not disarmed: trips (the supervisor sends zeros), then waits for it to
  /// finish (about zero_duration). Disarmed: nothing left to do.
  ~DeadManSwitch();
  DeadManSwitch(const DeadManSwitch&) = delete;
  DeadManSwitch& operator=(const DeadManSwitch&) = delete;

  /// Clean end (call once the robot is known to be stopped): the supervisor
  /// exits without sending anything. Waits for it (bounded). Idempotent.
  void disarm();
  /// Lets go without disarming, as a crash would: the supervisor sends its
  /// zeros now (tests; or a fault path that wants a second stop channel).
  /// Does not wait.
  void trip();
  bool armed() const { return fd_ >= 0; }
  /// The supervisor's process id (-1 once reaped).
  int pid() const { return pid_; }

  static constexpr const char* kSupervisorName = "corridor_push_deadman";
  /// `kSupervisorName` in the directory of this process's executable.
  static std::filesystem::path defaultSupervisorPath();

 private:
  /// Reaps the supervisor, waiting up to `timeout_s`, then kills it.
  void reap(double timeout_s);

  DeadManParams params_;
  int fd_ = -1;    // our end of the socket pair
  int pid_ = -1;
};

/// The one call a session needs: a switch for the robot of `rest` (url,
/// sid) with the default supervisor next to this executable.
std::unique_ptr<DeadManSwitch> armDeadManSwitch(const RestParams& rest);

}  // namespace cp::robot_io
