// The physics world (sim::World) in real time behind the REST server, driven
// through the REST driver: the simulated robot moves as commanded; its
// camera's frames arrive their latency after their exposure.
#include <Eigen/Core>  // before httplib.h (its <resolv.h> `_res` macro breaks Eigen)
#include <httplib.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "rest_fixture.hpp"
#include "core/angles.hpp"
#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/robotino_world_backend.hpp"
#include "sim/world.hpp"

using namespace cp::robot_io;
using cp::test::eventually;

namespace {

cp::sim::ObjectSpec farBox() {
  cp::sim::ObjectSpec spec;
  spec.name = "test_box";
  spec.parts = {cp::sim::makeBoxPart(0.3, 0.3)};
  spec.mass = 2.0;
  cp::sim::finalizeObjectSpec(spec, "test");
  return spec;
}

}  // namespace

TEST(WorldBackend, TheSimulatedRobotMovesAsCommandedThroughTheRestDriver) {
  cp::sim::WorldParams wp;
  wp.odometry_scale_sigma = 0.0;
  wp.odometry_yaw_bias_sigma = 0.0;
  cp::sim::World world(wp, farBox(), nullptr, {0.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, 7);
  cp::sim::RobotinoWorldBackend backend(world, {});
  backend.start();
  cp::sim::RobotinoServer server(backend);
  server.start();

  RestParams rp;
  rp.url = server.url();
  RobotinoRestDriver d(rp);
  ASSERT_TRUE(d.waitConnected(2.0)) << d.lastError();
  const cp::Twist2 cmd{0.2, 0.0, 0.5};
  const double t0 = cp::monotonicNow();
  cp::test::RestFixture::controlLoop(d, cmd, 1.0);
  ASSERT_TRUE(d.stopAndWait(1.0));
  const double wall = cp::monotonicNow() - t0;
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // let it come to rest

  cp::Pose2 pose;
  cp::Twist2 vel;
  backend.withWorld([&](const cp::sim::World& w) {
    pose = w.robotPose();
    vel = w.robotVelocity();
  });
  const double travelled = std::hypot(pose.x, pose.y);
  std::printf("world robot after %.2f s of (0.2 m/s, 0.5 rad/s): (%.3f, %.3f, %.3f rad), %.3f m\n",
              wall, pose.x, pose.y, pose.yaw, travelled);
  // ~1 s at 0.2 m/s and 0.5 rad/s, minus the acceleration ramps.
  EXPECT_GT(travelled, 0.14);
  EXPECT_LT(travelled, 0.26);
  EXPECT_GT(pose.yaw, 0.35);
  EXPECT_LT(pose.yaw, 0.6);
  EXPECT_GT(pose.y, 0.0);  // turning left while driving forward
  EXPECT_NEAR(vel.vx, 0.0, 1e-3);
  EXPECT_NEAR(vel.wz, 0.0, 1e-3);

  // The odometry the driver read matches the world (no odometry error here).
  ASSERT_TRUE(eventually([&] { auto o = d.odometry();
    return o && std::abs(o->vx) < 1e-3 && cp::monotonicNow() - o->stamp < 0.2;
  }, 1.0));
  const auto o = *d.odometry();
  EXPECT_NEAR(o.x, pose.x, 0.01);
  EXPECT_NEAR(o.y, pose.y, 0.01);
  EXPECT_NEAR(o.phi, pose.yaw, 0.01);

  const auto dist = backend.distances();
  ASSERT_EQ(dist.size(), 9u);
  for (double v : dist) EXPECT_DOUBLE_EQ(v, 0.3);  // nothing within range
}

TEST(WorldBackend, TheSimulatedRobotStopsWhenCommandsStopArriving) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, 7);
  cp::sim::RobotinoWorldBackend backend(world, {});
  backend.start();
  cp::sim::RobotinoServer server(backend);
  server.start();
  RestParams rp;
  rp.url = server.url();
  rp.command_ttl = 5.0;  // the driver itself would keep it going
  RobotinoRestDriver d(rp);
  cp::test::RestFixture::controlLoop(d, {0.2, 0.0, 0.0}, 0.5);
  server.setFault(cp::sim::ServerFault::NoAnswer);
  std::this_thread::sleep_for(std::chrono::milliseconds(900));
  cp::Twist2 vel;
  backend.withWorld([&](const cp::sim::World& w) { vel = w.robotVelocity(); });
  std::printf("velocity 0.9 s into the fault: %.4f m/s\n", vel.vx);
  EXPECT_NEAR(vel.vx, 0.0, 1e-3);
  server.setFault(cp::sim::ServerFault::None);
}

