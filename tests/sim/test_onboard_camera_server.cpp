// sim-server's onboard camera: GET /cam0 is one JPEG of the robot's own view
// (the intrinsics' size, the object's face tag detectable in it), GET
// /cam0.mjpg a stream of them, neither holding up the REST paths; without an
// onboard camera both are a 404 that says so. 127.0.0.1 only, servers the
// tests start themselves, bounded loops.
#include <Eigen/Core>  // before httplib.h (its <resolv.h> `_res` macro breaks Eigen)
#include <httplib.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thread>

#include "core/angles.hpp"
#include "core/clock.hpp"
#include "core/tag_mount.hpp"
#include "perception/tag_detector.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/robotino_server.hpp"
#include "sim/robotino_world_backend.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

using cp::test::defaultObjects;

namespace {

constexpr int kFaceTag = 5;

// The robot 1 m behind the large box, its camera looking at the box's -x face.
struct OnboardRoom {
  World world{WorldParams{}, cp::test::defaultObject("large_box"), nullptr, Pose2{0.0, 0.0, 0.0},
              Pose2{1.0, 0.0, 0.0}, 1};
  OnboardRenderer renderer{loadCameraIntrinsics(std::string(CP_SOURCE_DIR) + "/data/camera_onboard.yaml"),
                           cameraOpticalPose(0.15, 0.0, 0.40, 0.0, 12.0 * kPi / 180.0, 0.0),
                           [] {
                             OnboardScene s;
                             s.object_tags = {{kFaceTag, 0.12, uprightTag(-0.15, 0.0, 0.125, kPi)}};
                             return s;
                           }(),
                           RenderParams{}};
};

bool detects(const cv::Mat& img, int id) {
  perception::TagDetector detector(perception::DetectorParams::stillImage());
  for (const auto& d : detector.detect(img))
    if (d.id == id) return true;
  return false;
}

}  // namespace

TEST(OnboardCameraServer, Cam0IsAJpegOfTheRobotsViewWithTheFaceTag) {
  OnboardRoom room;
  RobotinoWorldBackend backend(room.world, WorldBackendParams{});
  backend.setOnboardCamera(&room.renderer);
  RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(10, 0);
  auto r = c.Get("/cam0");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/jpeg");
  const std::vector<unsigned char> bytes(r->body.begin(), r->body.end());
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << "not a decodable JPEG";
  std::printf("[measured] /cam0: %zu bytes, %dx%d\n", bytes.size(), img.cols, img.rows);
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 480);
  EXPECT_TRUE(detects(img, kFaceTag));
}

TEST(OnboardCameraServer, Cam0StreamSendsJpegFramesAndDoesNotHoldUpOdometry) {
  OnboardRoom room;
  RobotinoWorldBackend backend(room.world, WorldBackendParams{});
  backend.setOnboardCamera(&room.renderer);
  backend.start();
  RobotinoServerParams p;
  p.mjpeg_fps = 10;
  RobotinoServer server(backend, p);
  server.start();
  std::atomic<bool> quit{false};
  std::atomic<int> frames{0};
  std::string first;  // the stream's first bytes (written by the viewer only)
  std::string content_type;
  std::thread viewer([&] {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(10, 0);
    c.Get(
        "/cam0.mjpg",
        [&](const httplib::Response& res) {
          content_type = res.get_header_value("Content-Type");
          return res.status == 200;
        },
        [&](const char* data, size_t n) {
          if (first.size() < 200000) first.append(data, n);
          // A part ends with the JPEG end marker and "\r\n".
          frames = 0;
          for (std::size_t at = first.find("--robotinoframe"); at != std::string::npos;
               at = first.find("--robotinoframe", at + 1))
            ++frames;
          return !quit.load() && frames.load() < 3;
        });
  });
  // While the camera streams, the REST paths answer.
  httplib::Client rest("127.0.0.1", server.port());
  rest.set_read_timeout(3, 0);
  int answered = 0;
  for (int i = 0; i < 20; ++i) {
    auto r = rest.Get("/data/odometry");
    if (r && r->status == 200) ++answered;
  }
  const double deadline = monotonicNow() + 20.0;
  while (frames.load() < 3 && monotonicNow() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  quit = true;
  viewer.join();
  std::printf("[measured] /cam0.mjpg: %d part headers in %zu bytes; odometry answered %d of 20 meanwhile\n",
              frames.load(), first.size(), answered);
  EXPECT_EQ(answered, 20);
  EXPECT_EQ(content_type, "multipart/x-mixed-replace; boundary=robotinoframe");
  ASSERT_GE(frames.load(), 2);
  // The first part is one whole JPEG of the view.
  const auto start = first.find("\r\n\r\n");
  const auto next = first.find("--robotinoframe", start);
  ASSERT_NE(start, std::string::npos);
  ASSERT_NE(next, std::string::npos);
  const std::vector<unsigned char> jpeg(first.begin() + static_cast<long>(start) + 4,
                                        first.begin() + static_cast<long>(next));
  const cv::Mat img = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 640);
  EXPECT_TRUE(detects(img, kFaceTag));
}

TEST(OnboardCameraServer, WithoutAnOnboardCameraCam0IsA404ThatSaysSo) {
  OnboardRoom room;
  RobotinoWorldBackend backend(room.world, WorldBackendParams{});
  RobotinoServer server(backend);
  server.start();
  httplib::Client c("127.0.0.1", server.port());
  for (const char* path : {"/cam0", "/cam0.mjpg"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
    EXPECT_NE(r->body.find("no onboard camera"), std::string::npos) << r->body;
    std::printf("[measured] %s without an onboard camera: %d %s", path, r->status, r->body.c_str());
  }
  // Set while serving, the camera is there at once; removed, gone again.
  backend.setOnboardCamera(&room.renderer);
  auto r = c.Get("/cam0");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  backend.setOnboardCamera(nullptr);
  r = c.Get("/cam0");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
}
