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
// The supervisor is watched in turn: it writes a heartbeat every
// heartbeat_period, and check() (every control tick) reports it lost when its
// end of the socket closed (it was killed or crashed: seen at the next
// tick) or no heartbeat came for heartbeat_timeout (it was stopped, or hangs).
// A lost supervisor can zero nothing, so its loss is a runtime fault: the
// caller stops the robot itself and exits (exit 3); check() has already
// killed what is left of the supervisor, so that no stopped one can wake up
// later and send zeros to a robot someone else drives. There is no re-arm.
//
//   auto deadman = robot_io::armDeadManSwitch(scene.robot.rest);  // before moving
//   ... drive; every tick: if (auto lost = deadman->check()) { stop; exit 3 } ...
//   driver.stopAndWait(...);  // the robot is stopped
//   deadman->disarm();        // clean end: the supervisor exits quietly
//
// The supervisor is started with posix_spawn (no fork in a threaded process),
// in its own process group (a Ctrl-C in the terminal reaches only us), and
// found next to this executable (/proc/self/exe) unless a path is given.
#include <filesystem>
#include <memory>
#include <optional>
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
  /// s. How often the supervisor writes its heartbeat.
  double heartbeat_period = 0.05;
  /// s. No heartbeat for this long: the supervisor is lost (check()). The
  /// REST driver's link_timeout by default: a stopped supervisor stops the
  /// push as soon as a dead link would. Ten heartbeats, so that a supervisor
  /// kept from the CPU for a moment on a loaded machine is not lost.
  double heartbeat_timeout = 0.5;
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
  /// Call every control tick (never blocks): nullopt while the supervisor is
  /// there (or after a disarm or trip); once it is lost, a message naming it
  /// (corridor_push_deadman, its pid) and how it was lost, the same on every
  /// later call. On loss the switch is no longer armed, and the supervisor,
  /// should it still exist (stopped), is killed. `now`: monotonic seconds.
  std::optional<std::string> check(double now);
  std::optional<std::string> check();
  /// The supervisor's process id (-1 once reaped).
  int pid() const { return pid_; }

  static constexpr const char* kSupervisorName = "corridor_push_deadman";
  /// `kSupervisorName` in the directory of this process's executable.
  static std::filesystem::path defaultSupervisorPath();

 private:
  /// Reaps the supervisor, waiting up to `timeout_s`, then kills it.
  void reap(double timeout_s);
  /// Takes the complete lines of `inbox_` (heartbeats) into last_beat_.
  void readBeats();
  /// Records the loss (`how`), lets go of the socket, kills the supervisor.
  void lose(const std::string& how);

  DeadManParams params_;
  int fd_ = -1;    // our end of the socket pair
  int pid_ = -1;
  int spawned_pid_ = -1;     // for messages, after pid_ is reaped
  std::string inbox_;        // bytes from the supervisor not yet parsed
  double last_beat_ = -1.0;  // monotonic s of the newest heartbeat (or of "ready")
  std::optional<std::string> lost_;
};

/// The one call a session needs: a switch for the robot of `rest` (url,
/// sid) with the default supervisor next to this executable.
std::unique_ptr<DeadManSwitch> armDeadManSwitch(const RestParams& rest);

}  // namespace cp::robot_io
