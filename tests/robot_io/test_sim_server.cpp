// The simulated Robotino server on its own: paths, watchdog, cameras, faults.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/errors.hpp"
#include "httplib_for_tests.hpp"
#include "kinematic_backend.hpp"

using cp::sim::RobotinoServer;
using cp::sim::RobotinoServerParams;
using cp::test::eventually;

namespace {

std::vector<unsigned char> fakeJpeg() {
  return {0xFF, 0xD8, 0xFF, 0xE0, 'f', 'a', 'k', 'e', 0xFF, 0xD9};
}

}  // namespace

TEST(RobotinoServer, BindsLoopbackOnAFreePortAndServesEveryPath) {
  cp::test::KinematicBackend backend;
  backend.setJpeg(fakeJpeg());
  RobotinoServer server(backend);
  server.start();
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.url().rfind("http://127.0.0.1:", 0), 0u);
  httplib::Client c("127.0.0.1", server.port());
  auto r = c.Post("/data/omnidrive?sid=x", "[0.1, 0, 0.5]", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_DOUBLE_EQ(backend.command().wz, 0.5);
  r = c.Get("/data/odometry");
  ASSERT_TRUE(r);
  auto j = nlohmann::json::parse(r->body);
  ASSERT_EQ(j.size(), 7u);
  EXPECT_DOUBLE_EQ(j[5].get<double>(), 0.5);
  r = c.Get("/data/bumper");
  ASSERT_TRUE(r);
  EXPECT_EQ(nlohmann::json::parse(r->body)["value"], false);
  r = c.Get("/data/distancesensorarray");
  ASSERT_TRUE(r);
  EXPECT_EQ(nlohmann::json::parse(r->body).size(), 9u);
  r = c.Get("/data/powermanagement");
  ASSERT_TRUE(r);
  EXPECT_GT(nlohmann::json::parse(r->body)["voltage"].get<double>(), 0.0);
  for (const char* path : {"/cam0", "/overhead.jpg"}) {
    r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("Content-Type"), "image/jpeg");
    EXPECT_EQ(r->body.size(), fakeJpeg().size());
  }
  EXPECT_EQ(c.Get("/nope")->status, 404);
}

