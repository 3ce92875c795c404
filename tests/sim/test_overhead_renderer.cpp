// The overhead renderer: the real AprilTag detector finds every tag, at the
// pixel where the camera model puts its corners (sub-pixel), with the
// mounting convention of docs/formats.md (top towards +x); lens distortion is
// applied; the background has no robot; frames are seeded.
#include <apriltag/apriltag.h>
#include <apriltag/common/homography.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <map>
#include <opencv2/imgproc.hpp>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

using cp::test::defaultObjects;

namespace {

struct Detected {
  std::array<cv::Point2d, 4> corners;  // H at tag (-1,-1), (1,-1), (1,1), (-1,1)
  cv::Point2d centre;
};

std::map<int, Detected> detect(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  apriltag_family_t* tf = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family(td, tf);
  td->quad_decimate = 1.0f;
  td->nthreads = 1;
  image_u8_t im{grey.cols, grey.rows, static_cast<int32_t>(grey.step), grey.data};
  zarray_t* dets = apriltag_detector_detect(td, &im);
  std::map<int, Detected> out;
  for (int i = 0; i < zarray_size(dets); ++i) {
    apriltag_detection_t* d;
    zarray_get(dets, i, &d);
    Detected r;
    const double tc[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) homography_project(d->H, tc[k][0], tc[k][1], &r.corners[k].x, &r.corners[k].y);
    r.centre = {d->c[0], d->c[1]};
    out[d->id] = r;
  }
  apriltag_detections_destroy(dets);
  apriltag_detector_destroy(td);
  tag36h11_destroy(tf);
  return out;
}

// Where the corners of a tag lying at `pose`, height z, should appear:
// top-left, top-right, bottom-right, bottom-left of the tag image.
std::array<cv::Point2d, 4> expectedCorners(const OverheadRenderer& r, const Pose2& pose, double size, double z) {
  const double h = 0.5 * size;
  const Vec2 c[4] = {{h, h}, {h, -h}, {-h, -h}, {-h, h}};
  std::array<cv::Point2d, 4> out;
  for (int k = 0; k < 4; ++k) {
    const Vec2 w = pose.transformToWorld(c[k]);
    EXPECT_TRUE(r.project({w.x(), w.y(), z}, out[k]));
  }
  return out;
}

double maxCornerError(const Detected& d, const std::array<cv::Point2d, 4>& expected, cv::Point2d offset) {
  double e = 0.0;
  for (int k = 0; k < 4; ++k) e = std::max(e, cv::norm(d.corners[k] - offset - expected[k]));
  return e;
}

RenderScene scene() {
  RenderScene s;
  s.robot_tag = {0, 0.16, 0.30, 0.0, Vec2::Zero()};
  s.object_tag = {1, 0.10, 0.0, 0.0, Vec2::Zero()};
  s.anchors = {{10, 0.16, 0.4, 0.8, 0.3}, {11, 0.16, 2.6, -0.7, -1.2}};
  return s;
}

// libapriltag's pixel convention: the centre of the top-left pixel is
// (0.5, 0.5); OpenCV's (and the renderer's) is (0, 0).
const cv::Point2d kApriltagOffset(0.5, 0.5);

}  // namespace

TEST(OverheadRenderer, TagsAreDetectedWhereTheCameraModelPutsThem) {
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(1280, 720, 70.0 * kPi / 180.0);
  const ObjectSpec& o = cp::test::defaultObject("large_box");
  const Pose2 robot{0.9, 0.25, 0.7}, object{2.0, -0.1, -0.4};
  World w(WorldParams{}, o, nullptr, robot, object, 1);
  OverheadRenderer r(cam, OverheadRenderer::lookDownFrom(1.5, 0.0, 3.0), scene(), RenderParams{});
  const cv::Mat img = r.render(w);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.cols, 1280);
  ASSERT_EQ(img.rows, 720);
  const auto found = detect(img);
  ASSERT_EQ(found.size(), 4u) << "robot, object and two anchors";
  const double e_robot = maxCornerError(found.at(0), expectedCorners(r, robot, 0.16, 0.30), kApriltagOffset);
  const double e_object = maxCornerError(found.at(1), expectedCorners(r, object, 0.10, o.height), kApriltagOffset);
  const double e_a10 = maxCornerError(found.at(10), expectedCorners(r, {0.4, 0.8, 0.3}, 0.16, 0.0), kApriltagOffset);
  const double e_a11 =
      maxCornerError(found.at(11), expectedCorners(r, {2.6, -0.7, -1.2}, 0.16, 0.0), kApriltagOffset);
  std::cout << "max corner error px: robot " << e_robot << ", object " << e_object << ", anchors " << e_a10 << " "
            << e_a11 << "\n";
  EXPECT_LT(e_robot, 0.25);
  EXPECT_LT(e_object, 0.25);
  EXPECT_LT(e_a10, 0.25);
  EXPECT_LT(e_a11, 0.25);
}

