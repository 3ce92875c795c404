#pragma once
// Polls a room console's /api/state until the run has ended, keeping the
// last robot link the page showed: what the console tests of the room (the
// simulated robot and the live one over sim-server) check.
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
// After Eigen-free headers only: httplib pulls in <resolv.h>.
#include <httplib.h>

namespace cp::test {

struct RoomLinkWatch {
  nlohmann::json link;  ///< the last non-null link seen while a push ran
  int states_with_link = 0;
  bool ended = false;  ///< false: the run did not end within the bound
};

/// Bounded: at most 6000 polls 50 ms apart (5 min), for one push of well under 100 s.
inline RoomLinkWatch watchRoomLink(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5, 0);
  c.set_read_timeout(10, 0);
  RoomLinkWatch w;
  for (int i = 0; i < 6000 && !w.ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto state = c.Get("/api/state");
    if (!state || state->status != 200) continue;
    const nlohmann::json s = nlohmann::json::parse(state->body);
    if (s.contains("link") && !s["link"].is_null()) {
      w.link = s["link"];
      ++w.states_with_link;
    }
    w.ended = s.value("ended", false);
  }
  return w;
}

}  // namespace cp::test
