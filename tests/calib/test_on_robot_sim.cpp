// `calibrate on-robot` end to end on the simulator's onboard view: the
// embedded room (data/scene.yaml's map and floor anchors), the Robotino-like
// webcam (data/camera_onboard.yaml) at data/scene_onboard.yaml's mast pose,
// rendered by sim::OnboardRenderer at three robot poses and written as PNGs;
// the command, given those poses, finds the camera's pose on the robot within
// millimetres and tenths of a degree, and refuses when one pose is wrong.
// Live: the same from the simulated Robotino's /cam0 and odometry, served on
// 127.0.0.1 by a RobotinoServer this test starts.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <chrono>

#include "calib/on_robot_calibration.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_layout.hpp"
#include "planning/map_io.hpp"
#include "sim/object_set.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/robotino_server.hpp"
#include "sim/robotino_world_backend.hpp"
#include "sim/world.hpp"

using namespace cp;
namespace fs = std::filesystem;

namespace {

const std::string kSource = CP_SOURCE_DIR;
const std::string kBinary = std::string(CP_BINARY_DIR) + "/apps/corridor_push";
constexpr double kDeg = 180.0 / M_PI;

/// data/scene_onboard.yaml's camera.on_robot: 10 cm forward, 30 cm up, 17 deg down.
const calib::CameraBodyPose kTruth{0.10, 0.0, 0.30, 0.0, 0.30, 0.0};

/// Robot poses in the room, each facing a corner anchor 0.8-0.9 m away
/// (10 twice, from two sides; 13 once). Toys of the room's map stand on
/// anchors 11 and 12: a camera 30 cm up does not see those.
std::vector<Pose2> robotPoses() {
  return {{1.25, 0.60, std::atan2(0.45 - 0.60, 0.45 - 1.25)},
          {0.90, 1.20, std::atan2(0.45 - 1.20, 0.45 - 0.90)},
          {5.00, 3.85, std::atan2(4.55 - 3.85, 5.55 - 5.00)}};
}

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = kBinary + " " + args + " --log-level info > '" + log.string() + "' 2>&1";
  std::printf("$ %s\n", cmd.c_str());
  std::fflush(stdout);
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readAll(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Fixture {
  fs::path dir;
  std::vector<Pose2> poses = robotPoses();

  Fixture() {
    dir = fs::temp_directory_path() / ("cp_calib_onboard_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto scene = YamlReader::fromFile(kSource + "/data/scene.yaml");
    const auto layout = perception::loadTagLayout(scene.child("tags"));
    const OccupancyGrid map = planning::loadMap(kSource + "/data/maps/room.yaml");
    const auto objects = sim::loadObjectSet(sim::defaultObjectSetPath(kSource));
    sim::OnboardScene os;
    os.family = layout.family;
    for (const auto& a : layout.anchors) os.world_tags.push_back({a.id, a.size, perception::anchorPose(a)});
    sim::OnboardRenderer renderer(camera(), kTruth.opticalPose(), os, sim::RenderParams{});  // default blur, noise
    for (std::size_t i = 0; i < poses.size(); ++i) {
      // The box out of the way, in the middle of the room.
      const sim::World world(sim::WorldParams{}, sim::findObject(objects, "large_box"), &map, poses[i],
                             Pose2{3.0, 2.5, 0.0}, 1);
      cv::imwrite(image(i).string(), renderer.render(world));
    }
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  static CameraIntrinsics camera() { return loadCameraIntrinsics(kSource + "/data/camera_onboard.yaml"); }
  fs::path image(std::size_t i) const { return dir / ("onboard" + std::to_string(i) + ".png"); }
  std::string viewArgs(const std::vector<Pose2>& claimed) const {
    std::string args;
    for (std::size_t i = 0; i < claimed.size(); ++i) {
      char buf[96];
      std::snprintf(buf, sizeof buf, ":%.6f,%.6f,%.6f", claimed[i].x, claimed[i].y, claimed[i].yaw);
      args += " --view " + image(i).string() + buf;
    }
    return args;
  }
  std::string command(const std::vector<Pose2>& claimed, const fs::path& out) const {
    return "calibrate on-robot --config " + kSource + "/data/scene.yaml --intrinsics " + kSource +
           "/data/camera_onboard.yaml" + viewArgs(claimed) + " --out " + out.string();
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

}  // namespace

TEST(CalibrateOnRobotSim, RenderedOnboardViewsGiveTheCameraPose) {
  const Fixture& f = fixture();
  const fs::path out = f.dir / "out";
  const fs::path log = f.dir / "ok.txt";
  const int rc = run(f.command(f.poses, out), log);
  std::printf("%s", readAll(log).c_str());
  ASSERT_EQ(rc, 0);
  const YAML::Node p = YAML::LoadFile((out / "on_robot.yaml").string())["on_robot"];
  const double dx = p["x"].as<double>() - kTruth.x, dy = p["y"].as<double>() - kTruth.y,
               dz = p["z"].as<double>() - kTruth.z;
  const double droll = kDeg * (p["roll"].as<double>() - kTruth.roll),
               dpitch = kDeg * (p["pitch"].as<double>() - kTruth.pitch),
               dyaw = kDeg * (p["yaw"].as<double>() - kTruth.yaw);
  std::printf("[measured] sim onboard, 3 views: error x %.2f y %.2f z %.2f mm (%.2f mm), roll %.3f pitch %.3f yaw "
              "%.3f deg\n",
              1000 * dx, 1000 * dy, 1000 * dz, 1000 * std::sqrt(dx * dx + dy * dy + dz * dz), droll, dpitch, dyaw);
  EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.005);
  EXPECT_LT(std::max({std::abs(droll), std::abs(dpitch), std::abs(dyaw)}), 0.3);
}

TEST(CalibrateOnRobotSim, AWrongPoseOfOneViewIsRefused) {
  const Fixture& f = fixture();
  auto claimed = f.poses;
  claimed[2].yaw += 4.0 / kDeg;  // the odometry's heading 4 degrees off in the third view
  const fs::path out = f.dir / "wrong";
  const fs::path log = f.dir / "wrong.txt";
  EXPECT_EQ(run(f.command(claimed, out), log), 2);
  std::printf("%s", readAll(log).c_str());
  EXPECT_FALSE(fs::exists(out / "on_robot.yaml"));
  EXPECT_NE(readAll(log).find("onboard2.png disagrees most"), std::string::npos);
}

TEST(CalibrateOnRobotSim, LiveFromTheRobotsCameraAndOdometry) {
  const fs::path dir = fixture().dir / "live";
  fs::create_directories(dir);
  const auto scene = YamlReader::fromFile(kSource + "/data/scene.yaml");
  const auto layout = perception::loadTagLayout(scene.child("tags"));
  const OccupancyGrid map = planning::loadMap(kSource + "/data/maps/room.yaml");
  const auto objects = sim::loadObjectSet(sim::defaultObjectSetPath(kSource));
  sim::OnboardScene os;
  for (const auto& a : layout.anchors) os.world_tags.push_back({a.id, a.size, perception::anchorPose(a)});
  sim::OnboardRenderer renderer(Fixture::camera(), kTruth.opticalPose(), os, sim::RenderParams{});
  // Exact odometry: this checks the wiring (odometry frame -> world, fresh
  // frames), not the odometry's drift.
  sim::WorldParams wp;
  wp.odometry_scale_sigma = 0.0;
  wp.odometry_yaw_bias_sigma = 0.0;
  const Pose2 start = robotPoses()[0];
  sim::World world(wp, sim::findObject(objects, "large_box"), &map, start, Pose2{3.0, 2.5, 0.0}, 1);
  sim::RobotinoWorldBackend backend(world, sim::WorldBackendParams{});
  backend.setOnboardCamera(&renderer);
  backend.start();
  sim::RobotinoServer server(backend);
  server.start();
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port());
  char origin[96];
  std::snprintf(origin, sizeof origin, "%.6f,%.6f,%.6f", start.x, start.y, start.yaw);
  const fs::path out = dir / "out";
  const fs::path log = dir / "live.txt";
  // The "operator": once the first view is saved, turns the robot in place
  // by about 0.3 rad (anchor 10 stays in view) and stops it there.
  std::thread operator_thread([&] {
    for (int i = 0; i < 1200 && !fs::exists(out / "view_0.png"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    backend.setVelocity({0.0, 0.0, 0.5});
    for (int i = 0; i < 400 && backend.odometry()[2] < 0.3; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    backend.setVelocity({0.0, 0.0, 0.0});
  });
  const int rc = run("calibrate on-robot --config " + kSource + "/data/scene.yaml --intrinsics " + kSource +
                         "/data/camera_onboard.yaml --camera " + url + "/cam0 --robot-url " + url +
                         " --odometry-origin " + origin + " --views 2 --settle 0.3 --timeout 60 --out " + out.string(),
                     log);
  operator_thread.join();
  backend.stop();  // the world is read here, no longer stepped there
  const Pose2 turned = world.robotPose();
  std::printf("%s", readAll(log).c_str());
  ASSERT_EQ(rc, 0);
  const YAML::Node y = YAML::LoadFile((out / "on_robot.yaml").string());
  const YAML::Node p = y["on_robot"];
  const double dpos = std::sqrt(std::pow(p["x"].as<double>() - kTruth.x, 2) + std::pow(p["y"].as<double>() - kTruth.y, 2) +
                                std::pow(p["z"].as<double>() - kTruth.z, 2));
  const double dang = kDeg * std::max({std::abs(p["roll"].as<double>() - kTruth.roll),
                                       std::abs(p["pitch"].as<double>() - kTruth.pitch),
                                       std::abs(p["yaw"].as<double>() - kTruth.yaw)});
  std::printf("[measured] live /cam0 (JPEG), two views of anchor 10 (turned %.3f rad between): position error %.2f "
              "mm, angle error %.3f deg\n",
              turned.yaw - start.yaw, 1000 * dpos, dang);
  EXPECT_LT(dpos, 0.01);
  EXPECT_LT(dang, 0.5);
  ASSERT_EQ(y["views"].size(), 2u);
  EXPECT_NEAR(y["views"][0]["robot"][0].as<double>(), start.x, 1e-3);
  EXPECT_NEAR(y["views"][0]["robot"][2].as<double>(), start.yaw, 1e-3);
  // The second view carries the pose the robot turned to (from its odometry).
  EXPECT_GT(std::abs(turned.yaw - start.yaw), 0.2);
  EXPECT_NEAR(y["views"][1]["robot"][2].as<double>(), turned.yaw, 5e-3);
  EXPECT_TRUE(fs::exists(out / "view_1.png"));
}

TEST(CalibrateOnRobotSim, LiveWithoutOdometryExits3) {
  const fs::path dir = fixture().dir / "no_robot";
  fs::create_directories(dir);
  const auto objects = sim::loadObjectSet(sim::defaultObjectSetPath(kSource));
  sim::OnboardRenderer renderer(Fixture::camera(), kTruth.opticalPose(), sim::OnboardScene{}, sim::RenderParams{});
  sim::World world(sim::WorldParams{}, sim::findObject(objects, "large_box"), nullptr, Pose2{}, Pose2{3.0, 0.0, 0.0}, 1);
  sim::RobotinoWorldBackend backend(world, sim::WorldBackendParams{});
  backend.setOnboardCamera(&renderer);
  sim::RobotinoServer camera_server(backend);
  camera_server.start();
  // A port on 127.0.0.1 where nothing listens: the one a second server had.
  int closed_port = 0;
  {
    sim::RobotinoServer gone(backend);
    gone.start();
    closed_port = gone.port();
  }
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(run("calibrate on-robot --config " + kSource + "/data/scene.yaml --intrinsics " + kSource +
                    "/data/camera_onboard.yaml --camera http://127.0.0.1:" + std::to_string(camera_server.port()) +
                    "/cam0 --robot-url http://127.0.0.1:" + std::to_string(closed_port) + " --timeout 60 --out " +
                    (dir / "out").string(),
                log),
            3);
  std::printf("%s", readAll(log).c_str());
  EXPECT_NE(readAll(log).find("no odometry"), std::string::npos);
}
