// The console against clients that do not play by the rules, over raw
// loopback sockets: a hundred clients trickling bodies or headers must not
// keep the operator's Stop waiting; a POST without Content-Length is a POST
// with an empty body; foreign Origins and Hosts change nothing; a Start after
// a Stop starts nothing; refused 50 MB bodies leave no memory behind.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "raw_http.hpp"
#include "loopback_console.hpp"
#include "ui/console_server.hpp"

using cp::test::RawConnection;
using cp::test::Tricklers;
using cp::test::bodyOf;
using cp::test::roundTrip;
using cp::test::postRequest;
using cp::test::statusOf;
using cp::ui::ConsoleOptions;
using cp::ui::ConsoleServer;

namespace {

std::string hostHeader(int port) { return "Host: 127.0.0.1:" + std::to_string(port) + "\r\n"; }

/// Keeps `tricklers` stepping (one byte per connection every 100 ms) on a thread of its own.
class TrickleThread {
 public:
  explicit TrickleThread(Tricklers& t) : thread_([this, &t] {
      while (!done_) {
        t.step();
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }) {}
  ~TrickleThread() {
    done_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> done_{false};
  std::thread thread_;
};

/// The operator's POST /api/stop with the tricklers at work: the reply
/// (bounded wait) and how long it took.
struct StopResult {
  std::string reply;
  double seconds = 0.0;
};

StopResult operatorStop(int port, const std::string& extra = "") {
  const auto t0 = std::chrono::steady_clock::now();
  StopResult r;
  // Generous: an answer takes milliseconds; a starved server never answers.
  r.reply = roundTrip(port, postRequest(port, "/api/stop", "{}", "application/json", extra), 10.0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

TEST(HostileClients, StopGetsThroughWhileAHundredClientsTrickleBodies) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> stops{0};
  s.onGoal([](double, double) { return std::optional<std::string>(); });
  s.onStop([&] { ++stops; });
  s.start();
  // Each announces a 1000-byte goal and sends it a byte every 100 ms.
  Tricklers t(s.port(), 100,
              "POST /api/goal HTTP/1.1\r\n" + hostHeader(s.port()) +
                  "Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n",
              " ");
  {
    TrickleThread run(t);
    for (int i = 0; i < 100 && t.opened() < 100; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::seconds(1));  // every one of them is mid-body now
    const StopResult r = operatorStop(s.port());
    std::printf("[measured] stop with 100 body tricklers: HTTP %d after %.1f ms (%ld connections opened, %ld closed "
                "by the server)\n",
                statusOf(r.reply), r.seconds * 1e3, t.opened(), t.closedByServer());
    EXPECT_EQ(statusOf(r.reply), 200) << r.reply;
  }
  EXPECT_EQ(stops, 1);
}

TEST(HostileClients, StopGetsThroughWhileAHundredUnauthenticatedClientsTrickleHeaders) {
  ConsoleServer s(cp::test::loopbackConsole("op-token"));
  std::atomic<int> stops{0};
  s.onStop([&] { ++stops; });
  s.start();
  // Each sends a request line and then an endless header, a byte every 100 ms.
  Tricklers t(s.port(), 100, "GET /api/state HTTP/1.1\r\n" + hostHeader(s.port()) + "X-Slow: ", "a");
  {
    TrickleThread run(t);
    for (int i = 0; i < 100 && t.opened() < 100; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const StopResult r = operatorStop(s.port(), "Authorization: Bearer op-token\r\n");
    std::printf("[measured] stop with 100 header tricklers: HTTP %d after %.1f ms (%ld connections opened, %ld "
                "closed by the server)\n",
                statusOf(r.reply), r.seconds * 1e3, t.opened(), t.closedByServer());
    EXPECT_EQ(statusOf(r.reply), 200) << r.reply;
  }
  EXPECT_EQ(stops, 1);
}

TEST(HostileClients, PostWithoutContentLengthOrTransferEncodingIsAnEmptyBody) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> stops{0}, starts{0};
  s.onStart([&] { ++starts; });
  s.onStop([&] { ++stops; });
  s.onGoal([](double, double) { return std::optional<std::string>(); });
  s.start();
  const int port = s.port();
  // What `curl -X POST http://127.0.0.1:PORT/api/start -H 'Content-Type: application/json'` sends.
  const std::string start = roundTrip(port, "POST /api/start HTTP/1.1\r\n" + hostHeader(port) +
                                               "Content-Type: application/json\r\n\r\n");
  EXPECT_EQ(statusOf(start), 200) << start;
  EXPECT_EQ(starts, 1);
  const std::string goal = roundTrip(port, "POST /api/goal HTTP/1.1\r\n" + hostHeader(port) +
                                              "Content-Type: application/json\r\n\r\n");
  EXPECT_EQ(statusOf(goal), 400) << goal;
  EXPECT_NE(bodyOf(goal).find("goal: body is not JSON"), std::string::npos) << goal;
  // What `curl -X POST http://127.0.0.1:PORT/api/stop` sends.
  const std::string stop = roundTrip(port, "POST /api/stop HTTP/1.1\r\n" + hostHeader(port) + "\r\n");
  EXPECT_EQ(statusOf(stop), 200) << stop;
  EXPECT_NE(bodyOf(stop).find("\"stopped\":true"), std::string::npos) << stop;
  EXPECT_EQ(stops, 1);
}

TEST(CrossOrigin, ForeignOriginCannotStartSetAGoalOrStop) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> stops{0}, starts{0}, goals{0};
  s.onStart([&] { ++starts; });
  s.onStop([&] { ++stops; });
  s.onGoal([&](double, double) {
    ++goals;
    return std::optional<std::string>();
  });
  s.start();
  const int port = s.port();
  for (const char* origin : {"http://evil.example", "null", "http://127.0.0.1:1", "https://127.0.0.1"}) {
    const std::string o = std::string("Origin: ") + origin + "\r\n";
    for (const auto& [path, body] : {std::pair{"/api/start", "{}"}, std::pair{"/api/goal", R"({"x": 1, "y": 2})"},
                                     std::pair{"/api/stop", "{}"}}) {
      const std::string r = roundTrip(port, postRequest(port, path, body, "text/plain", o));
      EXPECT_EQ(statusOf(r), 403) << origin << " " << path << "\n" << r;
      const std::string j = roundTrip(port, postRequest(port, path, body, "application/json", o));
      EXPECT_EQ(statusOf(j), 403) << origin << " " << path << "\n" << j;
    }
  }
  EXPECT_EQ(starts, 0);
  EXPECT_EQ(goals, 0);
  EXPECT_EQ(stops, 0);
  const std::string state = roundTrip(port, "GET /api/state HTTP/1.1\r\n" + hostHeader(port) + "\r\n");
  EXPECT_NE(bodyOf(state).find("\"started\":false"), std::string::npos) << state;
  EXPECT_NE(bodyOf(state).find("\"stopped\":false"), std::string::npos) << state;
  // The console's own page (same origin) is served.
  const std::string own = "Origin: http://127.0.0.1:" + std::to_string(port) + "\r\n";
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/goal", R"({"x": 1, "y": 2})", "application/json", own))),
            200);
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/start", "{}", "application/json", own))), 200);
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/stop", "{}", "application/json", own))), 200);
  EXPECT_EQ(starts, 1);
  EXPECT_EQ(goals, 1);
  EXPECT_EQ(stops, 1);
}

TEST(CrossOrigin, RequestForAnotherHostIsRefusedAsDnsRebinding) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> starts{0};
  s.onStart([&] { ++starts; });
  s.start();
  const int port = s.port();
  const std::string p = std::to_string(port);
  // Host values only (a header of requests sent to this loopback server): an
  // IP literal from the documentation range (RFC 5737) stands for a foreign one.
  for (const std::string& host : std::vector<std::string>{"evil.example:" + p, "evil.example", "127.0.0.1:1", "192.0.2.1:" + p}) {
    const std::string get = roundTrip(port, "GET /api/state HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
    EXPECT_EQ(statusOf(get), 403) << host << "\n" << get;
    const std::string page = roundTrip(port, "GET / HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
    EXPECT_EQ(statusOf(page), 403) << host << "\n" << page;
    const std::string post = roundTrip(port, "POST /api/start HTTP/1.1\r\nHost: " + host +
                                                "\r\nContent-Type: application/json\r\nContent-Length: 2\r\n\r\n{}");
    EXPECT_EQ(statusOf(post), 403) << host << "\n" << post;
  }
  EXPECT_EQ(starts, 0);
  // The loopback names of the address it serves are its own.
  for (const std::string& host : std::vector<std::string>{"127.0.0.1:" + p, "localhost:" + p}) {
    const std::string get = roundTrip(port, "GET /api/state HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
    EXPECT_EQ(statusOf(get), 200) << host << "\n" << get;
  }
}

TEST(CrossOrigin, StateChangeNeedsJsonContentTypeOrTheToken) {
  {
    ConsoleServer s(cp::test::loopbackConsole());
    std::atomic<int> starts{0};
    s.onStart([&] { ++starts; });
    s.start();
    const int port = s.port();
    // A form or a text/plain fetch is a "simple" request: a browser sends it
    // cross-site without asking. JSON needs the console's consent (CORS).
    for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x", ""}) {
      const std::string r = roundTrip(port, postRequest(port, "/api/start", "{}", type));
      EXPECT_EQ(statusOf(r), 415) << type << "\n" << r;
    }
    EXPECT_EQ(starts, 0);
    EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/start", "{}", "application/json; charset=utf-8"))), 200);
    EXPECT_EQ(starts, 1);
  }
  {
    ConsoleServer s(cp::test::loopbackConsole("tok-1"));
    std::atomic<int> starts{0};
    s.onStart([&] { ++starts; });
    s.start();
    const int port = s.port();
    const std::string r =
        roundTrip(port, postRequest(port, "/api/start", "{}", "text/plain", "Authorization: Bearer tok-1\r\n"));
    EXPECT_EQ(statusOf(r), 200) << r;
    EXPECT_EQ(starts, 1);
  }
}

TEST(StartAfterStop, IsRefusedWith409AndStartsNothing) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> starts{0}, stops{0};
  s.onStart([&] { ++starts; });
  s.onStop([&] { ++stops; });
  s.start();
  const int port = s.port();
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/stop", "{}"))), 200);
  const std::string r = roundTrip(port, postRequest(port, "/api/start", "{}"));
  EXPECT_EQ(statusOf(r), 409) << r;
  EXPECT_NE(bodyOf(r).find("Stop"), std::string::npos) << r;
  EXPECT_EQ(starts, 0);
  EXPECT_EQ(stops, 1);
  const std::string state = roundTrip(port, "GET /api/state HTTP/1.1\r\n" + hostHeader(port) + "\r\n");
  EXPECT_NE(bodyOf(state).find("\"started\":false"), std::string::npos) << state;
}

TEST(RefusedBodies, HundredRefused50MBPostsLeaveMemoryWhereItWas) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.onGoal([](double, double) { return std::optional<std::string>(); });
  s.start();
  const int port = s.port();
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/goal", R"({"x": 1, "y": 2})"))), 200);
  const long before_kb = cp::test::residentKb();
  const std::size_t length = 50u << 20;
  const std::string chunk(1u << 20, ' ');
  int refused = 0;
  std::size_t most_sent = 0;
  for (int i = 0; i < 100; ++i) {
    RawConnection c(port);
    ASSERT_GE(c.fd(), 0);
    ASSERT_TRUE(c.send("POST /api/goal HTTP/1.1\r\n" + hostHeader(port) +
                       "Content-Type: application/json\r\nContent-Length: " + std::to_string(length) + "\r\n\r\n"));
    // Send the body while the server takes it; stop at its answer or when it hangs up.
    std::size_t sent = 0;
    std::string reply;
    while (sent < length) {
      pollfd p{c.fd(), POLLIN | POLLOUT, 0};
      if (poll(&p, 1, 10000) <= 0) break;
      if (p.revents & (POLLIN | POLLERR | POLLHUP)) break;
      const ssize_t n = ::send(c.fd(), chunk.data(), std::min(chunk.size(), length - sent), MSG_NOSIGNAL);
      if (n <= 0) break;
      sent += static_cast<std::size_t>(n);
    }
    reply = c.readReply(10.0);
    most_sent = std::max(most_sent, sent);
    if (statusOf(reply) == 413 || (statusOf(reply) == 0 && sent < length)) ++refused;
  }
  const long after_kb = cp::test::residentKb();
  std::printf("[measured] 100 refused 50 MB POSTs: RSS %ld -> %ld kB, at most %zu bytes of a body sent\n", before_kb,
              after_kb, most_sent);
  EXPECT_EQ(refused, 100);
  EXPECT_LT(after_kb - before_kb, 50L * 1024);
  // The console still works.
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/goal", R"({"x": 1, "y": 2})"))), 200);
}
