#pragma once
// A room served by sim::serveRoom (the loop behind `corridor_push
// sim-server`) in a thread of the test, on a free loopback port learnt
// through on_serving; bounded waits (generous: a loaded 2-core machine may be
// slow to start a server).
#include <atomic>
#include <chrono>
#include <future>
#include <string>

#include "sim/room_server.hpp"
#include "sim/served_room.hpp"

namespace cp::test {

class ServedInThread {
 public:
  explicit ServedInThread(sim::ServedRoom& room, sim::RoomServerParams params = {}) {
    params.host = "127.0.0.1";
    params.port = 0;
    params.on_serving = [this](const std::string& url) { url_promise_.set_value(url); };
    done_ = std::async(std::launch::async, [&room, params, this] {
      sim::serveRoom(room, params, [this] { return stop_.load(); });
    });
  }
  ~ServedInThread() {
    stop_ = true;
    if (done_.valid()) done_.wait();
  }
  ServedInThread(const ServedInThread&) = delete;
  ServedInThread& operator=(const ServedInThread&) = delete;

  /// The URL, or "" when it did not serve within 30 s (call once).
  std::string url() {
    auto f = url_promise_.get_future();
    return f.wait_for(std::chrono::seconds(30)) == std::future_status::ready ? f.get() : std::string();
  }
  /// The port, or 0 when it did not serve within 30 s (call once, instead of url()).
  int port() {
    const std::string u = url();
    return u.empty() ? 0 : portOf(u);
  }
  void requestStop() { stop_ = true; }
  /// True when serveRoom returned within `seconds`.
  bool endsWithin(double seconds) {
    return done_.wait_for(std::chrono::duration<double>(seconds)) == std::future_status::ready;
  }

  static int portOf(const std::string& url) { return std::stoi(url.substr(url.rfind(':') + 1)); }

 private:
  std::atomic<bool> stop_{false};
  std::promise<std::string> url_promise_;
  std::future<void> done_;
};

}  // namespace cp::test