TEST(OverheadRenderer, LensDistortionIsRendered) {
  CameraIntrinsics cam = CameraIntrinsics::fromFov(1280, 720, 80.0 * kPi / 180.0);
  cam.D = {-0.28, 0.09, 0.0005, -0.0003, -0.01};
  const ObjectSpec& o = cp::test::defaultObject("heavy_box");
  // Near the image edge, where distortion moves pixels the most.
  const Pose2 robot{0.0, 1.0, 2.0}, object{3.6, 0.9, 0.2};
  World w(WorldParams{}, o, nullptr, robot, object, 1);
  OverheadRenderer r(cam, OverheadRenderer::lookDownFrom(1.5, 0.0, 3.0), scene(), RenderParams{});
  const auto found = detect(r.render(w));
  ASSERT_TRUE(found.count(0) && found.count(1));
  // The tag edges are curved by the lens, so a straight-edged quad fits them
  // less well than without distortion; still well under a pixel.
  const double e_robot = maxCornerError(found.at(0), expectedCorners(r, robot, 0.16, 0.30), kApriltagOffset);
  const double e_object = maxCornerError(found.at(1), expectedCorners(r, object, 0.10, o.height), kApriltagOffset);
  std::cout << "distorted: max corner error px: robot " << e_robot << ", object " << e_object << "\n";
  EXPECT_LT(e_robot, 0.5);
  EXPECT_LT(e_object, 0.5);
  // And the distortion is really there: an ideal pinhole puts the robot's tag
  // centre many pixels away from where it is detected.
  const double f = cam.fx();
  const Eigen::Vector3d c = OverheadRenderer::lookDownFrom(1.5, 0.0, 3.0).inverse() * Eigen::Vector3d(0.0, 1.0, 0.3);
  const cv::Point2d pinhole(f * c.x() / c.z() + cam.cx(), f * c.y() / c.z() + cam.cy());
  EXPECT_GT(cv::norm(found.at(0).centre - kApriltagOffset - pinhole), 10.0);
}

TEST(OverheadRenderer, LookDownFromIsAMapView) {
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0);
  OverheadRenderer r(cam, OverheadRenderer::lookDownFrom(1.0, 2.0, 3.0), scene(), RenderParams{});
  cv::Point2d centre, right, up;
  ASSERT_TRUE(r.project({1.0, 2.0, 0.0}, centre));
  ASSERT_TRUE(r.project({1.5, 2.0, 0.0}, right));
  ASSERT_TRUE(r.project({1.0, 2.5, 0.0}, up));
  EXPECT_NEAR(centre.x, 320.0, 1e-9);
  EXPECT_NEAR(centre.y, 240.0, 1e-9);
  EXPECT_GT(right.x, centre.x + 50);  // world +x is image right
  EXPECT_LT(up.y, centre.y - 50);     // world +y is image up
}

