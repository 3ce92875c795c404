#pragma once
// Keeps slow and hostile clients from holding the console's connections:
// a cap on open connections per client address and in all, and deadlines.
// A connection is "waiting" from its connect (or from the end of its
// previous reply) until its request is complete (head and body), then
// "working" while the console prepares the reply (an app callback, a video
// stream), then "sending" until the reply is out. When a cap is reached the
// oldest waiting connection is closed rather than the new one refused (the
// operator's fresh request gets in however many clients trickle, as long as
// it is sent at once); with none waiting, the oldest one whose reply has
// been stuck for a second (a client that does not read); with neither, the
// new one. A working connection is never closed. Deadlines: a request must
// be complete within request_timeout_s, a reply taken within reply_timeout_s.
//
// Closing is shutdown(2) on the socket: the HTTP server notices at its next
// read and frees the connection itself (it still owns the descriptor, which
// closed() releases before the server closes it, so a descriptor number is
// never shut down after reuse). Thread-safe.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace cp::ui {

struct ConnectionLimits {
  int max_connections = 128;
  int max_per_client = 64;
  double request_timeout_s = 5.0;
  double reply_timeout_s = 30.0;
};

class ConnectionGuard {
 public:
  struct Entry;

  explicit ConnectionGuard(const ConnectionLimits& limits);
  ~ConnectionGuard();
  ConnectionGuard(const ConnectionGuard&) = delete;
  ConnectionGuard& operator=(const ConnectionGuard&) = delete;

  /// A connection from `client` (its address, no port) on socket `fd` at
  /// time `now` (s, monotonic). Over a cap, closes the oldest waiting
  /// connection of that client (or of all) or, when every other one is
  /// busy, this one. The entry lives until closed().
  Entry* opened(int fd, const std::string& client, double now);
  /// Its request is complete: it is no longer waiting.
  void busy(Entry* e);
  /// Its reply (not a stream) is queued: it is being sent from `now` on.
  void sending(Entry* e, double now);
  /// Its reply is done and it stays open for the next request.
  void waiting(Entry* e, double now);
  /// The server closed it (before it closes the socket).
  void closed(Entry* e);
  /// Closes every connection past its request or reply deadline; returns how many.
  int reap(double now);

  struct Counts {
    int open = 0;        ///< connections not yet closed by the server
    long evicted = 0;    ///< closed to make room for a new one
    long timed_out = 0;  ///< closed at the request deadline
    long refused = 0;    ///< new ones closed at once: every other one was busy
  };
  Counts counts() const;

 private:
  /// Shuts the socket down; false when it already was.
  bool close(Entry& e);
  /// The entry to close to make room (of `client` when not empty), other
  /// than `except`: the oldest waiting, else the oldest stuck sending.
  Entry* victim(const std::string& client, const Entry* except, double now) const;
  int liveCount(const std::string& client) const;

  ConnectionLimits limits_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;
  Counts counts_;
};

}  // namespace cp::ui
