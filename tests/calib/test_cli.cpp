// The calibration commands end to end, through the corridor_push binary:
// good input writes the file, bad input exits 2 with nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "board_scenes.hpp"
#include "calib/png_dpi.hpp"
#include "core/camera_info.hpp"
#include "floor_scene.hpp"
#include "on_robot_scene.hpp"
#include "perception/floor_pose.hpp"

using namespace cp;
using namespace cp::calib;
using namespace cp::calib::test;
namespace fs = std::filesystem;

namespace {

const std::string kBinary = std::string(CP_BINARY_DIR) + "/apps/corridor_push";

/// Runs corridor_push; with `log`, at info level with its output captured there.
int run(const std::string& args, const fs::path& log = {}) {
  const std::string cmd = kBinary + " " + args +
                          (log.empty() ? " --log-level warn" : " --log-level info > '" + log.string() + "' 2>&1");
  std::printf("$ %s\n", cmd.c_str());
  std::fflush(stdout);
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Removes this process's directories at exit.
struct TempCleanup {
  ~TempCleanup() {
    std::error_code ec;
    const std::string prefix = "cp_calib_cli_" + std::to_string(::getpid()) + "_";
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
  }
} temp_cleanup;

/// An empty directory of this process (ctest runs tests in parallel processes).
fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cp_calib_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Every file below `dir`, for "nothing written" checks (no .tmp left either).
std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

/// Rendered 9x6 chessboard views (every pose), written once.
const fs::path& boardImages() {
  static const fs::path dir = [] {
    const fs::path d = freshDir("boards");
    BoardSpec spec;
    unsigned seed = 1;
    for (const auto& T : boardPoses(spec)) {
      char name[32];
      std::snprintf(name, sizeof name, "view%02u.png", seed);
      cv::imwrite((d / name).string(), renderBoard(spec, T, seed));
      ++seed;
    }
    return d;
  }();
  return dir;
}

/// A scene file with the floor layout (or none of its anchors), its intrinsics
/// and one rendered floor frame.
fs::path writeFloorScene(const fs::path& dir, bool with_anchors) {
  saveCameraIntrinsics(floorCamera(), dir / "camera.yaml");
  std::ofstream s(dir / "scene.yaml");
  s << "camera:\n  source: sim\n  intrinsics: camera.yaml\n"
    << "tags:\n  family: tag36h11\n  robot: {id: 0, size: 0.16, height: 0.3}\n"
    << "  object: {id: 1, size: 0.10, height: 0.2}\n";
  if (with_anchors) {
    s << "  anchors:\n";
    for (const auto& a : floorLayout().anchors)
      s << "    - {id: " << a.id << ", size: " << a.size << ", x: " << a.x << ", y: " << a.y << ", yaw: " << a.yaw
        << "}\n";
  }
  s.close();
  cv::imwrite((dir / "floor.png").string(), renderFloor(floorTags(), trueWorldCamera(), 1));
  return dir / "scene.yaml";
}

}  // namespace

TEST(CalibrateIntrinsicsCli, WritesCameraInfoCloseToTheTruth) {
  const fs::path out = freshDir("intr_ok");
  EXPECT_EQ(run("calibrate intrinsics --images '" + (boardImages() / "*.png").string() +
                "' --board 9x6 --square 0.025 --headless --out " + out.string()),
            0);
  const CameraIntrinsics c = loadCameraIntrinsics(out / "camera.yaml");
  std::printf("cli: fx %.2f fy %.2f cx %.2f cy %.2f\n", c.fx(), c.fy(), c.cx(), c.cy());
  EXPECT_NEAR(c.fx(), trueCamera().fx(), 0.01 * trueCamera().fx());
  EXPECT_NEAR(c.cy(), trueCamera().cy(), 0.01 * trueCamera().cy());
  EXPECT_EQ(c.width, 640);
}

TEST(CalibrateIntrinsicsCli, AWrongBoardSizeExits2AndWritesNothing) {
  const fs::path out = freshDir("intr_wrong");
  EXPECT_EQ(run("calibrate intrinsics --images '" + (boardImages() / "view0[1-3].png").string() +
                "' --board 7x5 --headless --out " + out.string()),
            2);
  EXPECT_TRUE(filesIn(out).empty());
}

TEST(CalibrateIntrinsicsCli, TooFewViewsExits2AndWritesNothing) {
  const fs::path out = freshDir("intr_few");
  EXPECT_EQ(run("calibrate intrinsics --images '" + (boardImages() / "view0[1-3].png").string() +
                "' --board 9x6 --headless --out " + out.string()),
            2);
  EXPECT_TRUE(filesIn(out).empty());
}

TEST(CalibrateIntrinsicsCli, NoBoardInAnyImageExits2) {
  const fs::path dir = freshDir("intr_blank_in");
  for (int i = 0; i < 3; ++i)
    cv::imwrite((dir / ("blank" + std::to_string(i) + ".png")).string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  const fs::path out = freshDir("intr_blank");
  EXPECT_EQ(run("calibrate intrinsics --images '" + (dir / "*.png").string() + "' --headless --out " + out.string()), 2);
  EXPECT_TRUE(filesIn(out).empty());
  EXPECT_EQ(run("calibrate intrinsics --images '" + (dir / "nothing*.jpg").string() + "' --out " + out.string()), 2);
  EXPECT_EQ(run("calibrate intrinsics --images x.png --board 9by6 --out " + out.string()), 2);
}

namespace {
/// Writes gray frames as an MJPEG AVI (OpenCV's built-in writer).
void writeVideo(const fs::path& file, const std::vector<cv::Mat>& frames) {
  cv::VideoWriter w(file.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                    frames.front().size(), true);
  ASSERT_TRUE(w.isOpened()) << file;
  for (const auto& f : frames) {
    cv::Mat bgr;
    cv::cvtColor(f, bgr, cv::COLOR_GRAY2BGR);
    w.write(bgr);
  }
}
}  // namespace

TEST(CalibrateIntrinsicsCli, FromAVideoTakesEachPoseOnce) {
  // Nine poses, each held for two frames as a hand-held board pauses: the
  // repeated frames add nothing and must not be taken again.
  const fs::path dir = freshDir("intr_video");
  std::vector<cv::Mat> frames;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(boardImages())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  files.resize(9);
  for (const auto& f : files) {
    const cv::Mat img = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
    for (int k = 0; k < 2; ++k) frames.push_back(img);
  }
  writeVideo(dir / "boards.avi", frames);
  const fs::path out = dir / "out";
  EXPECT_EQ(run("calibrate intrinsics --video " + (dir / "boards.avi").string() + " --headless --out " + out.string(),
                dir / "log.txt"),
            0);
  int taken = 0;
  std::ifstream log(dir / "log.txt");
  for (std::string line; std::getline(log, line);) taken += line.find("taken") != std::string::npos ? 1 : 0;
  std::printf("views taken from %zu frames: %d\n", frames.size(), taken);
  EXPECT_GE(taken, 7);
  EXPECT_LE(taken, static_cast<int>(files.size()));
  const CameraIntrinsics c = loadCameraIntrinsics(out / "camera.yaml");
  EXPECT_NEAR(c.fx(), trueCamera().fx(), 0.01 * trueCamera().fx());
}

TEST(CalibrateFloorCli, FromAVideoAveragesTheFrames) {
  const fs::path dir = freshDir("floor_video");
  const fs::path scene = writeFloorScene(dir, true);
  std::vector<cv::Mat> frames;
  for (unsigned seed = 1; seed <= 4; ++seed) frames.push_back(renderFloor(floorTags(), trueWorldCamera(), seed));
  writeVideo(dir / "floor.avi", frames);
  const fs::path out = dir / "out";
  EXPECT_EQ(run("calibrate floor --config " + scene.string() + " --video " + (dir / "floor.avi").string() +
                " --headless --out " + out.string()),
            0);
  const auto floor = perception::loadFloorCalibration(out / "floor.yaml");
  const double err = (floor.T_world_camera.translation() - trueWorldCamera().translation()).norm();
  std::printf("cli video: camera position error %.2f mm, reprojection %.3f px\n", 1000.0 * err,
              floor.reprojection_error_px);
  EXPECT_LT(err, 0.01);
}

TEST(CalibrateFloorCli, WritesFloorYamlThatPlacesTheCamera) {
  const fs::path dir = freshDir("floor_ok");
  const fs::path scene = writeFloorScene(dir, true);
  const fs::path out = dir / "out";
  EXPECT_EQ(run("calibrate floor --config " + scene.string() + " --image " + (dir / "floor.png").string() +
                " --headless --out " + out.string()),
            0);
  const auto floor = perception::loadFloorCalibration(out / "floor.yaml");
  const double err = (floor.T_world_camera.translation() - trueWorldCamera().translation()).norm();
  std::printf("cli: camera position error %.2f mm\n", 1000.0 * err);
  EXPECT_LT(err, 0.01);
  EXPECT_EQ(floor.anchor_ids.size(), 5u);
  EXPECT_FALSE(cv::imread((out / "floor_check.png").string()).empty());
}

TEST(CalibrateFloorCli, ASceneWithoutAnchorsExits2AndWritesNothing) {
  const fs::path dir = freshDir("floor_none");
  const fs::path scene = writeFloorScene(dir, false);
  const fs::path out = dir / "out";
  EXPECT_EQ(run("calibrate floor --config " + scene.string() + " --image " + (dir / "floor.png").string() +
                " --headless --out " + out.string()),
            2);
  EXPECT_TRUE(filesIn(out).empty());
}

TEST(CalibrateFloorCli, AnchorsNotInViewExits2AndWritesNothing) {
  const fs::path dir = freshDir("floor_blank");
  const fs::path scene = writeFloorScene(dir, true);
  cv::imwrite((dir / "blank.png").string(), cv::Mat(720, 960, CV_8UC1, cv::Scalar(140)));
  const fs::path out = dir / "out";
  EXPECT_EQ(run("calibrate floor --config " + scene.string() + " --image " + (dir / "blank.png").string() +
                " --headless --out " + out.string()),
            2);
  EXPECT_TRUE(filesIn(out).empty());
  // 'sim' as the scene's source has no frames to calibrate from.
  EXPECT_EQ(run("calibrate floor --config " + scene.string() + " --headless --out " + out.string()), 2);
}

TEST(TagsCli, WritesTheScenesTags) {
  const fs::path dir = freshDir("tags");
  const fs::path scene = writeFloorScene(dir, true);
  const fs::path out = dir / "out";
  EXPECT_EQ(run("tags --config " + scene.string() + " --dpi 72 --out " + out.string()), 0);
  EXPECT_EQ(filesIn(out).size(), 8u);  // robot, object, five anchors, and the A4 PDF
  EXPECT_TRUE(fs::exists(out / "tag36h11_12_200mm.png"));
  EXPECT_TRUE(fs::exists(out / "tag36h11_tags_A4.pdf"));
  // No size for an id outside the (embedded) scene: refused, and no folder left.
  EXPECT_EQ(run("tags --ids 3 --out " + (dir / "out2").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "out2"));
}

// `tags --ids 0,1` as its help says: each tag at its size in the scene,
// without --config the embedded data/scene.yaml (robot 0.24 m, object
// 0.16 m), each PNG with its DPI stored (pHYs: 300 DPI = 11811 px/m).
TEST(TagsCli, IdsTakeTheirSizesFromTheEmbeddedSceneByDefault) {
  const fs::path dir = freshDir("tags_ids");
  ASSERT_EQ(run("tags --ids 0,1 --out " + dir.string()), 0);
  const fs::path robot = dir / "tag36h11_0_240mm.png", object = dir / "tag36h11_1_160mm.png";
  ASSERT_TRUE(fs::exists(robot));
  ASSERT_TRUE(fs::exists(object));
  EXPECT_TRUE(fs::exists(dir / "tag36h11_tags_A4.pdf"));
  std::ifstream in(object, std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(pngPixelsPerMetre(png), 11811);
}

namespace {

/// The on-robot scene (anchors 10..15, intrinsics floorCamera()) and one
/// rendered onboard view per robot pose: view0.png ... view2.png.
/// With `two_cameras`, the scene lists an overhead camera (other intrinsics)
/// before the onboard one, as a fused scene does.
fs::path writeOnRobotScene(const fs::path& dir, bool two_cameras = false) {
  saveCameraIntrinsics(floorCamera(), dir / "camera.yaml");
  std::ofstream s(dir / "scene.yaml");
  if (two_cameras) {
    CameraIntrinsics overhead = floorCamera();
    overhead.width *= 2;
    overhead.height *= 2;
    saveCameraIntrinsics(overhead, dir / "camera_overhead.yaml");
    s << "cameras:\n  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml}\n"
      << "  - {source: sim, mount: onboard, intrinsics: camera.yaml}\n";
  } else {
    s << "camera:\n  source: sim\n  intrinsics: camera.yaml\n";
  }
  s << "tags:\n  family: tag36h11\n  robot: {id: 0, size: 0.16, height: 0.3}\n"
    << "  object: {id: 1, size: 0.10, height: 0.2}\n  anchors:\n";
  for (const auto& a : onRobotLayout().anchors)
    s << "    - {id: " << a.id << ", size: " << a.size << ", x: " << a.x << ", y: " << a.y << ", yaw: " << a.yaw
      << "}\n";
  s.close();
  const auto poses = robotPoses();
  for (std::size_t i = 0; i < poses.size(); ++i)
    cv::imwrite((dir / ("view" + std::to_string(i) + ".png")).string(),
                renderOnboardView(poses[i], static_cast<unsigned>(i + 1)));
  return dir / "scene.yaml";
}

/// --view options for the rendered views, robot poses as given.
std::string viewArgs(const fs::path& dir, const std::vector<Pose2>& poses) {
  std::string args;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f", poses[i].x, poses[i].y, poses[i].yaw);
    args += " --view " + (dir / ("view" + std::to_string(i) + ".png")).string() + ":" + buf;
  }
  return args;
}

std::string readAll(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// `calibrate on-robot` on the rendered views of writeOnRobotScene, robot poses as they were.
int calibrateOnRobot(const fs::path& dir, const fs::path& scene, const fs::path& out, const fs::path& log) {
  return run("calibrate on-robot --config " + scene.string() + viewArgs(dir, robotPoses()) + " --out " + out.string(),
             log);
}

}  // namespace

TEST(CalibrateOnRobotCli, WritesTheCameraPoseOnTheRobot) {
  const fs::path dir = freshDir("on_robot_ok");
  const fs::path out = dir / "out";
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(calibrateOnRobot(dir, writeOnRobotScene(dir), out, log), 0) << readAll(log);
  std::printf("%s", readAll(log).c_str());
  const YAML::Node y = YAML::LoadFile((out / "on_robot.yaml").string());
  const CameraBodyPose t = trueOnRobot();
  const YAML::Node p = y["on_robot"];
  const double pos_mm = 1000.0 * std::sqrt(std::pow(p["x"].as<double>() - t.x, 2) +
                                           std::pow(p["y"].as<double>() - t.y, 2) +
                                           std::pow(p["z"].as<double>() - t.z, 2));
  const double ang_deg = 180.0 / M_PI *
                         std::max({std::abs(p["roll"].as<double>() - t.roll), std::abs(p["pitch"].as<double>() - t.pitch),
                                   std::abs(p["yaw"].as<double>() - t.yaw)});
  std::printf("[measured] cli on-robot: position error %.2f mm, angle error %.3f deg, reprojection %.3f px\n", pos_mm,
              ang_deg, y["reprojection_error_px"].as<double>());
  EXPECT_LT(pos_mm, 3.0);
  EXPECT_LT(ang_deg, 0.2);
  EXPECT_EQ(y["views"].size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(out / ("on_robot_check_" + std::to_string(i) + ".png")));
  // The line to paste into the scene is printed.
  EXPECT_NE(readAll(log).find("on_robot: {x: "), std::string::npos) << readAll(log);
}

TEST(CalibrateOnRobotCli, WithTwoCamerasItCalibratesTheOnboardOne) {
  // The overhead entry comes first and has other intrinsics (twice the image
  // size): picked by mistake, the views would be refused for their size.
  const fs::path dir = freshDir("on_robot_two_cameras");
  const fs::path out = dir / "out";
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(calibrateOnRobot(dir, writeOnRobotScene(dir, true), out, log), 0) << readAll(log);
  const YAML::Node y = YAML::LoadFile((out / "on_robot.yaml").string());
  EXPECT_NE(y["intrinsics"].as<std::string>().find("camera.yaml"), std::string::npos);
  EXPECT_EQ(y["intrinsics"].as<std::string>().find("overhead"), std::string::npos);
}

TEST(CalibrateOnRobotCli, AWrongRobotPoseExits2AndWritesNoYaml) {
  const fs::path dir = freshDir("on_robot_wrong");
  const fs::path scene = writeOnRobotScene(dir);
  auto poses = robotPoses();
  poses[1].y -= 0.08;  // measured 8 cm off
  const fs::path out = dir / "out";
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(run("calibrate on-robot --config " + scene.string() + viewArgs(dir, poses) + " --out " + out.string(), log),
            2);
  std::printf("%s", readAll(log).c_str());
  EXPECT_FALSE(fs::exists(out / "on_robot.yaml"));
  EXPECT_NE(readAll(log).find("view1.png disagrees most"), std::string::npos) << readAll(log);
}

TEST(CalibrateOnRobotCli, AViewWithoutAnchorsOrABadPoseExits2) {
  const fs::path dir = freshDir("on_robot_bad");
  const fs::path scene = writeOnRobotScene(dir);
  cv::imwrite((dir / "blank.png").string(), cv::Mat(720, 960, CV_8UC1, cv::Scalar(140)));
  const fs::path out = dir / "out";
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(run("calibrate on-robot --config " + scene.string() + viewArgs(dir, robotPoses()) + " --view " +
                    (dir / "blank.png").string() + ":0,0,0deg --out " + out.string(),
                log),
            2);
  EXPECT_NE(readAll(log).find("blank.png: no anchor tag"), std::string::npos) << readAll(log);
  EXPECT_TRUE(filesIn(out).empty());
  EXPECT_EQ(run("calibrate on-robot --config " + scene.string() + " --view " + (dir / "view0.png").string() +
                    ":0.1,0 --out " + out.string(),
                log),
            2);
  EXPECT_NE(readAll(log).find("expected IMAGE:x,y,yaw"), std::string::npos) << readAll(log);
  EXPECT_TRUE(filesIn(out).empty());
  // Live options: both or neither, and not with --view.
  EXPECT_EQ(run("calibrate on-robot --config " + scene.string() + " --camera 0 --out " + out.string(), log), 2);
  EXPECT_NE(readAll(log).find("--camera and --robot-url go together"), std::string::npos) << readAll(log);
  EXPECT_EQ(run("calibrate on-robot --config " + scene.string() + viewArgs(dir, robotPoses()) +
                    " --camera 0 --robot-url http://127.0.0.1:9 --out " + out.string(),
                log),
            2);
  EXPECT_TRUE(filesIn(out).empty());
}
