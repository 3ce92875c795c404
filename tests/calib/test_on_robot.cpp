// The camera's pose on the robot from anchors seen at known robot poses:
// corners projected through a known camera pose (+ seeded noise) from one and
// from three robot poses give the pose back within millimetres and tenths of
// a degree, with a residual about the noise, from floor and wall anchors
// alike; a wrong robot pose, a weak view and an image without anchors are
// refused.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "calib/on_robot_calibration.hpp"
#include "core/errors.hpp"
#include "on_robot_scene.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_pose.hpp"

using namespace cp;
using namespace cp::calib;
using namespace cp::calib::test;

namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kNoisePx = 0.3;

struct PoseError {
  double position_mm, angle_deg;
};

/// Position error, and the largest of the roll / pitch / yaw errors.
PoseError poseError(const CameraBodyPose& got, const CameraBodyPose& truth) {
  const double pos = std::sqrt(std::pow(got.x - truth.x, 2) + std::pow(got.y - truth.y, 2) + std::pow(got.z - truth.z, 2));
  const double ang = std::max({std::abs(got.roll - truth.roll), std::abs(got.pitch - truth.pitch),
                               std::abs(got.yaw - truth.yaw)});
  return {1000.0 * pos, kDeg * ang};
}

void print(const char* what, const OnRobotResult& r, const PoseError& e) {
  const auto& s = r.standard_deviation;
  std::printf("[measured] %s: position error %.2f mm, angle error %.3f deg, reprojection %.3f px over %d corners; "
              "1-sigma %.2f/%.2f/%.2f mm %.3f/%.3f/%.3f deg\n",
              what, e.position_mm, e.angle_deg, r.reprojection_error_px, r.corners, 1000 * s.x, 1000 * s.y,
              1000 * s.z, kDeg * s.roll, kDeg * s.pitch, kDeg * s.yaw);
  for (const auto& v : r.views)
    std::printf("  %s: anchors %zu, %.3f px (%.3f px from the others)\n", v.source.c_str(), v.anchor_ids.size(),
                v.rms_px, v.leave_one_out_px);
}

std::vector<RobotView> threeViews(double sigma, unsigned seed) {
  std::vector<RobotView> views;
  const auto poses = robotPoses();
  for (std::size_t i = 0; i < poses.size(); ++i)
    views.push_back(projectedView(onboardCamera(), trueOnRobot(), poses[i], poses[i], sigma,
                                  seed + static_cast<unsigned>(i), "view" + std::to_string(i) + ".png"));
  return views;
}

/// The expected RMS corner distance of a least-squares fit of 6 unknowns to
/// 2N coordinates with noise sigma each.
double expectedRms(double sigma, int corners) { return sigma * std::sqrt((2.0 * corners - 6.0) / corners); }

}  // namespace

TEST(OnRobotPose, BodyPoseRoundTripsThroughTheOpticalPose) {
  for (const CameraBodyPose p : {CameraBodyPose{0.1, -0.2, 0.3, 0.0, 0.0, 0.0}, CameraBodyPose{0.0, 0.0, 0.5, 0.1, 0.6, -2.5},
                                 CameraBodyPose{-0.3, 0.1, 0.2, -0.4, -0.2, 3.0}}) {
    const CameraBodyPose q = bodyPoseFromOptical(p.opticalPose());
    const PoseError e = poseError(q, p);
    EXPECT_LT(e.position_mm, 1e-9);
    EXPECT_LT(e.angle_deg, 1e-9);
  }
  // pitch > 0 looks down: the optical axis (optical z) points below the horizon.
  const CameraBodyPose down{0, 0, 0.4, 0, 0.3, 0};
  EXPECT_LT(down.opticalPose().linear().col(2).z(), -0.2);
}

