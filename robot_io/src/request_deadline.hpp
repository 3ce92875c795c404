#pragma once
// An overall deadline for one blocking HTTP request. cpp-httplib's timeouts
// apply per connect, per read and per write, so a server that trickles its
// reply a byte at a time holds a request for as long as it likes. A
// RequestDeadline is a small watchdog thread: arm() before the request,
// disarm() after it; if the deadline passes in between, it calls `abort`
// (httplib's Client::stop(), which shuts the socket down so the blocked read
// fails at once), and keeps calling it every few milliseconds until disarmed
// (stop() finds no socket while a connect is still in progress).
// Private to robot_io.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace cp::robot_io {

class RequestDeadline {
 public:
  explicit RequestDeadline(std::function<void()> abort);
  ~RequestDeadline();
  RequestDeadline(const RequestDeadline&) = delete;
  RequestDeadline& operator=(const RequestDeadline&) = delete;

  /// The request starting now must end by `deadline` (cp::monotonicNow seconds).
  void arm(double deadline);
  /// The request ended; true when the deadline had fired (the request was
  /// aborted). Waits for an abort in progress, so that no abort meant for
  /// this request can hit the next one.
  bool disarm();

 private:
  void loop();

  std::function<void()> abort_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool armed_ = false;
  bool fired_ = false;
  bool quit_ = false;
  bool aborting_ = false;  // abort_ is running (unlocked)
  double deadline_ = 0.0;
  std::thread thread_;
};

}  // namespace cp::robot_io
