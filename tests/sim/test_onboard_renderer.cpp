// The onboard renderer: the perception's own detector finds the object's face
// tag and a wall anchor where the camera model puts them (sub-pixel), and the
// tag pose from the perception's PnP matches the mounted pose within a few
// mm; the object hides a wall tag behind it; the robot's own body is not in
// the image; above the walls the background shows; walls are shaded by
// orientation.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/tag_mount.hpp"
#include "perception/camera_model.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_pose.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

using cp::test::defaultObjects;

namespace {

// A Robotino-like webcam with mild barrel distortion (data/camera_onboard.yaml).
CameraIntrinsics webcam() { return loadCameraIntrinsics(std::string(CP_SOURCE_DIR) + "/data/camera_onboard.yaml"); }

// A 5 x 5 m room at 5 cm: x in [-1, 4), y in [-2.5, 2.5); everything from
// x = 3 m on is a wall (its face at x = 3, looking towards -x).
OccupancyGrid room() {
  OccupancyGrid g;
  g.width = g.height = 100;
  g.resolution = 0.05;
  g.origin = Pose2{-1.0, -2.5, 0.0};
  g.cells.assign(100 * 100, 0);
  for (int y = 0; y < 100; ++y)
    for (int x = 80; x < 100; ++x) g.cells[static_cast<std::size_t>(y) * 100 + x] = 1;
  return g;
}

constexpr int kFaceTag = 5, kWallTag = 20;
constexpr double kFaceSize = 0.12, kWallSize = 0.16;

// The large box (0.30 x 0.25 x 0.25 m) with a tag on its -x face, a tag on
// the wall at x = 3 looking back into the room.
OnboardScene scene() {
  OnboardScene s;
  s.object_tags = {{kFaceTag, kFaceSize, uprightTag(-0.15, 0.0, 0.125, kPi)}};
  s.world_tags = {{kWallTag, kWallSize, uprightTag(3.0, 0.9, 0.25, kPi)}};
  s.obstacle_height = 0.5;
  return s;
}

// 0.15 m ahead of the robot's centre, 0.40 m up, pitched 12 deg down.
Eigen::Isometry3d mast() { return cameraOpticalPose(0.15, 0.0, 0.40, 0.0, 12.0 * kPi / 180.0, 0.0); }

std::map<int, perception::TagDetection> detect(const cv::Mat& bgr) {
  perception::TagDetector detector(perception::DetectorParams::stillImage());
  std::map<int, perception::TagDetection> out;
  for (const auto& d : detector.detect(bgr)) out[d.id] = d;
  return out;
}

// Largest distance between the detected corners and where project() puts
// the mounted tag's corners (libapriltag order, OpenCV pixels).
double maxCornerError(const OnboardRenderer& r, const perception::TagDetection& d, const Eigen::Isometry3d& T_world_tag,
                      double size, const Pose2& robot) {
  const auto corners = perception::tagCornersInTagFrame(size);
  double e = 0.0;
  for (int k = 0; k < 4; ++k) {
    cv::Point2d px;
    EXPECT_TRUE(r.project(T_world_tag * corners[k], robot, px));
    e = std::max(e, cv::norm(perception::openCvPixel(d.corners[k]) - px));
  }
  return e;
}

struct PoseError {
  double mm, deg;
};

PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::AngleAxisd aa(a.linear().transpose() * b.linear());
  return {1e3 * (a.translation() - b.translation()).norm(), std::abs(aa.angle()) * 180.0 / kPi};
}

[[maybe_unused]] void dump(const cv::Mat& img, const char* name) {
  if (const char* dir = std::getenv("CP_TEST_IMAGES")) cv::imwrite(std::string(dir) + "/" + name + ".png", img);
}

cv::Vec3b pixelAt(const cv::Mat& img, const cv::Point2d& p) { return img.at<cv::Vec3b>(cvRound(p.y), cvRound(p.x)); }

RenderParams clean() {
  RenderParams p;
  p.noise_sigma = 0.0;
  p.blur_sigma = 0.0;
  return p;
}

}  // namespace

