// The console's limits, one at a time, over raw loopback sockets: the
// connection caps close the oldest waiting connection for a new one (never
// a busy one), a request not completed in time is closed, an oversized head
// is 431, an oversized body 413 before it is sent, and an app callback that
// blocks holds up no other request.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/errors.hpp"
#include "raw_http.hpp"
#include "loopback_console.hpp"
#include "ui/console_server.hpp"

using cp::test::RawConnection;
using cp::test::bodyOf;
using cp::test::postRequest;
using cp::test::roundTrip;
using cp::test::statusOf;
using cp::ui::ConsoleOptions;
using cp::ui::ConsoleServer;

namespace {

std::string getState(int port) {
  return "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n\r\n";
}

/// A gate app callbacks wait at until the test opens it (bounded: 30 s).
class Gate {
 public:
  void wait() {
    std::unique_lock lock(mutex_);
    ++waiting_;
    cv_.notify_all();
    cv_.wait_for(lock, std::chrono::seconds(30), [this] { return open_; });
    --waiting_;
  }
  void open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    cv_.notify_all();
  }
  /// Waits until `n` callbacks are at the gate (bounded: 10 s).
  bool reached(int n) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, std::chrono::seconds(10), [&] { return waiting_ >= n; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool open_ = false;
  int waiting_ = 0;
};

}  // namespace

