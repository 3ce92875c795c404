#pragma once
// A tiny hostile Robotino for the reliability tests: a cpp-httplib server on
// 127.0.0.1 (any free port) that records POST /data/omnidrive like the robot
// does (applied on receipt) and, on demand, answers like a broken robot:
//   TrickleAll            every reply trickled one byte per 50 ms, forever
//                         (slowloris: each read is quick, the reply never ends)
//   TrickleOldConnections the same, but only on connections opened before the
//                         switch: the current connection is stuck, a fresh one works
//   EndlessBody           every reply an endless chunked body, as fast as possible
//   HugeLength            every reply announces a 1 TB Content-Length and streams it
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/clock.hpp"
#include "core/geometry.hpp"
#include "httplib_for_tests.hpp"

namespace cp::test {

class HostileServer {
 public:
  enum class Mode { Normal, TrickleAll, TrickleOldConnections, EndlessBody, HugeLength };

  struct Command {
    cp::Twist2 twist;
    double stamp = 0.0;    ///< monotonic receipt time
    int remote_port = -1;  ///< identifies the connection
  };

  HostileServer() {
    server_.new_task_queue = [] { return new httplib::ThreadPool(64); };
    server_.set_keep_alive_max_count(1000000);
    server_.set_keep_alive_timeout(2);
    server_.Post("/data/omnidrive", [this](const httplib::Request& q, httplib::Response& r) {
      record(q);
      answer(q, r, "{}");
    });
    server_.Get("/data/odometry", [this](const httplib::Request& q, httplib::Response& r) {
      answer(q, r, "[0,0,0,0,0,0,1]");
    });
    server_.Get("/data/bumper", [this](const httplib::Request& q, httplib::Response& r) {
      answer(q, r, "{\"value\": false}");
    });
    server_.Get("/data/distancesensorarray",
                [this](const httplib::Request& q, httplib::Response& r) {
                  answer(q, r, "[0.3,0.3,0.3,0.3,0.3,0.3,0.3,0.3,0.3]");
                });
    server_.Get("/data/powermanagement", [this](const httplib::Request& q, httplib::Response& r) {
      answer(q, r, "{\"voltage\": 24, \"current\": 1, \"batteryLow\": false}");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    listener_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  ~HostileServer() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    server_.stop();
    listener_.join();
  }

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }

  /// Switching to TrickleOldConnections marks every connection seen so far as stuck.
  void setMode(Mode m) {
    std::lock_guard lock(mutex_);
    mode_ = m;
    stuck_ports_ = seen_ports_;
  }

  std::vector<Command> commands() const {
    std::lock_guard lock(mutex_);
    return commands_;
  }
  std::optional<Command> lastCommand() const {
    std::lock_guard lock(mutex_);
    if (commands_.empty()) return std::nullopt;
    return commands_.back();
  }
  std::set<int> stuckPorts() const {
    std::lock_guard lock(mutex_);
    return stuck_ports_;
  }
  /// Requests whose reply was trickled or endless (started, never completed normally).
  long hostileReplies() const { return hostile_replies_; }

 private:
  void record(const httplib::Request& q) {
    const auto j = nlohmann::json::parse(q.body, nullptr, false);
    Command c;
    if (j.is_array() && j.size() == 3)
      c.twist = {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
    c.stamp = cp::monotonicNow();
    c.remote_port = q.remote_port;
    std::lock_guard lock(mutex_);
    commands_.push_back(c);
  }

  void answer(const httplib::Request& q, httplib::Response& r, const char* body) {
    Mode mode;
    {
      std::lock_guard lock(mutex_);
      if (mode_ != Mode::TrickleOldConnections) seen_ports_.insert(q.remote_port);
      mode = mode_;
      if (mode == Mode::TrickleOldConnections && !stuck_ports_.count(q.remote_port))
        mode = Mode::Normal;
    }
    switch (mode) {
      case Mode::Normal: r.set_content(body, "application/json"); return;
      case Mode::TrickleAll:
      case Mode::TrickleOldConnections:
        ++hostile_replies_;
        r.set_chunked_content_provider("application/json", [this](size_t, httplib::DataSink& sink) {
          std::unique_lock lock(mutex_);
          wake_.wait_for(lock, std::chrono::milliseconds(50), [&] { return stopping_; });
          if (stopping_) return false;
          lock.unlock();
          return sink.write(" ", 1);
        });
        return;
      case Mode::EndlessBody:
        ++hostile_replies_;
        r.set_chunked_content_provider("application/json", [this](size_t, httplib::DataSink& sink) {
          if (stopping_flag()) return false;
          static const std::string chunk(64 * 1024, '0');
          return sink.write(chunk.data(), chunk.size());
        });
        return;
      case Mode::HugeLength:
        ++hostile_replies_;
        r.set_content_provider(
            static_cast<size_t>(1) << 40, "application/json",
            [this](size_t, size_t, httplib::DataSink& sink) {
              if (stopping_flag()) return false;
              static const std::string chunk(64 * 1024, '0');
              return sink.write(chunk.data(), chunk.size());
            });
        return;
    }
  }

  bool stopping_flag() {
    std::lock_guard lock(mutex_);
    return stopping_;
  }

  httplib::Server server_;
  std::thread listener_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  Mode mode_ = Mode::Normal;
  std::set<int> seen_ports_, stuck_ports_;
  std::vector<Command> commands_;
  std::atomic<long> hostile_replies_{0};
};

/// False under AddressSanitizer, which keeps freed memory in quarantine (up
/// to 256 MB) beside its shadow memory: there the resident size says nothing
/// about the client's own bounds (measured 148-209 MB where a plain build
/// has 14 MB), so memory bounds are asserted in the plain build only.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kResidentSizeMeaningful = false;
#else
inline constexpr bool kResidentSizeMeaningful = true;
#endif

/// Resident memory of this process (VmRSS in /proc/self/status), bytes.
inline long residentBytes() {
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmRSS: %ld kB", &kb) == 1) break;
  std::fclose(f);
  return kb * 1024;
}

}  // namespace cp::test