TEST(OnboardRenderer, FaceAndWallTagsAreDetectedWhereTheCameraModelPutsThem) {
  const CameraIntrinsics cam = webcam();
  ASSERT_EQ(cam.width, 640);
  ASSERT_EQ(cam.height, 480);
  const OccupancyGrid map = room();
  const ObjectSpec& box = cp::test::defaultObject("large_box");
  const Pose2 robot{0.2, -0.1, 0.15}, object{1.4, 0.0, 0.05};
  World w(WorldParams{}, box, &map, robot, object, 1);
  OnboardRenderer r(cam, mast(), scene(), RenderParams{});  // default blur and noise
  const cv::Mat img = r.render(w);
  dump(img, "onboard_face_wall");
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 480);
  const auto found = detect(img);
  ASSERT_TRUE(found.count(kFaceTag)) << "the object's face tag";
  ASSERT_TRUE(found.count(kWallTag)) << "the wall anchor";
  EXPECT_EQ(found.size(), 2u);

  const Eigen::Isometry3d T_face = r.objectTagPose(w, 0);
  const Eigen::Isometry3d T_wall = scene().world_tags[0].T_parent_tag;
  const double e_face = maxCornerError(r, found.at(kFaceTag), T_face, kFaceSize, robot);
  const double e_wall = maxCornerError(r, found.at(kWallTag), T_wall, kWallSize, robot);

  // The perception's PnP against the mounted poses, in the camera frame.
  const perception::CameraModel model(cam);
  const Eigen::Isometry3d T_world_camera = r.cameraPose(robot);
  const PoseError p_face = poseError(perception::estimateTagPose(found.at(kFaceTag), kFaceSize, model),
                                     T_world_camera.inverse() * T_face);
  const PoseError p_wall = poseError(perception::estimateTagPose(found.at(kWallTag), kWallSize, model),
                                     T_world_camera.inverse() * T_wall);
  std::printf("[measured] max corner error px: face %.3f, wall %.3f; PnP pose error: face %.1f mm %.2f deg "
              "(at %.2f m), wall %.1f mm %.2f deg (at %.2f m)\n",
              e_face, e_wall, p_face.mm, p_face.deg, (T_world_camera.inverse() * T_face).translation().norm(),
              p_wall.mm, p_wall.deg, (T_world_camera.inverse() * T_wall).translation().norm());
  EXPECT_LT(e_face, 0.3);
  EXPECT_LT(e_wall, 0.3);
  EXPECT_LT(p_face.mm, 5.0);
  EXPECT_LT(p_wall.mm, 15.0);  // 2.7 m away: depth is the weak direction of PnP
  EXPECT_LT(p_face.deg, 3.0);
  EXPECT_LT(p_wall.deg, 5.0);
}

TEST(OnboardRenderer, TheTopTagAndAFloorAnchorAreDrawnToo) {
  const CameraIntrinsics cam = webcam();
  const ObjectSpec& box = cp::test::defaultObject("large_box");
  const Pose2 robot{0.0, 0.0, 0.0}, object{0.9, 0.1, 0.3};
  World w(WorldParams{}, box, nullptr, robot, object, 1);
  OnboardScene s;
  RenderTag top;
  top.id = 1;
  top.size = 0.10;
  top.height = 0.0;  // on the object's top (its height)
  s.object_top_tag = top;
  s.world_tags = {{12, 0.16, faceUpTag(1.0, -0.45, 0.0, 0.4)}};
  // Higher than the box and pitched steeply down, as a mast camera looking at the floor.
  OnboardRenderer r(cam, cameraOpticalPose(0.1, 0.0, 0.6, 0.0, 35.0 * kPi / 180.0, 0.0), s, RenderParams{});
  const cv::Mat img = r.render(w);
  dump(img, "onboard_top_floor");
  const auto found = detect(img);
  ASSERT_TRUE(found.count(1)) << "the top tag";
  ASSERT_TRUE(found.count(12)) << "the floor anchor";
  const double e_top =
      maxCornerError(r, found.at(1), faceUpTag(0.9, 0.1, box.height, 0.3), 0.10, robot);
  const double e_floor = maxCornerError(r, found.at(12), s.world_tags[0].T_parent_tag, 0.16, robot);
  std::printf("[measured] max corner error px: top tag %.3f, floor anchor %.3f\n", e_top, e_floor);
  EXPECT_LT(e_top, 0.3);
  EXPECT_LT(e_floor, 0.3);
}

