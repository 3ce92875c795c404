// The robot link against a hostile robot: replies trickled a byte at a time,
// endless or huge bodies. Every request ends within its deadline, memory stays
// small, a dead command channel shows as Failed within link_timeout, a
// transient error recovers, and a stop gets out on a fresh connection when
// the current one is stuck.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "endless_header_server.hpp"
#include "hostile_server.hpp"
#include "kinematic_backend.hpp"
#include "rest_fixture.hpp"
#include "core/errors.hpp"
#include "robot_io/robotino_client.hpp"
#include "robot_io/robotino_rest.hpp"

using namespace cp::robot_io;
using cp::test::eventually;
using cp::test::HostileServer;
using Mode = cp::test::HostileServer::Mode;

namespace {

ClientParams clientParams(double request_timeout) {
  ClientParams p;
  p.connect_timeout = 0.2;
  p.read_timeout = 0.2;
  p.request_timeout = request_timeout;
  p.sid = "hostile";
  return p;
}

RestParams restParams(const std::string& url) {
  RestParams p;
  p.url = url;
  p.sid = "hostile";
  p.link_timeout = 0.5;
  p.request_timeout = 0.4;
  p.failures_failed = 1000;  // only the link_timeout rule can make it Failed
  return p;
}

/// Commands `cmd` at 50 Hz on a thread until destroyed, like a control loop.
class Commander {
 public:
  Commander(Driver& d, cp::Twist2 cmd) : d_(d), cmd_(cmd), t_([this] { run(); }) {}
  ~Commander() { stopLoop(); }
  void stopLoop() {
    quit_ = true;
    if (t_.joinable()) t_.join();
  }