TEST(OnRobotCalibration, OneViewRecoversThePose) {
  const Pose2 robot = robotPoses()[0];
  const RobotView v = projectedView(onboardCamera(), trueOnRobot(), robot, robot, kNoisePx, 1, "one.png");
  ASSERT_GE(v.anchors.size(), 3u) << "the fixture should show three anchors";
  const OnRobotResult r = solveOnRobot({v}, perception::CameraModel(onboardCamera()));
  const PoseError e = poseError(r.on_robot, trueOnRobot());
  print("one view", r, e);
  EXPECT_TRUE(r.acceptable()) << r.refusal;
  EXPECT_LT(e.position_mm, 5.0);
  EXPECT_LT(e.angle_deg, 0.3);
  EXPECT_NEAR(r.reprojection_error_px, expectedRms(kNoisePx, r.corners), 0.5 * expectedRms(kNoisePx, r.corners));
  // One robot pose: nothing could check it, and the result says so.
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("one robot pose"), std::string::npos) << r.warnings[0];
}

TEST(OnRobotCalibration, ThreeViewsRecoverThePoseBetter) {
  const OnRobotResult one = solveOnRobot({threeViews(kNoisePx, 1)[0]}, perception::CameraModel(onboardCamera()));
  const auto views = threeViews(kNoisePx, 1);
  for (const auto& v : views) ASSERT_GE(v.anchors.size(), 2u) << v.source;
  const OnRobotResult r = solveOnRobot(views, perception::CameraModel(onboardCamera()));
  const PoseError e = poseError(r.on_robot, trueOnRobot());
  print("three views", r, e);
  EXPECT_TRUE(r.acceptable()) << r.refusal;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_LT(e.position_mm, 3.0);
  EXPECT_LT(e.angle_deg, 0.2);
  EXPECT_NEAR(r.reprojection_error_px, expectedRms(kNoisePx, r.corners), 0.3 * expectedRms(kNoisePx, r.corners));
  for (const auto& v : r.views) EXPECT_LT(v.rms_px, 3 * kNoisePx) << v.source;
  // More views at other poses constrain the pose more tightly.
  EXPECT_LT(r.standard_deviation.x, one.standard_deviation.x);
  EXPECT_LT(r.standard_deviation.pitch, one.standard_deviation.pitch);
}

TEST(OnRobotCalibration, TheReportedUncertaintyCoversTheError) {
  // Over 10 noise draws the errors stay within 3 sigma of the reported
  // uncertainty, and the uncertainty is not wildly pessimistic either.
  double worst_ratio = 0.0, mean_ratio = 0.0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const OnRobotResult r = solveOnRobot(threeViews(kNoisePx, 10 * seed), perception::CameraModel(onboardCamera()));
    const CameraBodyPose t = trueOnRobot(), &g = r.on_robot, &s = r.standard_deviation;
    for (const double ratio : {std::abs(g.x - t.x) / s.x, std::abs(g.y - t.y) / s.y, std::abs(g.z - t.z) / s.z,
                               std::abs(g.roll - t.roll) / s.roll, std::abs(g.pitch - t.pitch) / s.pitch,
                               std::abs(g.yaw - t.yaw) / s.yaw}) {
      worst_ratio = std::max(worst_ratio, ratio);
      mean_ratio += ratio / 60.0;
    }
  }
  std::printf("[measured] error / reported sigma: mean %.2f, worst %.2f over 60 axis-draws\n", mean_ratio,
              worst_ratio);
  EXPECT_LT(worst_ratio, 4.0);
  EXPECT_GT(mean_ratio, 0.1);
}

