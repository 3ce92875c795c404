#pragma once
// Makes sure the robot is never left moving when the process ends: a
// StopGuard zeros every registered driver when it goes out of scope (normal
// exit, or an exception unwinding main), on SIGINT/SIGTERM, and on
// std::terminate. Declare it after the drivers it guards, so it is destroyed
// before them:
//
//   auto driver = robot_io::makeRobotinoRest(params);
//   robot_io::StopGuard guard({driver.get()});
//   while (!robot_io::StopGuard::stopRequested()) { ... }
//
// A signal does not run HTTP in the signal handler: the handler writes to a
// pipe and a watcher thread stops the drivers (and waits for the zeros to be
// delivered), then sets stopRequested() so the program can leave its loop.
// If it has not finished within exit_grace, the watcher ends the process
// with 128 + signal. A crash (SIGSEGV, SIGKILL, ...) runs nothing of this;
// robot_io::DeadManSwitch covers it from a supervisor process.
#include <initializer_list>
#include <vector>

#include "robot_io/driver.hpp"

namespace cp::robot_io {

struct StopGuardParams {
  /// s. How long each stop waits for a zero to be delivered to a driver.
  double stop_timeout = 0.5;
  /// s. After a signal and the stop, how long the program may take to exit
  /// on its own before the process is ended with 128 + signal.
  double exit_grace = 3.0;
  /// Install the SIGINT/SIGTERM handlers (the first guard's setting counts).
  bool handle_signals = true;
};

class StopGuard {
 public:
  explicit StopGuard(StopGuardParams params = {});
  explicit StopGuard(std::initializer_list<Driver*> drivers, StopGuardParams params = {});
  /// Stops (and waits for zeros on) this guard's drivers, unregisters them;
  /// the last guard restores the previous signal and terminate handlers.
  ~StopGuard();
  StopGuard(const StopGuard&) = delete;
  StopGuard& operator=(const StopGuard&) = delete;

  /// Registers a driver (it must outlive this guard or be removed first).
  void add(Driver& driver);
  void remove(Driver& driver);

  /// True once SIGINT or SIGTERM arrived (set before the drivers are stopped,
  /// so a control loop stops commanding at once).
  static bool stopRequested();
  /// The signal that asked for the stop, 0 if none.
  static int signalNumber();
  /// Zeros every registered driver now and waits up to stop_timeout each.
  static void stopAll();

 private:
  std::vector<Driver*> owned_;  // the drivers this guard registered
};

}  // namespace cp::robot_io
