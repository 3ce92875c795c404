// corridor_push_deadman: the dead-man switch's supervisor process (see
// robot_io/dead_man_switch.hpp). It reads its end of a socket pair until the
// parent disarms it (exit 0, nothing sent) or the socket closes without a
// disarm, the sign that the parent died however it died: then it POSTs zeros
// to the robot for --duration at --hz, each on a fresh connection, and exits
// (0 when at least one zero was delivered, 3 otherwise). While it waits it
// writes a heartbeat line every --heartbeat seconds, by which the parent
// knows it is still there (DeadManSwitch::check).
//
//   corridor_push_deadman --fd 3 --url http://HOST[:PORT] [--sid ID]
//                         [--duration 0.5] [--hz 20] [--request-timeout 0.1]
//                         [--heartbeat 0.05]
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "dead_man_protocol.hpp"
#include "robot_io/robotino_client.hpp"
#include "robot_io/robotino_url.hpp"

namespace {

using namespace cp::robot_io;

/// Closes every inherited descriptor but stdin/out/err and the watch fd, so
/// that no socket or file of the parent is kept open by us.
void closeInherited(int keep) {
  const unsigned k = static_cast<unsigned>(keep);
  const bool done = (k <= 3 || ::close_range(3, k - 1, 0) == 0) && ::close_range(k + 1, ~0U, 0) == 0;
  if (done) return;
  for (int fd = 3; fd < 4096; ++fd)  // close_range unavailable (kernel < 5.9)
    if (fd != keep) ::close(fd);
}

/// One heartbeat, never blocking: a parent that does not read (its buffer
/// full) loses a beat, and it is a parent that does not check either.
void sendBeat(int fd) {
  char line[64];
  const int n = std::snprintf(line, sizeof line, "%s%.6f\n", deadman::kBeat, cp::monotonicNow());
  const ssize_t sent = ::send(fd, line, static_cast<std::size_t>(n), MSG_DONTWAIT | MSG_NOSIGNAL);
  (void)sent;  // EAGAIN: skipped; EPIPE: the parent is gone, the read below sees it
}

/// Blocks until the parent disarms (true) or goes away (false), with a
/// heartbeat every `beat_period` seconds meanwhile.
bool waitForDisarmOrEof(int fd, double beat_period) {
  // A failed write means the parent is gone already: the read below sees it.
  const ssize_t told = ::write(fd, deadman::kReady, std::char_traits<char>::length(deadman::kReady));
  (void)told;
  std::string got;
  double next_beat = cp::monotonicNow();
  for (;;) {
    const double now = cp::monotonicNow();
    if (now >= next_beat) {
      sendBeat(fd);
      // From now, not from the missed slot: after a stall (SIGSTOP, no CPU)
      // one beat says "here again", not a burst of stale ones.
      next_beat = now + beat_period;
    }
    pollfd p{fd, POLLIN, 0};
    const int wait_ms = static_cast<int>(std::ceil((next_beat - cp::monotonicNow()) * 1e3));
    const int r = ::poll(&p, 1, std::max(0, wait_ms));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) continue;  // time for the next beat
    char buf[64];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return got.find(deadman::kDisarm) != std::string::npos;
    got.append(buf, static_cast<std::size_t>(n));
    if (got.size() > 4096) got.erase(0, got.size() - 64);  // only the tail matters
  }
}

int sendZeros(RobotinoClient& client, double duration, double hz, const std::string& url) {
  const double start = cp::monotonicNow();
  const double period = 1.0 / hz;
  int sent = 0, delivered = 0;
  std::string last_error;
  for (double next = start; cp::monotonicNow() - start < duration; next += period) {
    std::string error;
    ++sent;
    if (client.postOmnidrive(cp::Twist2{}, error))
      ++delivered;
    else
      last_error = error;
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(next + period))));
  }
  std::fprintf(stderr,
               "corridor_push_deadman: the parent exited without disarming; zeros to %s: %d of %d "
               "delivered%s%s\n",
               url.c_str(), delivered, sent, last_error.empty() ? "" : "; last error: ",
               last_error.c_str());
  return delivered > 0 ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  // Our own process group already keeps a terminal's Ctrl-C away; a hang-up
  // of the terminal must not stop us either, and a dead robot connection must
  // not kill us with SIGPIPE.
  ::signal(SIGHUP, SIG_IGN);
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGPIPE, SIG_IGN);

  CLI::App app{"dead-man switch supervisor: zeros to the robot when the parent dies"};
  int fd = -1;
  std::string url_text, sid = "corridor_push";
  double duration = 0.5, hz = 20.0, request_timeout = 0.1, heartbeat = 0.05;
  app.add_option("--fd", fd, "the socket the parent holds the other end of")->required();
  app.add_option("--url", url_text, "robot base URL")->required();
  app.add_option("--sid", sid, "Robotino client id");
  app.add_option("--duration", duration, "s of zeros after the parent is gone")
      ->check(CLI::Range(0.001, 10.0));
  app.add_option("--hz", hz, "rate of the zeros")->check(CLI::Range(0.1, 200.0));
  app.add_option("--request-timeout", request_timeout, "s per zero POST")
      ->check(CLI::Range(0.001, 5.0));
  app.add_option("--heartbeat", heartbeat, "s between heartbeats to the parent")
      ->check(CLI::Range(0.005, 1.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : cp::kExitBadInput;
  }
  try {
    closeInherited(fd);
    ClientParams cp;
    cp.connect_timeout = request_timeout;
    cp.read_timeout = request_timeout;
    cp.write_timeout = request_timeout;
    cp.request_timeout = request_timeout;
    cp.keep_alive = false;  // a fresh connection per zero
    cp.sid = sid;
    // Built before waiting: when the parent dies, the first zero goes out at once.
    RobotinoClient client(parseRobotinoUrl(url_text), cp);
    if (waitForDisarmOrEof(fd, heartbeat)) return cp::kExitOk;
    return sendZeros(client, duration, hz, url_text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "corridor_push_deadman: %s\n", e.what());
    return cp::kExitBadInput;
  }
}