 private:
  void run() {
    while (!quit_) {
      d_.sendVelocity(cmd_);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  Driver& d_;
  cp::Twist2 cmd_;
  std::atomic<bool> quit_{false};
  std::thread t_;
};

}  // namespace

TEST(HostileLink, ATrickledReplyIsCutAtTheRequestDeadline) {
  HostileServer server;
  RobotinoClient client(parseRobotinoUrl(server.url()), clientParams(0.3));
  std::string error;
  ASSERT_TRUE(client.postOmnidrive({0.1, 0, 0}, error)) << error;
  server.setMode(Mode::TrickleAll);
  for (int i = 0; i < 3; ++i) {
    const double t0 = cp::monotonicNow();
    EXPECT_FALSE(client.postOmnidrive({0.1, 0, 0}, error));
    const double took = cp::monotonicNow() - t0;
    std::printf("trickled POST failed after %.3f s (request_timeout 0.3 s): %s\n", took,
                error.c_str());
    EXPECT_NE(error.find("request_timeout"), std::string::npos) << error;
    // Without the deadline the reply never ends; 3 s is far beyond 0.3 s.
    EXPECT_LT(took, 3.0);
    EXPECT_FALSE(client.getOdometry(error));
  }
  EXPECT_GE(server.hostileReplies(), 6);
  // The server recovers: so does the client (a new connection).
  server.setMode(Mode::Normal);
  EXPECT_TRUE(client.postOmnidrive({0, 0, 0}, error)) << error;
}

TEST(HostileLink, EndlessOrHugeBodiesAreCutAndMemoryStaysSmall) {
  HostileServer server;
  RobotinoClient client(parseRobotinoUrl(server.url()), clientParams(0.4));
  for (Mode mode : {Mode::EndlessBody, Mode::HugeLength}) {
    server.setMode(mode);
    for (int i = 0; i < 20; ++i) {
      std::string error;
      EXPECT_FALSE(client.getOdometry(error));
      EXPECT_NE(error.find("reply larger than"), std::string::npos) << error;
      EXPECT_FALSE(client.postOmnidrive({0, 0, 0}, error));
      EXPECT_FALSE(client.getJpeg("/cam0", error));  // 8 MB image cap, then cut
    }
  }
  const long rss = cp::test::residentBytes();
  std::printf("VmRSS after 120 endless / 1 TB replies: %.1f MB\n", rss / 1e6);
  ASSERT_GT(rss, 0);
  if (cp::test::kResidentSizeMeaningful) {
    EXPECT_LT(rss, 100L * 1000 * 1000);
  }
}

TEST(HostileLink, AnEndlessHeaderStreamIsCutBySizeAndATrickledOneByTheDeadline) {
  {
    // As fast as loopback goes, and a deadline long enough that only the
    // header limit can end the request early: the error says which did.
    cp::test::EndlessHeaderServer server;
    RobotinoClient client(parseRobotinoUrl(server.url()), clientParams(3.0));
    for (int i = 0; i < 10; ++i) {
      std::string error;
      EXPECT_FALSE(client.getOdometry(error));
      EXPECT_NE(error.find("reply headers larger than 65536 bytes"), std::string::npos) << error;
      EXPECT_FALSE(client.postOmnidrive({0, 0, 0}, error));
      EXPECT_NE(error.find("headers larger than"), std::string::npos) << error;
    }
    const long rss = cp::test::residentBytes();
    std::printf("[measured] endless headers: %.1f MB sent by the server over 20 requests, VmRSS after %.1f MB\n",
                server.bytesSent() / 1e6, rss / 1e6);
    ASSERT_GT(rss, 0);
    if (cp::test::kResidentSizeMeaningful) {
      EXPECT_LT(rss, 100L * 1000 * 1000);
    }
  }
  {
    // One header line per 20 ms: far under the size limit, each read quick;
    // the request deadline ends it.
    cp::test::EndlessHeaderServer server(0.02);
    RobotinoClient client(parseRobotinoUrl(server.url()), clientParams(0.3));
    std::string error;
    const double t0 = cp::monotonicNow();
    EXPECT_FALSE(client.getOdometry(error));
    const double took = cp::monotonicNow() - t0;
    std::printf("[measured] trickled headers: cut after %.3f s (request_timeout 0.3 s): %s\n", took, error.c_str());
    EXPECT_NE(error.find("request_timeout"), std::string::npos) << error;
    EXPECT_LT(took, 3.0);  // never ends without the deadline
  }
}

TEST(HostileLink, SlowlorisCommandChannelIsFailedWithinLinkTimeoutAndAStopStillArrives) {
  HostileServer server;
  const RestParams p = restParams(server.url());
  RobotinoRestDriver driver(p);
  Commander loop(driver, {0.1, 0, 0});
  ASSERT_TRUE(eventually([&] { return driver.state() == ConnectionState::Connected; }, 5.0));
  ASSERT_TRUE(eventually(
      [&] {
        auto c = server.lastCommand();
        return c && c->twist.vx > 0.05;
      },
      5.0));

  const double t_switch = cp::monotonicNow();
  server.setMode(Mode::TrickleAll);
  ASSERT_TRUE(eventually([&] { return driver.state() == ConnectionState::Failed; }, 10.0))
      << toString(driver.state());
  const double failed_after = cp::monotonicNow() - t_switch;
  std::printf("slowloris: Failed %.3f s after the replies began to trickle (link_timeout %.2f s); %s\n",
              failed_after, p.link_timeout, driver.lastError().c_str());
  EXPECT_LT(failed_after, p.link_timeout + 0.5);

  // The session stops: zeros reach the robot (received, even though every
  // reply trickles), on a connection other than the stuck one.
  loop.stopLoop();
  const double t_stop = cp::monotonicNow();
  driver.stop();
  ASSERT_TRUE(eventually(
      [&] {
        auto c = server.lastCommand();
        return c && c->twist.isZero() && c->stamp >= t_stop;
      },
      5.0));
  std::printf("slowloris: first zero at the server %.1f ms after stop()\n",
              (server.lastCommand()->stamp - t_stop) * 1e3);
}

TEST(HostileLink, AStopGoesOutOnAFreshConnectionWhenTheCurrentOneIsStuck) {
  HostileServer server;
  RestParams p = restParams(server.url());
  p.odometry_hz = 0;  // the command connection only
  RobotinoRestDriver driver(p);
  Commander loop(driver, {0.1, 0, 0});
  ASSERT_TRUE(eventually(
      [&] {
        auto c = server.lastCommand();
        return c && c->twist.vx > 0.05;
      },
      5.0));
  server.setMode(Mode::TrickleOldConnections);
  const std::set<int> stuck = server.stuckPorts();
  ASSERT_FALSE(stuck.empty());
  // Let the sender get stuck in a trickled request.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  loop.stopLoop();
  const double t_stop = cp::monotonicNow();
  EXPECT_TRUE(driver.stopAndWait(2.0)) << driver.lastError();
  const double confirmed = cp::monotonicNow() - t_stop;
  std::optional<HostileServer::Command> zero;
  for (const auto& c : server.commands())
    if (c.stamp >= t_stop && c.twist.isZero() && !stuck.count(c.remote_port)) {
      zero = c;
      break;
    }
  ASSERT_TRUE(zero) << "no zero on a fresh connection";
  const RestStats s = driver.stats();
  std::printf("stuck connection: zero on a fresh connection %.1f ms after stop(), confirmed after "
              "%.1f ms; fresh stops ok %ld\n",
              (zero->stamp - t_stop) * 1e3, confirmed * 1e3, s.fresh_stops_ok);
  EXPECT_GE(s.fresh_stops_ok, 1);
  EXPECT_TRUE(server.lastCommand()->twist.isZero());
}

using LinkRecovery = cp::test::RestFixture;

TEST_F(LinkRecovery, ATransientErrorIsDegradedNotFailedAndRecovers) {
  RestParams p = restParams();
  p.link_timeout = 2.0;  // far beyond the 0.1 s outage, even on a loaded machine
  p.failures_failed = 1000;
  RobotinoRestDriver d(p);
  Commander loop(d, {0.1, 0, 0});
  ASSERT_TRUE(eventually([&] { return d.state() == ConnectionState::Connected; }, 5.0));
  server_->setFault(cp::sim::ServerFault::Http500);
  bool degraded = false, failed = false;
  const double end = cp::monotonicNow() + 0.1;
  while (cp::monotonicNow() < end) {
    degraded = degraded || d.state() == ConnectionState::Degraded;
    failed = failed || d.state() == ConnectionState::Failed;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  server_->setFault(cp::sim::ServerFault::None);
  std::printf("0.1 s of HTTP 500: degraded seen %d, failed seen %d\n", degraded, failed);
  EXPECT_FALSE(failed);
  EXPECT_TRUE(eventually([&] { return d.state() == ConnectionState::Connected; }, 3.0))
      << toString(d.state()) << " " << d.lastError();
  EXPECT_GT(d.stats().commands_failed, 0);
}

TEST(LinkBounds, RestParamsOutOfBoundsAreRefusedNamingTheParameter) {
  auto expectRefused = [](RestParams p, const char* name) {
    p.url = "http://127.0.0.1:9";
    try {
      validate(p);
      ADD_FAILURE() << name << " accepted";
    } catch (const cp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  RestParams p;
  p.link_timeout = 0.0;
  expectRefused(p, "link_timeout");
  p = {};
  p.link_timeout = std::nan("");
  expectRefused(p, "link_timeout");
  p = {};
  p.request_timeout = 100.0;
  expectRefused(p, "request_timeout");
  p = {};
  p.resend_hz = 1e9;
  expectRefused(p, "resend_hz");
  p = {};
  p.backoff_initial = 2.0;
  p.backoff_max = 1.0;
  expectRefused(p, "backoff_initial");
  p = {};
  p.url = "http://127.0.0.1:9";
  EXPECT_NO_THROW(validate(p));
  ClientParams no_deadline;
  no_deadline.request_timeout = 0.0;
  EXPECT_THROW(RobotinoClient(parseRobotinoUrl("http://127.0.0.1:9"), no_deadline), cp::InputError);
}