TEST(OverheadRenderer, BackgroundHasNoRobotAndFramesAreSeeded) {
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0);
  const ObjectSpec& o = cp::test::defaultObject("small_cylinder");
  World w(WorldParams{}, o, nullptr, Pose2{1.0, 0.0, 0.0}, Pose2{1.6, 0.3, 0.0}, 1);
  RenderParams p;
  p.seed = 77;
  OverheadRenderer a(cam, OverheadRenderer::lookDownFrom(1.0, 0.0, 3.0), scene(), p);
  OverheadRenderer b(cam, OverheadRenderer::lookDownFrom(1.0, 0.0, 3.0), scene(), p);
  const cv::Mat fa = a.render(w), fb = b.render(w);
  EXPECT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0);
  const cv::Mat second = a.render(w);
  EXPECT_GT(cv::norm(fa, second, cv::NORM_INF), 0.0) << "noise differs between frames";
  const cv::Mat bg = a.renderBackground();
  cv::Point2d px;
  ASSERT_TRUE(a.project({1.0 + 0.15, 0.15, 0.30}, px));  // on the robot's top, off its tag
  const cv::Vec3b on_robot = fa.at<cv::Vec3b>(cvRound(px.y), cvRound(px.x));
  const cv::Vec3b on_floor = bg.at<cv::Vec3b>(cvRound(px.y), cvRound(px.x));
  EXPECT_GT(cv::norm(cv::Vec3d(on_robot) - cv::Vec3d(on_floor)), 60.0);
  EXPECT_EQ(detect(bg).size(), 2u) << "only the anchors";
}

TEST(OverheadRenderer, ObstaclesFromTheMapAreDrawn) {
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0);
  OccupancyGrid map;
  map.width = 60;
  map.height = 60;
  map.resolution = 0.05;
  map.origin = Pose2{-1.5, -1.5, 0.0};
  map.cells.assign(3600, 0);
  for (int y = 40; y < 50; ++y)
    for (int x = 10; x < 20; ++x) map.cells[y * 60 + x] = 1;  // world x in [-1.0, -0.5), y in [0.5, 1.0)
  RenderParams p;
  p.noise_sigma = 0.0;
  OverheadRenderer r(cam, OverheadRenderer::lookDownFrom(0.0, 0.0, 3.0), RenderScene{}, p);
  r.setMap(&map);
  const cv::Mat bg = r.renderBackground();
  cv::Point2d in, out;
  ASSERT_TRUE(r.project({-0.75, 0.75, 0.0}, in));
  ASSERT_TRUE(r.project({0.75, 0.75, 0.0}, out));
  const cv::Vec3b obstacle = bg.at<cv::Vec3b>(cvRound(in.y), cvRound(in.x));
  const cv::Vec3b floor = bg.at<cv::Vec3b>(cvRound(out.y), cvRound(out.x));
  EXPECT_EQ(obstacle, cv::Vec3b(70, 80, 95));
  EXPECT_NE(floor, obstacle);
}

TEST(OverheadRenderer, BadSetupIsAnInputError) {
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 1.0);
  RenderScene s;
  s.family = "tag99h99";
  EXPECT_THROW(OverheadRenderer(cam, OverheadRenderer::lookDownFrom(0, 0, 3), s, RenderParams{}), InputError);
  s = RenderScene{};
  s.robot_tag.id = 100000;
  EXPECT_THROW(OverheadRenderer(cam, OverheadRenderer::lookDownFrom(0, 0, 3), s, RenderParams{}), InputError);
  EXPECT_THROW(OverheadRenderer(cam, OverheadRenderer::lookDownFrom(0, 0, -1), RenderScene{}, RenderParams{}),
               InputError);
  EXPECT_THROW(OverheadRenderer(CameraIntrinsics{}, OverheadRenderer::lookDownFrom(0, 0, 3), RenderScene{},
                                RenderParams{}),
               InputError);
}

// --- camera effects (off by default; each one checked on its own) ---

namespace {

// A robot driving at `speed` along world +x, on a plain floor without noise.
struct MovingRobot {
  CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0);
  World world{WorldParams{}, cp::test::defaultObject("small_cylinder"), nullptr, Pose2{0.0, 0.0, 0.0},
              Pose2{1.2, 0.9, 0.0}, 1};
  explicit MovingRobot(double speed) {
    world.setCommand({speed, 0.0, 0.0});
    world.step(1.0);  // up to speed
  }
  cv::Mat render(const CameraEffects& e) {
    RenderParams p;
    p.noise_sigma = 0.0;
    p.blur_sigma = 0.0;
    p.floor_tile = 0.0;
    p.effects = e;
    OverheadRenderer r(cam, OverheadRenderer::lookDownFrom(world.robotPose().x, 0.0, 3.0), scene(), p);
    return r.render(world);
  }
};