TEST(WorldBackend, DistanceSensorsSeeTheObject) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {0.6, 0.0, 0.0}, 7);
  cp::sim::RobotinoWorldBackend backend(world, {});
  const auto d = backend.distances();
  // Front sensor: the box's near face (0.3 m box at 0.6 m), robot rim at 0.23 m.
  EXPECT_NEAR(d[0], 0.6 - 0.15 - 0.23, 2e-3);
  EXPECT_DOUBLE_EQ(d[4], 0.3);  // behind: nothing
}

namespace {

cp::sim::MoverSpec moverAt(const cp::Vec2& start, cp::sim::MoverKind kind = cp::sim::MoverKind::Person) {
  cp::sim::MoverSpec m;
  m.kind = kind;
  m.radius = 0.25;
  m.start = start;
  return m;
}

std::vector<double> getDistances(httplib::Client& c) {
  const auto r = c.Get("/data/distancesensorarray");
  if (!r || r->status != 200) return {};
  return nlohmann::json::parse(r->body).get<std::vector<double>>();
}

int getBumper(httplib::Client& c) {
  const auto r = c.Get("/data/bumper");
  if (!r || r->status != 200) return -1;
  return nlohmann::json::parse(r->body).at("value").get<bool>() ? 1 : 0;
}

}  // namespace

// A person 0.15 m in front of the robot's rim, seen by sensor 0 over
// loopback (GET /data/distancesensorarray), the others see nothing.
TEST(WorldBackend, TheDistanceSensorArraySeesAMoverOverLoopback) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, 7);
  world.addMover(moverAt({0.23 + 0.15 + 0.25, 0.0}));
  cp::sim::RobotinoWorldBackend backend(world, {});
  cp::sim::RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(5, 0);
  const std::vector<double> d = getDistances(c);
  ASSERT_EQ(d.size(), 9u);
  EXPECT_NEAR(d[0], 0.15, 2e-3);
  for (std::size_t i = 1; i < 9; ++i) EXPECT_DOUBLE_EQ(d[i], 0.3) << "sensor " << i;
  EXPECT_EQ(getBumper(c), 0);
}

// A second robot driving into ours presses the bumper (GET /data/bumper),
// and the front sensor sees it coming first. Bounded waits: the world runs
// in real time, the mover needs ~1.3 s of it to arrive.
TEST(WorldBackend, ASecondRobotDrivingIntoOursPressesTheBumperOverLoopback) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, 7);
  cp::sim::MoverSpec m = moverAt({1.0, 0.0}, cp::sim::MoverKind::Robot);
  m.route = {{cp::Vec2(-5.0, 0.0), 0.4, 0.0}};
  world.addMover(m);
  cp::sim::RobotinoWorldBackend backend(world, {});
  cp::sim::RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(5, 0);
  ASSERT_EQ(getBumper(c), 0);
  backend.start();
  double seen = 1.0;
  EXPECT_TRUE(eventually([&] {
    const auto d = getDistances(c);
    if (d.size() == 9 && d[0] < 0.3) seen = d[0];
    return seen < 0.3;
  }, 20.0)) << "the front sensor never saw the mover";
  EXPECT_GT(seen, 0.0);
  EXPECT_TRUE(eventually([&] { return getBumper(c) == 1; }, 20.0)) << "no bumper contact";
}

// The REST driver polls the distance sensors with the odometry when asked
// (poll_distance_sensors) and gives them as readings with their bearings.
TEST(WorldBackend, TheRestDriverPollsTheDistanceSensors) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, 7);
  const double a = 2.0 * 40.0 * cp::kPi / 180.0;  // sensor 2
  const double centre = 0.23 + 0.1 + 0.25;
  world.addMover(moverAt({centre * std::cos(a), centre * std::sin(a)}));
  cp::sim::RobotinoWorldBackend backend(world, {});
  cp::sim::RobotinoServer server(backend);
  server.start();
  RestParams rp;
  rp.url = server.url();
  {
    RobotinoRestDriver off(rp);
    ASSERT_TRUE(eventually([&] { return off.odometry().has_value(); }, 5.0)) << off.lastError();
    EXPECT_TRUE(off.rangeScan().readings.empty()) << "polled without poll_distance_sensors";
  }
  rp.poll_distance_sensors = true;
  RobotinoRestDriver d(rp);
  ASSERT_TRUE(eventually([&] { return !d.ranges().empty(); }, 5.0)) << d.lastError();
  const RangeScan scan = d.rangeScan();
  ASSERT_EQ(scan.readings.size(), 9u);
  EXPECT_GT(scan.stamp, 0.0);
  EXPECT_LE(scan.stamp, cp::monotonicNow());
  EXPECT_NEAR(scan.readings[2].bearing, a, 1e-9);
  EXPECT_NEAR(scan.readings[2].distance, 0.1, 2e-3);
  EXPECT_DOUBLE_EQ(scan.readings[0].distance, 0.3);
  EXPECT_DOUBLE_EQ(scan.readings[0].max_range, 0.3);
  EXPECT_NEAR(scan.readings[8].bearing, -40.0 * cp::kPi / 180.0, 1e-9);
}

