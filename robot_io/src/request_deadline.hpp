#pragma once
// An overall deadline for one blocking HTTP request. cpp-httplib's timeouts
// apply per connect, per read and per write, so a server that trickles its
// reply a byte at a time holds a request for as long as it likes. A
// RequestDeadline is a small watchdog thread: arm() before the request,
// disarm() after it; if the deadline passes in between, it calls `abort`
// (httplib's Client::stop(), which shuts the socket down so the blocked read
// fails at once), and keeps calling it every few milliseconds until disarmed
// (stop() finds no socket while a connect is still in progress).
// Optionally it also aborts a request that grows too large: `overrun` is
// asked every poll period while armed (the client checks how many bytes its
// socket has received, which bounds an endless header stream that httplib
// would collect without limit).
// Private to robot_io.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace cp::robot_io {

class RequestDeadline {
 public:
  /// `overrun` (may be empty): true when the request in progress must be
  /// aborted for its size; asked every `poll_period` s while armed.
  explicit RequestDeadline(std::function<void()> abort, std::function<bool()> overrun = {},
                           double poll_period = 0.002);
  ~RequestDeadline();
  RequestDeadline(const RequestDeadline&) = delete;
  RequestDeadline& operator=(const RequestDeadline&) = delete;

  /// The request starting now must end by `deadline` (cp::monotonicNow seconds).
  void arm(double deadline);
  /// The request ended; true when the deadline had fired (the request was
  /// aborted). Waits for an abort in progress, so that no abort meant for
  /// this request can hit the next one.
  bool disarm();
  /// After disarm(): the abort was for the request's size (overrun), not its time.
  bool overran() const { return overran_; }

 private:
  void loop();

  std::function<void()> abort_;
  std::function<bool()> overrun_;
  double poll_period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool armed_ = false;
  bool fired_ = false;
  bool overran_ = false;
  unsigned long seq_ = 0;  // arm() count: an overrun answer is for the request it was asked for
  bool quit_ = false;
  bool aborting_ = false;  // abort_ is running (unlocked)
  double deadline_ = 0.0;
  std::thread thread_;
};

}  // namespace cp::robot_io