TEST(OnboardRenderer, TheObjectHidesAWallTagBehindIt) {
  const CameraIntrinsics cam = webcam();
  const OccupancyGrid map = room();
  ObjectSpec crate;
  crate.name = "crate";
  crate.parts = {makeBoxPart(0.4, 0.4)};
  crate.height = 0.6;  // taller than the camera: hides everything behind it
  finalizeObjectSpec(crate, "test crate");
  const Pose2 robot{0.2, -0.1, 0.15};
  OnboardRenderer r(cam, mast(), scene(), clean());
  const Eigen::Isometry3d T_wall = scene().world_tags[0].T_parent_tag;
  cv::Point2d centre;
  ASSERT_TRUE(r.project(T_wall.translation(), robot, centre));

  // Off the line of sight the wall tag is seen ...
  World aside(WorldParams{}, crate, &map, robot, Pose2{1.4, -1.0, 0.0}, 1);
  const cv::Mat seen = r.render(aside);
  EXPECT_TRUE(detect(seen).count(kWallTag));
  // ... on it (halfway to the tag, between the camera and the tag) it is not.
  const Vec2 cam_xy = r.cameraPose(robot).translation().head<2>();
  const Vec2 mid = 0.5 * (cam_xy + T_wall.translation().head<2>());
  World blocked(WorldParams{}, crate, &map, robot, Pose2{mid.x(), mid.y(), 0.0}, 1);
  const cv::Mat hidden = r.render(blocked);
  dump(hidden, "onboard_hidden");
  EXPECT_FALSE(detect(hidden).count(kWallTag));
  const cv::Vec3b at_tag = pixelAt(hidden, centre);
  const auto& rgb = crate.colour_rgb;
  std::printf("[measured] pixel at the wall tag's centre: seen (%d %d %d), hidden (%d %d %d); crate BGR %d %d %d\n",
              pixelAt(seen, centre)[0], pixelAt(seen, centre)[1], pixelAt(seen, centre)[2], at_tag[0], at_tag[1],
              at_tag[2], rgb[2], rgb[1], rgb[0]);
  // The crate's shaded side: its own hue (red over blue), not the tag's grey.
  EXPECT_GT(at_tag[2], at_tag[0] + 40);
}

TEST(OnboardRenderer, TheRobotsOwnBodyIsNotInTheImage) {
  const CameraIntrinsics cam = webcam();
  const ObjectSpec& box = cp::test::defaultObject("large_box");
  World w(WorldParams{}, box, nullptr, Pose2{0.3, 0.2, 0.0}, Pose2{3.0, 3.0, 0.0}, 1);
  // Straight down from above the robot's centre: a drawn robot (radius 0.23 m)
  // would fill the whole view.
  RenderParams p = clean();
  OnboardRenderer r(cam, cameraOpticalPose(0.0, 0.0, 0.35, 0.0, 0.5 * kPi, 0.0), OnboardScene{}, p);
  const cv::Mat img = r.render(w);
  // Only the floor's two checker greys (150 -+ 6) and their mix at a tile edge.
  double lo = 255, hi = 0;
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  cv::minMaxLoc(grey, &lo, &hi);
  std::printf("[measured] looking down at the robot's own centre: grey %.0f..%.0f (floor 144/156)\n", lo, hi);
  EXPECT_GE(lo, 143.0);
  EXPECT_LE(hi, 157.0);
  cv::Point2d under;
  ASSERT_TRUE(r.project({0.3, 0.2, 0.0}, Pose2{0.3, 0.2, 0.0}, under));
  EXPECT_NEAR(under.x, cam.cx(), 1e-6);
  EXPECT_NEAR(under.y, cam.cy(), 1e-6);
}