TEST(RobotinoServer, RejectsBadCommandBodiesWithoutApplyingThem) {
  cp::test::KinematicBackend backend;
  RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  for (const char* bad : {"", "[1,2]", "[1,2,3,4]", "{\"vx\":1}", "[1,\"a\",3]", "[1,2,"}) {
    auto r = c.Post("/data/omnidrive", bad, "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << bad;
  }
  EXPECT_EQ(server.rejectedCount(), 6u);
  EXPECT_EQ(server.commandCount(), 0u);
  EXPECT_TRUE(backend.command().isZero());
}

TEST(RobotinoServer, StopsTheRobotWhenCommandsStopArriving) {
  cp::test::KinematicBackend backend;
  RobotinoServerParams p;
  p.command_timeout = 0.2;
  RobotinoServer server(backend, p);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  ASSERT_TRUE(c.Post("/data/omnidrive", "[0.2, 0, 0]", "application/json"));
  EXPECT_FALSE(backend.command().isZero());
  const double t0 = cp::monotonicNow();
  ASSERT_TRUE(eventually([&] { return backend.command().isZero(); }, 2.0));
  const double stopped_after = cp::monotonicNow() - t0;
  std::printf("stopped %.0f ms after the last command (timeout 200 ms)\n", stopped_after * 1e3);
  EXPECT_GE(stopped_after, 0.15);
  EXPECT_EQ(server.watchdogStops(), 1);
}

TEST(RobotinoServer, InjectsFaults) {
  cp::test::KinematicBackend backend;
  RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(0, 300000);
  server.setFault(cp::sim::ServerFault::Http500);
  EXPECT_EQ(c.Get("/data/odometry")->status, 500);
  EXPECT_EQ(c.Post("/data/omnidrive", "[0.1,0,0]", "application/json")->status, 500);
  EXPECT_TRUE(backend.command().isZero());
  server.setFault(cp::sim::ServerFault::MalformedJson);
  auto r = c.Get("/data/odometry");
  ASSERT_TRUE(r);
  EXPECT_TRUE(nlohmann::json::parse(r->body, nullptr, false).is_discarded());
  server.setFault(cp::sim::ServerFault::NoAnswer);
  r = c.Get("/data/odometry");
  EXPECT_FALSE(r);
  EXPECT_EQ(r.error(), httplib::Error::Read);
  server.setFault(cp::sim::ServerFault::None);
  r = c.Get("/data/odometry");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

TEST(RobotinoServer, StreamsTheOverheadCameraAsMjpeg) {
  cp::test::KinematicBackend backend;
  backend.setJpeg(fakeJpeg());
  RobotinoServerParams p;
  p.mjpeg_fps = 50;
  RobotinoServer server(backend, p);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  std::string received, content_type;
  int parts = 0;
  auto r = c.Get(
      "/overhead.mjpg",
      [&](const httplib::Response& res) {
        content_type = res.get_header_value("Content-Type");
        return true;
      },
      [&](const char* data, size_t n) {
        received.append(data, n);
        parts = 0;
        for (auto pos = received.find("Content-Type: image/jpeg"); pos != std::string::npos;
             pos = received.find("Content-Type: image/jpeg", pos + 1))
          ++parts;
        return parts < 3;  // enough: cancel the stream
      });
  EXPECT_EQ(content_type.rfind("multipart/x-mixed-replace; boundary=", 0), 0u) << content_type;
  EXPECT_GE(parts, 3);
  EXPECT_NE(received.find("\xFF\xD8"), std::string::npos);
}

TEST(RobotinoServer, RejectsBadParameters) {
  cp::test::KinematicBackend backend;
  RobotinoServerParams p;
  p.command_timeout = 0.0;
  EXPECT_THROW(RobotinoServer(backend, p), cp::InputError);
  p = RobotinoServerParams{};
  p.port = 70000;
  EXPECT_THROW(RobotinoServer(backend, p), cp::InputError);
}

TEST(RobotinoServer, ReportsAPortInUse) {
  cp::test::KinematicBackend backend;
  RobotinoServer first(backend);
  first.start();
  RobotinoServerParams p;
  p.port = first.port();
  RobotinoServer second(backend, p);
  EXPECT_THROW(second.start(), cp::RuntimeFault);
}

namespace {

/// Opens a TCP connection to 127.0.0.1:port and leaves it idle; -1 on failure.
int idleConnection(int port) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(s);
    return -1;
  }
  return s;
}

/// One command POST on a fresh client; its round trip in seconds, < 0 when unanswered.
double commandRoundTrip(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(10, 0);
  const double t0 = cp::monotonicNow();
  auto r = c.Post("/data/omnidrive?sid=x", "[0, 0, 0]", "application/json");
  if (!r || r->status != 200) return -1.0;
  return cp::monotonicNow() - t0;
}

}  // namespace

TEST(RobotinoServer, SixteenCameraViewersDoNotHoldUpACommand) {
  cp::test::KinematicBackend backend;
  backend.setJpeg(fakeJpeg());
  RobotinoServerParams p;
  p.mjpeg_fps = 30;
  RobotinoServer server(backend, p);
  server.start();
  constexpr int kViewers = 16;
  std::atomic<bool> quit{false};
  std::atomic<int> streaming{0};
  std::vector<std::thread> viewers;
  for (int i = 0; i < kViewers; ++i)
    viewers.emplace_back([&] {
      httplib::Client c("127.0.0.1", server.port());
      bool counted = false;
      c.Get("/overhead.mjpg", [&](const char*, size_t) {
        if (!counted) {
          counted = true;
          ++streaming;
        }
        return !quit.load();
      });
    });
  ASSERT_TRUE(eventually([&] { return streaming.load() == kViewers; }, 10.0)) << streaming.load();
  std::vector<double> rtt;
  for (int i = 0; i < 10; ++i) rtt.push_back(commandRoundTrip(server.port()));
  quit = true;
  for (auto& v : viewers) v.join();
  std::sort(rtt.begin(), rtt.end());
  std::printf("command POST while %d viewers stream: min %.2f ms, median %.2f ms, max %.2f ms\n",
              kViewers, rtt.front() * 1e3, rtt[rtt.size() / 2] * 1e3, rtt.back() * 1e3);
  // Answered at all (the old 16-thread pool held it > 4 s, until a viewer left).
  EXPECT_GT(rtt.front(), 0.0);
  EXPECT_LT(rtt.back(), 3.0);
}

