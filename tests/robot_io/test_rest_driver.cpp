// The Robotino REST driver against the simulated server over loopback HTTP.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "httplib_for_tests.hpp"
#include "rest_fixture.hpp"

using namespace cp::robot_io;
using cp::test::eventually;

using RestDriver = cp::test::RestFixture;

TEST_F(RestDriver, SendsPayloadsExactlyAsTheRobotinoExpects) {
  RobotinoRestDriver d(restParams());
  d.sendVelocity({0.1, -0.05, 0.25});
  ASSERT_TRUE(eventually(
      [&] {
        auto c = server_->lastCommand();
        return c && c->twist.vx == 0.1;
      },
      2.0));
  const auto c = *server_->lastCommand();
  EXPECT_EQ(c.sid, "test-sid");
  EXPECT_EQ(c.content_type, "application/json");
  const auto j = nlohmann::json::parse(c.body);
  ASSERT_TRUE(j.is_array()) << c.body;
  ASSERT_EQ(j.size(), 3u) << c.body;
  EXPECT_DOUBLE_EQ(j[0].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j[1].get<double>(), -0.05);
  EXPECT_DOUBLE_EQ(j[2].get<double>(), 0.25);
  EXPECT_EQ(server_->rejectedCount(), 0u);
  // The server records before it answers: the driver sees the answer after.
  EXPECT_TRUE(eventually([&] { return d.state() == ConnectionState::Connected; }, 1.0))
      << toString(d.state()) << " " << d.lastError();
}