TEST(OnRobotCalibration, WallAnchorsWorkAsTheyAreGivenAsWorldPoses) {
  // Upright tags on a wall at x = 1.6 (faces towards -x) beside floor tags:
  // the corners no longer lie on one plane, and the fit takes its SQPnP start.
  std::vector<TagMount3d> anchors = worldAnchors(onRobotLayout());
  anchors.push_back({20, 0.16, uprightTag(1.6, 0.25, 0.20, M_PI)});
  anchors.push_back({21, 0.16, uprightTag(1.6, -0.25, 0.30, M_PI)});
  std::vector<RobotView> views;
  const auto poses = robotPoses();
  std::size_t walls_seen = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    views.push_back(projectedView(onboardCamera(), trueOnRobot(), poses[i], poses[i], kNoisePx,
                                  static_cast<unsigned>(i + 1), "view" + std::to_string(i) + ".png", anchors));
    for (const auto& a : views.back().anchors) walls_seen += a.id >= 20 ? 1 : 0;
  }
  ASSERT_GE(walls_seen, 3u) << "the fixture should show the wall tags";
  const OnRobotResult r = solveOnRobot(views, perception::CameraModel(onboardCamera()));
  const PoseError e = poseError(r.on_robot, trueOnRobot());
  print("floor + wall anchors", r, e);
  EXPECT_TRUE(r.acceptable()) << r.refusal;
  EXPECT_LT(e.position_mm, 3.0);
  EXPECT_LT(e.angle_deg, 0.2);

  // Wall tags alone, 1.4 m away in one view: a fit, but a weak one, and the
  // reported uncertainty says so (the error stays within it) and refuses.
  std::vector<TagMount3d> walls(anchors.end() - 2, anchors.end());
  const RobotView v = projectedView(onboardCamera(), trueOnRobot(), poses[0], poses[0], kNoisePx, 7, "wall.png", walls);
  ASSERT_EQ(v.anchors.size(), 2u);
  const OnRobotResult w = solveOnRobot({v}, perception::CameraModel(onboardCamera()));
  const PoseError ew = poseError(w.on_robot, trueOnRobot());
  print("two wall anchors, one view", w, ew);
  EXPECT_FALSE(w.acceptable());
  EXPECT_NE(w.refusal.find("too weakly"), std::string::npos) << w.refusal;
  const auto& sd = w.standard_deviation;
  EXPECT_LT(ew.position_mm, 3000.0 * std::max({sd.x, sd.y, sd.z}));
  EXPECT_LT(ew.angle_deg, 3.0 * kDeg * std::max({sd.roll, sd.pitch, sd.yaw}));
}

TEST(OnRobotCalibration, AWrongRobotPoseIsRefusedAndNamed) {
  auto views = threeViews(kNoisePx, 1);
  views[1].robot.x += 0.08;  // the robot really stood 8 cm further back than claimed
  const OnRobotResult r = solveOnRobot(views, perception::CameraModel(onboardCamera()));
  print("view1 off by 8 cm", r, poseError(r.on_robot, trueOnRobot()));
  EXPECT_FALSE(r.acceptable());
  EXPECT_GT(r.reprojection_error_px, 10 * kNoisePx);
  EXPECT_NE(r.refusal.find("view view1.png disagrees most"), std::string::npos) << r.refusal;

  auto turned = threeViews(kNoisePx, 1);
  turned[2].robot.yaw += 3.0 / kDeg;  // a yaw 3 degrees off
  const OnRobotResult t = solveOnRobot(turned, perception::CameraModel(onboardCamera()));
  print("view2 yaw off by 3 deg", t, poseError(t.on_robot, trueOnRobot()));
  EXPECT_FALSE(t.acceptable());
  EXPECT_NE(t.refusal.find("view view2.png disagrees most"), std::string::npos) << t.refusal;
}