TEST(OnboardRenderer, AboveTheWallsTheBackgroundShowsAndWallsAreShadedByOrientation) {
  const CameraIntrinsics cam = webcam();
  const ObjectSpec& box = cp::test::defaultObject("large_box");
  // A furniture block (x in [1.5, 2.0), y in [-0.25, 0.25)) seen across its
  // corner, 0.5 m high, and the room's wall at x = 3 behind it.
  OccupancyGrid map = room();
  for (int y = 45; y < 55; ++y)
    for (int x = 50; x < 60; ++x) map.cells[static_cast<std::size_t>(y) * 100 + x] = 1;
  const Pose2 robot{0.6, -0.9, kPi / 4};  // looking at the block's (1.5, -0.25) corner
  World w(WorldParams{}, box, &map, robot, Pose2{-0.6, 2.0, 0.0}, 1);
  OnboardScene s;
  s.obstacle_height = 0.5;
  // Level, 0.3 m up: the top of the image looks over the 0.5 m walls.
  OnboardRenderer r(cam, cameraOpticalPose(0.0, 0.0, 0.3, 0.0, 0.0, 0.0), s, clean());
  const cv::Mat img = r.render(w);
  dump(img, "onboard_walls");
  cv::Point2d sky, face_x, face_y;
  ASSERT_TRUE(r.project({4.1, 2.6, 2.1}, robot, sky));  // 5 m ahead, 20 deg up
  ASSERT_TRUE(r.project({1.5, 0.0, 0.25}, robot, face_x));       // the block's -x face
  ASSERT_TRUE(r.project({1.75, -0.25, 0.25}, robot, face_y));    // its -y face
  ASSERT_TRUE(cv::Rect(0, 0, cam.width, cam.height).contains(cv::Point(cvRound(sky.x), cvRound(sky.y))));
  const cv::Vec3b b = pixelAt(img, sky), fx = pixelAt(img, face_x), fy = pixelAt(img, face_y);
  std::printf("[measured] background (%d %d %d), block -x face (%d %d %d), -y face (%d %d %d)\n", b[0], b[1], b[2],
              fx[0], fx[1], fx[2], fy[0], fy[1], fy[2]);
  EXPECT_EQ(b, cv::Vec3b(205, 200, 195));
  // Walls are the obstacle colour (70 80 95) shaded, darker than the floor.
  EXPECT_LT(fx[0], 100);
  EXPECT_LT(fy[0], 100);
  EXPECT_GT(cv::norm(cv::Vec3d(fx) - cv::Vec3d(fy)), 5.0) << "two orientations, two shades";
  // The top row is all background: nothing higher than 0.5 m in the room.
  for (int u = 0; u < cam.width; u += 40) EXPECT_EQ(img.at<cv::Vec3b>(0, u), cv::Vec3b(205, 200, 195)) << u;
}

TEST(OnboardRenderer, FramesAreSeededAndBadSetupIsAnInputError) {
  const CameraIntrinsics cam = webcam();
  const ObjectSpec& box = cp::test::defaultObject("large_box");
  World w(WorldParams{}, box, nullptr, Pose2{0.0, 0.0, 0.0}, Pose2{1.0, 0.0, 0.0}, 1);
  RenderParams p;
  p.seed = 9;
  OnboardRenderer a(cam, mast(), scene(), p), b(cam, mast(), scene(), p);
  const cv::Mat fa = a.render(w);
  EXPECT_EQ(cv::norm(fa, b.render(w), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(fa, a.render(w), cv::NORM_INF), 0.0) << "noise differs between frames";

  OnboardScene s = scene();
  s.obstacle_height = 0.0;
  EXPECT_THROW(OnboardRenderer(cam, mast(), s, p), InputError);
  s = scene();
  s.family = "tag99h99";
  EXPECT_THROW(OnboardRenderer(cam, mast(), s, p), InputError);
  s = scene();
  s.object_tags[0].size = 0.0;
  EXPECT_THROW(OnboardRenderer(cam, mast(), s, p), InputError);
  s = scene();
  s.world_tags[0].id = 100000;
  EXPECT_THROW(OnboardRenderer(cam, mast(), s, p), InputError);
  EXPECT_THROW(OnboardRenderer(CameraIntrinsics{}, mast(), scene(), p), InputError);
  CameraEffects e;
  e.jpeg_quality = 101;
  EXPECT_THROW(a.setEffects(e), InputError);
}

TEST(OnboardRenderer, MotionBlurSmearsTheViewOfATurningRobotOnly) {
  const CameraIntrinsics cam = webcam();
  const ObjectSpec& box = cp::test::defaultObject("large_box");
  World w(WorldParams{}, box, nullptr, Pose2{0.0, 0.0, 0.0}, Pose2{1.2, 0.0, 0.0}, 1);
  OnboardRenderer sharp(cam, mast(), scene(), clean());
  RenderParams p = clean();
  p.effects.exposure_time = 1.0 / 30.0;
  OnboardRenderer blurred(cam, mast(), scene(), p);
  // At rest the exposure changes nothing.
  EXPECT_EQ(cv::norm(sharp.render(w), blurred.render(w), cv::NORM_INF), 0.0);
  // Turning at 1 rad/s: ~15 px of motion over the exposure.
  w.setCommand({0.0, 0.0, 1.0});
  w.step(0.5);
  const cv::Mat a = sharp.render(w), b = blurred.render(w);
  cv::Mat ga, gb;
  cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b, gb, cv::COLOR_BGR2GRAY);
  // Smear shows as lost contrast: fewer strong horizontal gradients.
  cv::Mat da, db;
  cv::Sobel(ga, da, CV_32F, 1, 0);
  cv::Sobel(gb, db, CV_32F, 1, 0);
  const int strong_a = cv::countNonZero(cv::abs(da) > 200.0), strong_b = cv::countNonZero(cv::abs(db) > 200.0);
  std::printf("[measured] strong horizontal edges: sharp %d px, 1/30 s exposure while turning at %.2f rad/s %d px\n",
              strong_a, w.robotVelocity().wz, strong_b);
  EXPECT_LT(strong_b, strong_a / 2);
  EXPECT_NEAR(cv::mean(gb)[0], cv::mean(ga)[0], 2.0) << "the same scene, smeared";
}