TEST_F(RestDriver, ResendsTheCommandAtTheConfiguredRateWhileMoving) {
  RobotinoRestDriver d(restParams());
  d.sendVelocity({0.1, 0.0, 0.0});
  // One sendVelocity per 0.2 s (well inside command_ttl): the rest are re-sends.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  server_->clearRecord();
  const double t0 = cp::monotonicNow();
  for (int i = 0; i < 5; ++i) {
    d.sendVelocity({0.1, 0.0, 0.0});
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  const double elapsed = cp::monotonicNow() - t0;
  const auto times = server_->commandTimes();
  ASSERT_GE(times.size(), 2u);
  double max_gap = 0.0;
  for (std::size_t i = 1; i < times.size(); ++i) max_gap = std::max(max_gap, times[i] - times[i - 1]);
  const double rate = static_cast<double>(times.size()) / elapsed;
  std::printf("measured at the server: %.1f commands/s (configured 20), max gap %.1f ms\n", rate,
              max_gap * 1e3);
  EXPECT_GE(rate, 10.0);
  EXPECT_LE(rate, 30.0);  // re-sends are paced, not a busy loop
}

TEST_F(RestDriver, StopSendsZerosBrieflyThenGoesQuiet) {
  RestParams p = restParams();
  p.stop_zero_duration = 0.3;
  RobotinoRestDriver d(p);
  d.sendVelocity({0.2, 0.0, 0.0});
  ASSERT_TRUE(eventually([&] { return !backend_.command().isZero(); }, 2.0));
  d.stop();
  ASSERT_TRUE(eventually([&] { return server_->lastCommand()->twist.isZero(); }, 1.0));
  const std::size_t at_stop = server_->commandCount();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::size_t after = server_->commandCount();
  EXPECT_GE(after - at_stop, 2u) << "zeros are repeated after a stop";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(server_->commandCount(), after) << "idle: nothing is sent";
  EXPECT_TRUE(server_->lastCommand()->twist.isZero());
  EXPECT_TRUE(backend_.command().isZero());
}

TEST_F(RestDriver, StopAndWaitReturnsOnceTheZeroWasDelivered) {
  RobotinoRestDriver d(restParams());
  d.sendVelocity({0.2, 0.0, 0.0});
  ASSERT_TRUE(eventually([&] { return !backend_.command().isZero(); }, 2.0));
  EXPECT_TRUE(d.stopAndWait(1.0));
  EXPECT_TRUE(server_->lastCommand()->twist.isZero());
  EXPECT_TRUE(backend_.command().isZero());
}

TEST_F(RestDriver, ReadsOdometryAndBumper) {
  RobotinoRestDriver d(restParams());
  ASSERT_TRUE(eventually([&] { return d.odometry().has_value(); }, 2.0));
  d.sendVelocity({0.2, 0.0, 0.0});
  controlLoop(d, {0.2, 0.0, 0.0}, 0.5);
  const auto o = d.odometry();
  ASSERT_TRUE(o);
  const auto truth = backend_.pose();
  std::printf("odometry x %.3f m, backend x %.3f m, seq %ld\n", o->x, truth[0], o->seq);
  EXPECT_GT(o->seq, 1);
  EXPECT_NEAR(o->x, truth[0], 0.2 * 0.15);  // at most ~one poll period behind
  EXPECT_NEAR(o->vx, 0.2, 1e-9);
  EXPECT_GE(o->stamp, cp::monotonicNow() - 0.5);
  EXPECT_FALSE(d.bumper());
  backend_.setBumper(true);
  EXPECT_TRUE(eventually([&] { return d.bumper(); }, 1.0));
}

TEST_F(RestDriver, TheRobotMovesAsCommanded) {
  RobotinoRestDriver d(restParams());
  ASSERT_TRUE(d.waitConnected(2.0)) << d.lastError();
  const auto start = backend_.pose();
  const double t0 = cp::monotonicNow();
  controlLoop(d, {0.2, 0.1, 0.0}, 1.0);
  d.stopAndWait(1.0);
  const double elapsed = cp::monotonicNow() - t0;
  const auto end = backend_.pose();
  const double dx = end[0] - start[0], dy = end[1] - start[1];
  std::printf("moved (%.3f, %.3f) m in %.2f s for a command of (0.2, 0.1) m/s\n", dx, dy, elapsed);
  EXPECT_NEAR(dx, 0.2 * 1.0, 0.2 * 0.15);
  EXPECT_NEAR(dy, 0.1 * 1.0, 0.1 * 0.15);
  EXPECT_NEAR(end[2], 0.0, 1e-9);
}

TEST_F(RestDriver, ZerosWhenTheControlLoopStopsRenewingTheCommand) {
  RestParams p = restParams();
  p.command_ttl = 0.3;
  RobotinoRestDriver d(p);
  d.sendVelocity({0.2, 0.0, 0.0});
  ASSERT_TRUE(eventually([&] { return !backend_.command().isZero(); }, 2.0));
  // No further sendVelocity: the loop "hung". The driver must stop the robot
  // by itself, before the server's own watchdog would.
  ASSERT_TRUE(eventually([&] { return server_->lastCommand()->twist.isZero(); }, 1.0));
  EXPECT_EQ(server_->watchdogStops(), 0);
}

TEST_F(RestDriver, NonFiniteCommandsAreSentAsZeros) {
  RobotinoRestDriver d(restParams());
  d.sendVelocity({0.2, 0.0, 0.0});
  ASSERT_TRUE(eventually([&] { return !backend_.command().isZero(); }, 2.0));
  d.sendVelocity({std::nan(""), 0.0, 0.0});
  EXPECT_TRUE(eventually([&] { return server_->lastCommand()->twist.isZero(); }, 1.0));
  EXPECT_EQ(server_->rejectedCount(), 0u);
}

TEST_F(RestDriver, DoesNotFollowRedirects) {
  // A host that redirects to the real robot: the driver must not go there.
  httplib::Server redirector;
  const std::string target = server_->url();
  redirector.Post("/data/omnidrive", [&](const httplib::Request&, httplib::Response& r) {
    r.set_redirect(target + "/data/omnidrive", 307);
  });
  redirector.Get("/data/odometry", [&](const httplib::Request&, httplib::Response& r) {
    r.set_redirect(target + "/data/odometry", 302);
  });
  const int port = redirector.bind_to_any_port("127.0.0.1");
  ASSERT_GT(port, 0);
  std::thread serve([&] { redirector.listen_after_bind(); });
  while (!redirector.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // stop() is a no-op before
  {
    RestParams p = restParams();
    p.url = "http://127.0.0.1:" + std::to_string(port);
    RobotinoRestDriver d(p);
    d.sendVelocity({0.2, 0.0, 0.0});
    ASSERT_TRUE(eventually([&] { return d.lastError().find("30") != std::string::npos; }, 2.0))
        << d.lastError();
    EXPECT_NE(d.lastError().find("redirects are not followed"), std::string::npos) << d.lastError();
    EXPECT_NE(d.state(), ConnectionState::Connected);
    EXPECT_FALSE(d.odometry().has_value());
  }
  redirector.stop();
  serve.join();
  EXPECT_EQ(server_->requestCount(), 0u) << "the redirect target was contacted";
}

namespace {

/// A loopback port with nothing listening (bound, then closed).
int closedPort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

}  // namespace

TEST(RestDriverBadInput, InvalidUrlIsAnInputError) {
  RestParams p;
  p.url = "htp://robot";
  EXPECT_THROW(makeRobotinoRest(p), cp::InputError);
  p.url = "http://127.0.0.1:80";
  p.resend_hz = 0.0;
  EXPECT_THROW(makeRobotinoRest(p), cp::InputError);
}

TEST(RestDriverBadInput, UnreachableHostFailsClearlyWithoutBlocking) {
  RestParams p;
  p.url = "http://127.0.0.1:" + std::to_string(closedPort());
  p.failures_failed = 3;
  auto d = makeRobotinoRest(p);
  double worst = 0.0;
  const double end = cp::monotonicNow() + 1.0;
  while (cp::monotonicNow() < end && d->state() != ConnectionState::Failed) {
    const double t0 = cp::monotonicNow();
    d->sendVelocity({0.1, 0.0, 0.0});
    worst = std::max(worst, cp::monotonicNow() - t0);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("unreachable: state %s, '%s', longest sendVelocity %.3f ms\n",
              toString(d->state()), d->lastError().c_str(), worst * 1e3);
  EXPECT_EQ(d->state(), ConnectionState::Failed);
  EXPECT_NE(d->lastError().find("127.0.0.1"), std::string::npos);
  EXPECT_LT(worst, 0.05);  // a blocked call would take >= connect_timeout (0.2 s)
  const double t0 = cp::monotonicNow();
  EXPECT_FALSE(d->stopAndWait(0.3));  // tries, reports that the zero did not get through
  EXPECT_LT(cp::monotonicNow() - t0, 0.5);
}

// The battery is read with the odometry (robot.rest.power_hz) and reaches the
// driver's power(); a robot whose pack is low says so.
TEST(RestDriverBattery, ReadsTheBatteryAndTheRobotsLowVerdict) {
  for (const double volts : {24.3, 21.5}) {
    cp::test::KinematicBackend backend;
    cp::sim::RobotinoServerParams sp;
    sp.battery_voltage = volts;
    cp::sim::RobotinoServer server(backend, sp);
    server.start();
    RestParams p;
    p.url = server.url();
    p.power_hz = 5.0;
    RobotinoRestDriver d(p);
    EXPECT_TRUE(eventually([&] { return d.power().has_value(); }, 3.0)) << volts << " V";
    const auto power = d.power();
    server.stop();
    ASSERT_TRUE(power.has_value());
    std::printf("[measured] server at %.1f V: driver reads %.1f V, battery low %d\n", volts, power->voltage,
                power->battery_low);
    EXPECT_DOUBLE_EQ(power->voltage, volts);
    EXPECT_EQ(power->battery_low, volts < sp.battery_low_below);
    EXPECT_GE(power->stamp, 0.0);
  }
}

TEST(RestDriverBattery, PowerHzZeroNeverAsks) {
  cp::test::KinematicBackend backend;
  cp::sim::RobotinoServer server(backend, {});
  server.start();
  RestParams p;
  p.url = server.url();
  p.power_hz = 0.0;
  RobotinoRestDriver d(p);
  ASSERT_TRUE(eventually([&] { return d.odometry().has_value(); }, 3.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(d.power().has_value());
  server.stop();
}