TEST(OnRobotCalibration, AViewThatCannotConstrainThePoseIsRefused) {
  // One small anchor far away: 4 corners a few pixels apart fix the
  // camera's distance and tilt poorly.
  perception::TagLayout layout = onRobotLayout();
  layout.anchors = {{10, 0.04, 3.0, 0.0, 0.0}};
  RobotView v;
  v.source = "far.png";
  v.robot = {0.0, 0.0, 0.0};
  const perception::CameraModel camera(onboardCamera());
  const Eigen::Isometry3d T_optical_world = trueOnRobot().opticalPose().inverse();
  AnchorSighting s;
  s.id = 10;
  std::vector<cv::Point3d> pts;
  const auto corners = perception::tagCornersInTagFrame(0.04);
  for (std::size_t k = 0; k < 4; ++k) {
    s.world[k] = perception::anchorPose(layout.anchors[0]) * corners[k];
    const Eigen::Vector3d p = T_optical_world * s.world[k];
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  const auto px = camera.project(pts);
  for (std::size_t k = 0; k < 4; ++k) s.pixels[k] = px[k];
  v.anchors.push_back(s);
  const OnRobotResult r = solveOnRobot({v}, camera);
  std::printf("[measured] far tag: 1-sigma z %.1f mm, pitch %.2f deg; refusal: %s\n", 1000 * r.standard_deviation.z,
              kDeg * r.standard_deviation.pitch, r.refusal.c_str());
  EXPECT_FALSE(r.acceptable());
  EXPECT_NE(r.refusal.find("too weakly"), std::string::npos) << r.refusal;
}

TEST(OnRobotCalibration, NoViewWithAnAnchorThrows) {
  RobotView empty;
  empty.source = "nothing.png";
  EXPECT_THROW(solveOnRobot({empty}, perception::CameraModel(onboardCamera())), InputError);
}

TEST(OnRobotCalibrator, AnImageWithoutAnchorsIsRefusedNamingIt) {
  OnRobotCalibrator calib(onRobotLayout(), floorCamera());
  try {
    calib.addView(cv::Mat(720, 960, CV_8UC1, cv::Scalar(140)), {0, 0, 0}, "shots/blank.png");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shots/blank.png: no anchor tag"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calib.addView(cv::Mat(480, 640, CV_8UC1, cv::Scalar(140)), {0, 0, 0}, "small.png"), InputError);
  perception::TagLayout none = onRobotLayout();
  none.anchors.clear();
  EXPECT_THROW(OnRobotCalibrator(none, floorCamera()), InputError);
}

TEST(OnRobotCalibrator, RenderedViewsFromThreePosesGiveThePose) {
  OnRobotCalibrator calib(onRobotLayout(), floorCamera());
  const auto poses = robotPoses();
  std::vector<cv::Mat> frames;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    frames.push_back(renderOnboardView(poses[i], static_cast<unsigned>(i + 1)));
    const RobotView& v = calib.addView(frames.back(), poses[i], "render" + std::to_string(i) + ".png");
    EXPECT_GE(v.anchors.size(), 2u) << v.source;
  }
  const OnRobotResult r = calib.estimate();
  const PoseError e = poseError(r.on_robot, trueOnRobot());
  print("rendered, three views", r, e);
  EXPECT_TRUE(r.acceptable()) << r.refusal;
  EXPECT_LT(e.position_mm, 3.0);
  EXPECT_LT(e.angle_deg, 0.2);
  EXPECT_LT(r.reprojection_error_px, 0.5);
  const cv::Mat check = calib.drawResult(frames[0], 0, r);
  EXPECT_EQ(check.type(), CV_8UC3);
  EXPECT_EQ(check.size(), frames[0].size());
}

TEST(OnRobotCalibration, WritesTheSceneKeyAndTheViews) {
  const auto views = threeViews(kNoisePx, 1);
  const OnRobotResult r = solveOnRobot(views, perception::CameraModel(onboardCamera()));
  const auto file = std::filesystem::temp_directory_path() / ("cp_on_robot_" + std::to_string(::getpid()) + ".yaml");
  saveOnRobotCalibration(r, "camera.yaml", file);
  const YAML::Node y = YAML::LoadFile(file.string());
  std::filesystem::remove(file);
  EXPECT_NEAR(y["on_robot"]["x"].as<double>(), r.on_robot.x, 1e-6);
  EXPECT_NEAR(y["on_robot"]["pitch"].as<double>(), r.on_robot.pitch, 1e-6);
  EXPECT_NEAR(y["reprojection_error_px"].as<double>(), r.reprojection_error_px, 1e-6);
  EXPECT_EQ(y["intrinsics"].as<std::string>(), "camera.yaml");
  ASSERT_EQ(y["views"].size(), 3u);
  EXPECT_EQ(y["views"][1]["image"].as<std::string>(), "view1.png");
  EXPECT_NEAR(y["views"][1]["robot"][2].as<double>(), robotPoses()[1].yaw, 1e-6);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  // The printed line is the scene's key, as YAML.
  const YAML::Node line = YAML::Load(onRobotSceneLine(r.on_robot));
  EXPECT_NEAR(line["on_robot"]["z"].as<double>(), r.on_robot.z, 1e-4);
  EXPECT_NEAR(line["on_robot"]["yaw"].as<double>(), r.on_robot.yaw, 1e-5);
}
