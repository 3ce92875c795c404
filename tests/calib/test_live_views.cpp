// calibrate on-robot's live views (calib::collectLiveViews) without a robot
// or a camera: a scripted robot that stands at each of the test scene's poses
// in turn, its odometry and the camera's frames (rendered onboard views) on
// a simulated clock that advances only when the loop sleeps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "calib/live_views.hpp"
#include "core/errors.hpp"
#include "on_robot_scene.hpp"
#include "temp_dir.hpp"

using namespace cp;
using namespace cp::calib;
using namespace cp::calib::test;

namespace {

/// The robot stands `stand` s at each pose of robotPoses(), driving 0.5 s
/// between them (its odometry changing every poll), then stays at the last.
struct ScriptedRobot {
  double t = 0.0;
  double stand = 2.0;
  bool blank_camera = false;
  Pose2 pose() const {
    const auto poses = robotPoses();
    const double leg = stand + 0.5;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t / leg), poses.size() - 1);
    const double into = t - leg * static_cast<double>(i);
    if (i + 1 < poses.size() && into > stand) return {poses[i].x + (into - stand), poses[i].y, poses[i].yaw};  // 1 m/s
    return poses[i];
  }
  LiveClock clock() {
    return {[this] { return t; }, [this](double s) { t += s; }};
  }
};

class RenderedCamera : public perception::FrameSource {
 public:
  explicit RenderedCamera(const ScriptedRobot& robot) : robot_(robot) {}
  bool read(perception::Frame& f) override {
    ++reads_;
    f.image = robot_.blank_camera ? cv::Mat(720, 960, CV_8UC3, cv::Scalar(128, 128, 128))
                                  : renderOnboardView(robot_.pose(), static_cast<unsigned>(reads_));
    f.stamp = robot_.t;
    f.index = reads_;
    return true;
  }
  std::string describe() const override { return "rendered camera"; }
  int reads() const { return reads_; }

 private:
  const ScriptedRobot& robot_;
  int reads_ = 0;
};

std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("cp_live_views_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  cp::test::removeWhenDone(dir);  // at the test's end (temp_dir.hpp)
  return dir;
}

}  // namespace

TEST(LiveViews, TakesOneViewAtEachPoseWhereTheRobotStoodStill) {
  ScriptedRobot robot;
  RenderedCamera camera(robot);
  OnRobotCalibrator calibrator(onRobotLayout(), floorCamera(), OnRobotParams{});
  LiveViewParams p;
  p.views = 3;
  p.settle = 0.3;
  p.timeout = 60.0;
  const auto out = freshDir("three");
  std::vector<cv::Mat> frames;
  const OdometryPoll odometry = [&robot](std::string&) -> std::optional<Pose2> { return robot.pose(); };
  collectLiveViews(p, camera, odometry, "fake robot", calibrator, out, frames, robot.clock());
  ASSERT_EQ(calibrator.views().size(), 3u);
  ASSERT_EQ(frames.size(), 3u);
  const auto poses = robotPoses();
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(calibrator.views()[i].robot.x, poses[i].x, 1e-9) << "view " << i;
    EXPECT_NEAR(calibrator.views()[i].robot.yaw, poses[i].yaw, 1e-9) << "view " << i;
    EXPECT_TRUE(std::filesystem::exists(out / ("view_" + std::to_string(i) + ".png")));
  }
  EXPECT_LT(robot.t, 3 * 2.5) << "the last view waited for more than its pose's stand";
}

TEST(LiveViews, AnOriginMovesTheOdometryPosesIntoTheWorld) {
  ScriptedRobot robot;
  RenderedCamera camera(robot);
  OnRobotCalibrator calibrator(onRobotLayout(), floorCamera(), OnRobotParams{});
  LiveViewParams p;
  p.views = 1;
  p.settle = 0.3;
  p.odometry_origin = {0.5, -0.2, M_PI / 2};
  // Odometry in the frame of the origin: the world pose poses[0] seen from it.
  const Pose2 world = robotPoses()[0];
  const Pose2 odom{world.y + 0.2, -(world.x - 0.5), world.yaw - M_PI / 2};
  std::vector<cv::Mat> frames;
  const OdometryPoll odometry = [&](std::string&) -> std::optional<Pose2> { return odom; };
  collectLiveViews(p, camera, odometry, "fake robot", calibrator, freshDir("origin"), frames, robot.clock());
  ASSERT_EQ(calibrator.views().size(), 1u);
  EXPECT_NEAR(calibrator.views()[0].robot.x, world.x, 1e-9);
  EXPECT_NEAR(calibrator.views()[0].robot.y, world.y, 1e-9);
}

TEST(LiveViews, NoOdometryIsARuntimeFaultNamingTheRobot) {
  ScriptedRobot robot;
  RenderedCamera camera(robot);
  OnRobotCalibrator calibrator(onRobotLayout(), floorCamera(), OnRobotParams{});
  std::vector<cv::Mat> frames;
  const OdometryPoll odometry = [](std::string& error) -> std::optional<Pose2> {
    error = "refused";
    return std::nullopt;
  };
  try {
    collectLiveViews(LiveViewParams{}, camera, odometry, "--robot-url http://127.0.0.1:9", calibrator,
                     freshDir("no_odometry"), frames, robot.clock());
    ADD_FAILURE() << "no odometry was accepted";
  } catch (const RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("--robot-url http://127.0.0.1:9: no odometry: refused"), std::string::npos)
        << e.what();
  }
  EXPECT_NEAR(robot.t, 41 * 0.05, 1e-6) << "41 failed polls, 50 ms apart";
  EXPECT_EQ(camera.reads(), 0);
}

TEST(LiveViews, NoAnchorInViewUntilTheTimeoutIsBadInput) {
  ScriptedRobot robot;
  robot.blank_camera = true;
  RenderedCamera camera(robot);
  OnRobotCalibrator calibrator(onRobotLayout(), floorCamera(), OnRobotParams{});
  LiveViewParams p;
  p.settle = 0.3;
  p.timeout = 10.0;
  std::vector<cv::Mat> frames;
  const OdometryPoll odometry = [&robot](std::string&) -> std::optional<Pose2> { return robot.pose(); };
  EXPECT_THROW(collectLiveViews(p, camera, odometry, "fake robot", calibrator, freshDir("blank"), frames,
                                robot.clock()),
               InputError);
  EXPECT_TRUE(calibrator.views().empty());
  EXPECT_GE(camera.reads(), 3) << "a frame was asked for at each of the three poses";
}