TEST(RobotinoServer, TwoHundredIdleConnectionsDoNotDelayAStopAndTimeOut) {
  cp::test::KinematicBackend backend;
  RobotinoServer server(backend);
  server.start();
  std::vector<int> idle;
  for (int i = 0; i < 200; ++i) {
    const int s = idleConnection(server.port());
    ASSERT_GE(s, 0);
    idle.push_back(s);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // all accepted
  const double rtt = commandRoundTrip(server.port());
  std::printf("stop POST next to 200 idle connections: %.2f ms\n", rtt * 1e3);
  EXPECT_GT(rtt, 0.0);
  EXPECT_LT(rtt, 3.0);  // the 16-thread pool took 6.6 s
  // The server closes idle connections (read and keep-alive timeouts of 1 s).
  int closed = 0;
  const double deadline = cp::monotonicNow() + 10.0;
  for (int s : idle) {
    timeval tv{};
    tv.tv_sec = 1;
    setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    char b;
    while (cp::monotonicNow() < deadline) {
      const ssize_t n = recv(s, &b, 1, 0);
      if (n == 0) {
        ++closed;
        break;
      }
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        ++closed;  // reset
        break;
      }
    }
    close(s);
  }
  EXPECT_EQ(closed, 200);
}

namespace {

class ClockedBackend : public cp::test::KinematicBackend {
 public:
  std::optional<double> simTime() override { return 12.5; }
};

}  // namespace

TEST(RobotinoServer, ServesTheSimulatedTimeWhenTheBackendHasAClock) {
  cp::test::KinematicBackend plain;
  RobotinoServer a(plain);
  a.start();
  httplib::Client ca("127.0.0.1", a.port());
  auto r = ca.Get("/sim/time");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);

  ClockedBackend clocked;
  RobotinoServer b(clocked);
  b.start();
  httplib::Client cb("127.0.0.1", b.port());
  r = cb.Get("/sim/time");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r->body)["time"].get<double>(), 12.5);
}

TEST(RobotinoServer, RejectsBadConnectionLimits) {
  cp::test::KinematicBackend backend;
  RobotinoServerParams p;
  p.max_connections = 1;
  EXPECT_THROW(RobotinoServer(backend, p), cp::InputError);
  p = RobotinoServerParams{};
  p.keep_alive_timeout = 0;
  EXPECT_THROW(RobotinoServer(backend, p), cp::InputError);
}

// GET /sim/cameras lists exactly the cameras the backend serves, with the
// paths of their stream and still image (what `run` asks a sim-server).
TEST(RobotinoServer, ListsTheCamerasItServes) {
  cp::test::KinematicBackend none;
  RobotinoServer a(none);
  a.start();
  httplib::Client ca("127.0.0.1", a.port());
  auto r = ca.Get("/sim/cameras");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_TRUE(nlohmann::json::parse(r->body)["cameras"].empty()) << r->body;

  cp::test::KinematicBackend both;  // its frame serves as either camera's
  both.setJpeg(fakeJpeg());
  RobotinoServer b(both);
  b.start();
  httplib::Client cb("127.0.0.1", b.port());
  r = cb.Get("/sim/cameras");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const auto cameras = nlohmann::json::parse(r->body)["cameras"];
  ASSERT_EQ(cameras.size(), 2u) << r->body;
  EXPECT_EQ(cameras[0]["mount"], "overhead");
  EXPECT_EQ(cameras[0]["stream"], "/overhead.mjpg");
  EXPECT_EQ(cameras[0]["still"], "/overhead.jpg");
  EXPECT_EQ(cameras[1]["mount"], "onboard");
  EXPECT_EQ(cameras[1]["stream"], "/cam0.mjpg");
  EXPECT_EQ(cameras[1]["still"], "/cam0");
  for (const auto& c : cameras)
    EXPECT_EQ(cb.Get(c["still"].get<std::string>())->status, 200) << "the listed path serves";
}