// render() culls (wall faces indexed by direction instead of the march, image
// boxes for the object and the tags, tabulated corner rays); it must draw
// what the reference path (every ray marched, everything tested) draws. A
// furnished room, turned on the world (the map's yaw), with single-cell
// clutter; the camera on the robot at poses looking at walls, furniture, the
// object close up and far, and a mast camera above the walls (the march's
// case); boxes, an L, a cylinder; with and without border walls.
TEST(OnboardRenderer, TheFastPathDrawsWhatTheReferencePathDraws) {
  const CameraIntrinsics cam = webcam();
  OccupancyGrid map = room();
  map.origin = Pose2{-1.2, -2.2, 0.1};
  auto block = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) map.cells[static_cast<std::size_t>(y) * 100 + x] = 1;
  };
  block(50, 45, 60, 55);  // a table
  block(20, 85, 45, 92);  // a shelf
  block(0, 0, 100, 2);    // the south wall; west and north are the map's edge
  for (int k = 0; k < 30; ++k) map.cells[static_cast<std::size_t>((k * 37) % 96 + 2) * 100 + (k * 53) % 78 + 1] = 255;
  OnboardScene s = scene();
  s.object_top_tag = RenderTag{1, 0.10, 0.0, 0.0, Vec2::Zero()};
  s.world_tags.push_back({21, 0.20, faceUpTag(0.6, 0.3, 0.0, 0.2)});
  s.world_tags.push_back({22, 0.16, uprightTag(0.0, 2.1, 0.3, -0.5 * kPi)});  // facing away from most poses
  struct Case {
    const char* object;
    Pose2 robot, body;
    bool border;
  };
  const Case cases[] = {
      {"large_box", {0.2, -0.1, 0.15}, {1.4, 0.0, 0.05}, true},     // the box ahead, the wall tag beyond
      {"large_box", {0.9, 0.1, 0.0}, {1.33, 0.12, 0.1}, true},      // pushing: the face tag fills the view
      {"l_shape", {0.4, -1.6, 1.1}, {0.9, -0.4, 0.7}, true},        // across the table's corner
      {"round_cushion", {2.2, 1.5, 2.6}, {1.2, 1.9, 0.0}, false},   // towards the open edge: no border walls
      {"large_box", {-0.3, 1.0, -0.6}, {0.5, 0.2, 0.3}, true},      // along the clutter
  };
  const Eigen::Isometry3d cameras[] = {mast(), cameraOpticalPose(0.1, 0.0, 0.7, 0.0, 25.0 * kPi / 180.0, 0.0)};
  double worst_mean = 0.0;
  int worst_pixels = 0, worst_max = 0;
  for (const Eigen::Isometry3d& T : cameras) {
    OnboardRenderer r(cam, T, s, clean());
    for (const Case& c : cases) {
      WorldParams wp;
      wp.map_border_walls = c.border;
      World w(wp, cp::test::defaultObject(c.object), &map, c.robot, c.body, 1);
      const cv::Mat fast = r.render(w), ref = r.renderReference(w);
      cv::Mat diff;
      cv::absdiff(fast, ref, diff);
      const double mean = cv::mean(diff).val[0] + cv::mean(diff).val[1] + cv::mean(diff).val[2];
      double mx = 0;
      cv::minMaxLoc(diff.reshape(1), nullptr, &mx);
      cv::Mat grey;
      cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
      worst_mean = std::max(worst_mean, mean / 3.0);
      worst_pixels = std::max(worst_pixels, cv::countNonZero(grey));
      worst_max = std::max(worst_max, static_cast<int>(mx));
    }
  }
  std::printf("[measured] fast vs reference path over 10 views: worst mean abs difference %.5f grey levels, "
              "worst %d differing pixels of %d, largest difference %d\n",
              worst_mean, worst_pixels, cam.width * cam.height, worst_max);
  EXPECT_LT(worst_mean, 0.01);
  EXPECT_LE(worst_pixels, 20);
}