// Pixels neither floor-grey nor the tag's black or white: the smear.
int intermediatePixels(const cv::Mat& bgr, const cv::Rect& box) {
  cv::Mat grey;
  cv::cvtColor(bgr(box), grey, cv::COLOR_BGR2GRAY);
  int n = 0;
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const int v = grey.at<uchar>(y, x);
      n += (v > 40 && v < 220 && std::abs(v - 95) > 8) ? 1 : 0;
    }
  return n;
}

}  // namespace

TEST(OverheadRendererEffects, MotionBlurSmearsAMovingTagAndLeavesAStillSceneAlone) {
  MovingRobot moving(0.5);
  CameraEffects blur;
  blur.exposure_time = 1.0 / 15.0;  // 33 mm of travel, ~8 px
  const cv::Mat sharp = moving.render(CameraEffects{}), smeared = moving.render(blur);
  cv::Point2d c;
  OverheadRenderer probe(moving.cam, OverheadRenderer::lookDownFrom(moving.world.robotPose().x, 0.0, 3.0), scene(),
                         RenderParams{});
  ASSERT_TRUE(probe.project({moving.world.robotPose().x, 0.0, 0.30}, c));
  const cv::Rect box(cvRound(c.x) - 30, cvRound(c.y) - 30, 60, 60);
  EXPECT_GT(intermediatePixels(smeared, box), intermediatePixels(sharp, box) + 200);
  // Blur is along the motion (image x): rows through the tag change, the
  // floor far from the robot does not.
  EXPECT_EQ(cv::norm(sharp(cv::Rect(0, 0, 100, 100)), smeared(cv::Rect(0, 0, 100, 100)), cv::NORM_INF), 0.0);

  MovingRobot still(0.0);
  EXPECT_EQ(cv::norm(still.render(CameraEffects{}), still.render(blur), cv::NORM_INF), 0.0);
}

TEST(OverheadRendererEffects, LightGradientDarkensOneSide) {
  MovingRobot still(0.0);
  CameraEffects light;
  light.light_gradient = 0.4;  // falls towards the right (direction 0)
  const cv::Mat img = still.render(light);
  const double left = cv::mean(img(cv::Rect(0, 200, 20, 80)))[0];
  const double right = cv::mean(img(cv::Rect(620, 200, 20, 80)))[0];
  EXPECT_NEAR(left, 150.0, 6.0);            // the floor's grey, barely dimmed
  EXPECT_NEAR(right / left, 0.6, 0.05);     // 40 % less light at the far side
}

TEST(OverheadRendererEffects, ShotNoiseGrowsWithBrightnessAndJpegStaysClose) {
  MovingRobot still(0.0);
  const cv::Mat clean = still.render(CameraEffects{});
  CameraEffects shot;
  shot.shot_noise = 0.5;
  const cv::Mat noisy = still.render(shot);
  cv::Mat a, b;
  clean(cv::Rect(0, 0, 100, 100)).convertTo(a, CV_32F);  // plain floor, grey 150
  noisy(cv::Rect(0, 0, 100, 100)).convertTo(b, CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(b - a, mean, sd);
  EXPECT_NEAR(mean[0], 0.0, 0.3);
  EXPECT_NEAR(sd[0], std::sqrt(0.5 * 150.0), 1.5);  // variance 0.5 x grey level 150
  CameraEffects jpeg;
  jpeg.jpeg_quality = 60;
  const cv::Mat compressed = still.render(jpeg);
  EXPECT_GT(cv::norm(clean, compressed, cv::NORM_INF), 0.0);
  EXPECT_LT(cv::norm(clean, compressed, cv::NORM_L1) / static_cast<double>(clean.total() * 3), 2.0);
}

TEST(OverheadRendererEffects, OutOfRangeEffectsAreInputErrors) {
  const CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 1.0);
  RenderParams p;
  p.effects.jpeg_quality = 101;
  EXPECT_THROW(OverheadRenderer(cam, OverheadRenderer::lookDownFrom(0, 0, 3), RenderScene{}, p), InputError);
  p = RenderParams{};
  OverheadRenderer r(cam, OverheadRenderer::lookDownFrom(0, 0, 3), RenderScene{}, p);
  CameraEffects e;
  e.light_gradient = 1.5;
  EXPECT_THROW(r.setEffects(e), InputError);
  EXPECT_FALSE(CameraEffects{}.any());
  EXPECT_TRUE(CameraEffects::cheapIpCamera().any());
}