TEST(ConsoleLimits, AtTheCapTheOldestWaitingConnectionMakesRoomForANewRequest) {
  auto o = cp::test::loopbackConsole();
  o.max_connections = 8;
  o.request_timeout = 60.0;  // no connection here is closed for its age
  ConsoleServer s(o);
  s.start();
  // Eight connections that never send a request fill the cap.
  std::vector<std::unique_ptr<RawConnection>> idle;
  for (int i = 0; i < 8; ++i) {
    idle.push_back(std::make_unique<RawConnection>(s.port()));
    ASSERT_GE(idle.back()->fd(), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // in order: idle[0] is the oldest
  }
  const std::string reply = roundTrip(s.port(), getState(s.port()));
  EXPECT_EQ(statusOf(reply), 200) << reply;
  EXPECT_TRUE(idle[0]->closedWithin(5.0)) << "the oldest waiting connection was kept";
  EXPECT_FALSE(idle[7]->closedWithin(0.2)) << "the newest waiting connection was closed as well";
}

TEST(ConsoleLimits, OneClientsCapLeavesTheOthersAlone) {
  auto o = cp::test::loopbackConsole();
  o.max_connections_per_client = 4;
  ConsoleServer s(o);
  s.start();
  std::vector<std::unique_ptr<RawConnection>> idle;
  for (int i = 0; i < 4; ++i) {
    idle.push_back(std::make_unique<RawConnection>(s.port()));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(statusOf(roundTrip(s.port(), getState(s.port()))), 200);
  EXPECT_TRUE(idle[0]->closedWithin(5.0));
}

TEST(ConsoleLimits, BusyConnectionsAreNeverClosedToMakeRoom) {
  auto o = cp::test::loopbackConsole();
  o.max_connections = 2;
  ConsoleServer s(o);
  Gate gate;
  s.onGoal([&](double, double) {
    gate.wait();
    return std::optional<std::string>();
  });
  s.onStop([&] { gate.wait(); });
  s.start();
  const int port = s.port();
  // A goal and a stop the app holds (each on its own worker): both
  // connections are busy, their requests are in.
  RawConnection a(port), b(port);
  ASSERT_TRUE(a.send(postRequest(port, "/api/goal", R"({"x": 1, "y": 1})")));
  ASSERT_TRUE(b.send(postRequest(port, "/api/stop", "{}")));
  ASSERT_TRUE(gate.reached(2));
  // The third connection is the one closed: nothing else is waiting.
  RawConnection c(port);
  EXPECT_TRUE(c.closedWithin(5.0));
  gate.open();
  EXPECT_EQ(statusOf(a.readReply(10.0)), 200);
  EXPECT_EQ(statusOf(b.readReply(10.0)), 200);
}

TEST(ConsoleLimits, ARequestNotCompletedInTimeIsClosed) {
  auto o = cp::test::loopbackConsole();
  o.request_timeout = 0.5;
  ConsoleServer s(o);
  s.start();
  RawConnection partial(s.port());
  ASSERT_TRUE(partial.send("GET /api/state HTTP/1.1\r\nHost: 127.0.0.1:"));
  EXPECT_TRUE(partial.closedWithin(10.0)) << "a half-sent request kept its connection";
  // A kept-alive connection waits for its next request under the same deadline.
  RawConnection kept(s.port());
  ASSERT_TRUE(kept.send(getState(s.port())));
  EXPECT_EQ(statusOf(kept.readReply(10.0)), 200);
  EXPECT_TRUE(kept.closedWithin(10.0));
}

TEST(ConsoleLimits, OversizedHeadIs431AndOversizedBodyIs413BeforeItIsSent) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> goals{0};
  s.onGoal([&](double, double) {
    ++goals;
    return std::optional<std::string>();
  });
  s.start();
  const int port = s.port();
  const std::string big_header = "X-Big: " + std::string(40000, 'a') + "\r\n";
  const std::string head = roundTrip(port, "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                                               "\r\n" + big_header + "\r\n");
  EXPECT_EQ(statusOf(head), 431) << head.substr(0, 200);
  // Only the head is sent: the answer comes without the body.
  RawConnection c(port);
  ASSERT_TRUE(c.send("POST /api/goal HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                     "\r\nContent-Type: application/json\r\nContent-Length: 65537\r\n\r\n"));
  const std::string reply = c.readReply(10.0);
  EXPECT_EQ(statusOf(reply), 413) << reply;
  EXPECT_NE(bodyOf(reply).find("at most 65536"), std::string::npos) << reply;
  // A chunked body past the bound ends the connection; nothing reaches the app.
  RawConnection chunked(port);
  ASSERT_TRUE(chunked.send("POST /api/goal HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                           "\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"));
  const std::string piece = std::string("8000\r\n") + std::string(0x8000, ' ') + "\r\n";
  for (int i = 0; i < 4 && chunked.send(piece); ++i) {
  }
  EXPECT_TRUE(chunked.closedWithin(10.0));
  EXPECT_EQ(goals, 0);
}

TEST(ConsoleLimits, AGoalTheAppIsSlowToCheckHoldsUpNeitherStateNorStop) {
  ConsoleServer s(cp::test::loopbackConsole());
  Gate gate;
  std::atomic<int> stops{0};
  s.onGoal([&](double, double) {
    gate.wait();  // a planner run that takes its time
    return std::optional<std::string>();
  });
  s.onStop([&] { ++stops; });
  s.start();
  const int port = s.port();
  RawConnection goal(port);
  ASSERT_TRUE(goal.send(postRequest(port, "/api/goal", R"({"x": 1, "y": 1})")));
  ASSERT_TRUE(gate.reached(1));
  EXPECT_EQ(statusOf(roundTrip(port, getState(port))), 200);
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/stop", "{}"))), 200);
  EXPECT_EQ(stops, 1);
  gate.open();
  EXPECT_EQ(statusOf(goal.readReply(10.0)), 200);
}

TEST(ConsoleLimits, AStopCallbackThatBlocksHoldsUpNoOtherRequest) {
  ConsoleServer s(cp::test::loopbackConsole());
  Gate gate;
  std::atomic<bool> stop_returned{false};
  s.onStop([&] {
    gate.wait();  // e.g. a robot link that takes its time
    stop_returned = true;
  });
  s.start();
  const int port = s.port();
  EXPECT_FALSE(s.stopRequested());
  RawConnection stop(port);
  ASSERT_TRUE(stop.send(postRequest(port, "/api/stop", "{}")));
  ASSERT_TRUE(gate.reached(1));
  // The flag is up before the app's callback has returned ...
  EXPECT_TRUE(s.stopRequested());
  // ... and the console goes on answering.
  const std::string state = roundTrip(port, getState(port));
  EXPECT_EQ(statusOf(state), 200);
  EXPECT_NE(bodyOf(state).find("\"stopped\":true"), std::string::npos) << state;
  EXPECT_FALSE(stop_returned);
  gate.open();
  // The reply says the app has stopped: it comes after the callback returned.
  EXPECT_EQ(statusOf(stop.readReply(10.0)), 200);
  EXPECT_TRUE(stop_returned);
}

TEST(ConsoleLimits, LoopbackNamesOfTheServedAddressAreItsOwn) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  const int port = s.port();
  const std::string p = std::to_string(port);
  for (const std::string& host : std::vector<std::string>{"127.0.0.1:" + p, "localhost:" + p, "LOCALHOST:" + p,
                                                          "[::1]:" + p, "localhost.:" + p}) {
    const std::string r = roundTrip(port, "GET /api/state HTTP/1.1\r\nHost: " + host + "\r\n\r\n");
    EXPECT_EQ(statusOf(r), 200) << host;
  }
  for (const std::string& host :
       std::vector<std::string>{"", "127.0.0.1", "127.0.0.1:" + p + "0", "127.0.0.2:" + p, "::1:" + p}) {
    const std::string line = host.empty() ? "" : "Host: " + host + "\r\n";
    const std::string r = roundTrip(port, "GET /api/state HTTP/1.1\r\n" + line + "\r\n");
    EXPECT_EQ(statusOf(r), 403) << "'" << host << "'";
  }
}

TEST(ConsoleLimits, ARequestWithoutTheTokenIsAnsweredAndItsConnectionClosed) {
  auto o = cp::test::loopbackConsole();
  o.token = "t0k";
  ConsoleServer s(o);
  s.start();
  RawConnection c(s.port());
  ASSERT_TRUE(c.send(getState(s.port())));
  EXPECT_EQ(statusOf(c.readReply(10.0)), 401);
  EXPECT_TRUE(c.closedWithin(5.0)) << "an unauthenticated connection was kept open";
}

TEST(ConsoleLimits, AnIpv6LoopbackConsoleAnswersItsOwnAddress) {
  auto o = cp::test::loopbackConsole();
  o.host = "::1";
  ConsoleServer s(o);
  try {
    s.start();
  } catch (const cp::RuntimeFault& e) {
    GTEST_SKIP() << "no IPv6 loopback here: " << e.what();
  }
  EXPECT_EQ(s.url(), "http://[::1]:" + std::to_string(s.port()) + "/");
}

TEST(ConsoleLimits, WhileAGoalIsCheckedAnotherIsRefusedNotQueued) {
  ConsoleServer s(cp::test::loopbackConsole());
  Gate gate;
  std::atomic<int> goals{0};
  s.onGoal([&](double, double) {
    ++goals;
    gate.wait();
    return std::optional<std::string>();
  });
  s.start();
  const int port = s.port();
  RawConnection first(port);
  ASSERT_TRUE(first.send(postRequest(port, "/api/goal", R"({"x": 1, "y": 1})")));
  ASSERT_TRUE(gate.reached(1));
  // Waiting requests are never closed to make room: queued goals could fill the caps.
  for (int i = 0; i < 20; ++i) {
    const std::string r = roundTrip(port, postRequest(port, "/api/goal", R"({"x": 2, "y": 2})"));
    EXPECT_EQ(statusOf(r), 409) << r;
  }
  gate.open();
  EXPECT_EQ(statusOf(first.readReply(10.0)), 200);
  EXPECT_EQ(goals, 1);
  EXPECT_EQ(statusOf(roundTrip(port, postRequest(port, "/api/goal", R"({"x": 3, "y": 3})"))), 200);
  EXPECT_EQ(goals, 2);
}

namespace {

/// A console whose map is a PNG of about 9 MB (noise does not compress):
/// a reply that a client which does not read cannot take, as the sockets
/// buffer a few MB at most.
void bigMap(ConsoleServer& s) {
  cp::ui::SceneInfo scene;
  scene.map = cv::Mat(3000, 3000, CV_8UC1);
  cv::randu(scene.map, 0, 256);
  scene.map_resolution = 0.01;
  s.setScene(scene);
}

std::string getMap(int port) {
  return "GET /api/map.png HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n\r\n";
}

}  // namespace

TEST(ConsoleLimits, AReplyTheClientDoesNotTakeIsClosedAtItsDeadline) {
  auto o = cp::test::loopbackConsole();
  o.reply_timeout = 1.0;
  ConsoleServer s(o);
  bigMap(s);
  s.start();
  RawConnection slow(s.port(), 4096);
  ASSERT_TRUE(slow.send(getMap(s.port())));
  // The client reads the head, nothing for 3 s, then finds the connection closed early.
  std::string all = slow.read(30.0, [](const std::string& x) { return x.find("\r\n\r\n") != std::string::npos; });
  std::this_thread::sleep_for(std::chrono::seconds(3));
  all += slow.read(20.0, [](const std::string&) { return false; });
  const auto cl = all.find("Content-Length: ");
  ASSERT_NE(cl, std::string::npos) << all.substr(0, 200);
  const std::size_t length = std::stoul(all.substr(cl + 16));
  EXPECT_LT(all.size() - all.find("\r\n\r\n") - 4, length) << "the whole reply arrived: it was not stuck";
}

TEST(ConsoleLimits, AtTheCapAStuckReplyMakesRoomWhenNothingWaits) {
  auto o = cp::test::loopbackConsole();
  o.max_connections = 1;
  o.reply_timeout = 600.0;
  ConsoleServer s(o);
  bigMap(s);
  s.start();
  RawConnection slow(s.port(), 4096);
  ASSERT_TRUE(slow.send(getMap(s.port())));
  // The PNG is encoded first: wait for its head, then let it be stuck for over a second.
  const std::string head = slow.read(30.0, [](const std::string& x) { return x.find("\r\n\r\n") != std::string::npos; });
  ASSERT_EQ(statusOf(head), 200) << head.substr(0, 200);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const std::string reply = roundTrip(s.port(), getState(s.port()));
  EXPECT_EQ(statusOf(reply), 200) << reply;
  EXPECT_TRUE(slow.closedWithin(20.0));
}

TEST(ConsoleLimits, AtTheEndAPollingPageIsServedTheEndBeforeTheServerGoes) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  const int port = s.port();
  {
    // Nobody polls: no wait (1 s would be the linger).
    const auto t0 = std::chrono::steady_clock::now();
    s.lingerForPages(1.0);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.9);
  }
  EXPECT_EQ(statusOf(roundTrip(port, getState(port))), 200);  // a page polls
  s.publishEnd(nlohmann::json{{"delivered", false}, {"stopped_by_operator", true}});
  // The app's end: linger, then stop. The page's next poll, 0.3 s later, still gets the end.
  std::thread end([&] {
    s.lingerForPages(3.0);
    s.stop();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string last = roundTrip(port, getState(port));
  end.join();
  EXPECT_EQ(statusOf(last), 200);
  EXPECT_NE(bodyOf(last).find("\"ended\":true"), std::string::npos) << last;
}