namespace {

double simTime(httplib::Client& c) {
  const auto r = c.Get("/sim/time");
  if (!r || r->status != 200) return -1.0;
  return nlohmann::json::parse(r->body).at("time").get<double>();
}

}  // namespace

// The frame rules themselves are tests/sim/test_frame_ring.cpp's, on explicit
// times; this is the one loopback check. The first request exposes a frame
// at simulated time e >= t0 (nothing was rendered before) and is answered
// when it has arrived, at e + latency: the simulated time after the answer is
// at least t0 + latency, however loaded the machine (the world's clock only
// runs as fast as the stepper steps it). Costs about a second.
TEST(WorldBackend, ACameraFrameIsServedItsLatencyAfterItsExposureOnTheSimulatedClock) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 7);
  cp::sim::OverheadRenderer renderer(cp::CameraIntrinsics::fromFov(160, 120, 70.0 * cp::kPi / 180.0),
                                     cp::sim::OverheadRenderer::lookDownFrom(0.5, 0.0, 3.0), cp::sim::RenderScene{},
                                     cp::sim::RenderParams{});
  cp::sim::WorldBackendParams bp;
  bp.overhead_latency = 0.3;
  cp::sim::RobotinoWorldBackend backend(world, bp, &renderer);
  backend.start();
  cp::sim::RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(10, 0);

  const double t0 = simTime(c);
  ASSERT_GE(t0, 0.0) << "no /sim/time";
  const auto r = c.Get("/overhead.jpg");
  const double t1 = simTime(c);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const std::vector<unsigned char> bytes(r->body.begin(), r->body.end());
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << "not a decodable JPEG";
  EXPECT_EQ(img.cols, 160);
  std::printf("[measured] first /overhead.jpg with 0.3 s latency: simulated %.3f s from request to answer\n",
              t1 - t0);
  EXPECT_GE(t1 - t0, 0.3 - 1e-6) << "served before its exposure + latency";

  // The stream keeps sending (each part the newest frame that has arrived).
  int parts = 0;
  std::string seen;
  httplib::Client sc("127.0.0.1", server.port());
  sc.set_read_timeout(10, 0);
  sc.Get("/overhead.mjpg", [&](const char* data, size_t n) {
    seen.append(data, n);
    parts = 0;
    for (auto at = seen.find("--robotinoframe"); at != std::string::npos; at = seen.find("--robotinoframe", at + 1))
      ++parts;
    return parts < 3 && seen.size() < 2000000;
  });
  std::printf("[measured] /overhead.mjpg with 0.3 s latency: %d parts\n", parts);
  EXPECT_GE(parts, 3);
}

// sim-server's overhead camera draws the world's movers: a person standing
// under the camera shows its dark head in /overhead.jpg.
TEST(WorldBackend, TheServedOverheadCameraShowsAMover) {
  cp::sim::World world({}, farBox(), nullptr, {0.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, 7);
  world.addMover(moverAt({1.0, 0.0}));
  cp::sim::RenderParams rp;
  rp.noise_sigma = 0.0;
  cp::sim::OverheadRenderer renderer(cp::CameraIntrinsics::fromFov(160, 120, 70.0 * cp::kPi / 180.0),
                                     cp::sim::OverheadRenderer::lookDownFrom(1.0, 0.0, 3.0), cp::sim::RenderScene{}, rp);
  cp::sim::RobotinoWorldBackend backend(world, {}, &renderer);
  cp::sim::RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(10, 0);
  const auto r = c.Get("/overhead.jpg");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const std::vector<unsigned char> bytes(r->body.begin(), r->body.end());
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  cv::Point2d head, floor;
  ASSERT_TRUE(renderer.project({1.0, 0.0, 1.7}, head));
  ASSERT_TRUE(renderer.project({1.0, 0.9, 0.0}, floor));
  const cv::Vec3b h = img.at<cv::Vec3b>(cvRound(head.y), cvRound(head.x));
  const cv::Vec3b f = img.at<cv::Vec3b>(cvRound(floor.y), cvRound(floor.x));
  EXPECT_LT(h[1], 80) << "the head is dark";
  EXPECT_GT(f[1], 120) << "the floor is not";
}
