// The renderers draw the movers where they are: a person seen from above as
// shoulders and a darker head, a second robot as a grey disc, neither with a
// tag; the onboard camera sees a person standing in front of it; and a
// mover changes no pixel outside where it is drawn.
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/angles.hpp"
#include "core/tag_mount.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"
#include "default_objects.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

CameraIntrinsics overheadCam() { return CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0); }

World world() {
  return World(WorldParams{}, cp::test::defaultObject("small_cylinder"), nullptr, Pose2{0.0, 0.0, 0.0},
               Pose2{0.6, 0.0, 0.0}, 1);
}

MoverSpec standing(const Vec2& at, MoverKind kind = MoverKind::Person) {
  MoverSpec m;
  m.kind = kind;
  m.radius = 0.25;
  m.start = at;
  return m;
}

RenderParams clean() {
  RenderParams p;
  p.noise_sigma = 0.0;
  p.blur_sigma = 0.0;
  return p;
}

// CP_TEST_IMAGES=<folder>: the rendered views are written there to look at.
void dump(const cv::Mat& img, const char* name) {
  if (const char* dir = std::getenv("CP_TEST_IMAGES")) cv::imwrite(std::string(dir) + "/" + name + ".png", img);
}

cv::Vec3b pixelAt(const cv::Mat& img, const cv::Point2d& px) {
  const int x = cvRound(px.x), y = cvRound(px.y);
  EXPECT_TRUE(x >= 0 && y >= 0 && x < img.cols && y < img.rows) << "pixel " << px << " outside the image";
  if (!(x >= 0 && y >= 0 && x < img.cols && y < img.rows)) return {};
  return img.at<cv::Vec3b>(y, x);
}

}  // namespace

TEST(MoverRendering, OverheadAPersonIsShouldersAndADarkerHeadWhereItStands) {
  World w = world();
  // Facing +x (towards the waypoint): the shoulders are wide along y.
  MoverSpec m = standing({1.0, 1.0});
  m.route = {{Vec2(3.0, 1.0), 1.0, 0.0}};
  m.start_delay_s = 100.0;
  w.addMover(m);
  OverheadRenderer r(overheadCam(), OverheadRenderer::lookDownFrom(1.0, 0.9, 3.0), RenderScene{}, clean());
  const cv::Mat img = r.render(w);
  dump(img, "mover_overhead_person");
  cv::Point2d head, shoulder, ahead, floor;
  ASSERT_TRUE(r.project({1.0, 1.0, 1.70}, head));
  ASSERT_TRUE(r.project({1.0, 1.0 + 0.8 * 0.25, 1.45}, shoulder));  // across the heading: shoulder
  ASSERT_TRUE(r.project({1.0 + 0.8 * 0.25, 1.0, 1.45}, ahead));     // along it: beyond the shoulders' depth
  ASSERT_TRUE(r.project({1.0, 1.6, 0.0}, floor));
  const cv::Vec3b h = pixelAt(img, head), s = pixelAt(img, shoulder), f = pixelAt(img, floor);
  EXPECT_LT(h[0], 60) << "a dark head";
  EXPECT_GT(s[0], 110) << "a blue shirt";
  EXPECT_LT(s[2], 90);
  EXPECT_GT(static_cast<int>(s[0]) - static_cast<int>(s[2]), 40);
  EXPECT_NE(pixelAt(img, ahead), s) << "the shoulders are narrower along the heading";
  EXPECT_NEAR(f[0], 150, 10) << "floor";
}

TEST(MoverRendering, OverheadASecondRobotIsAGreyDiscWithoutATag) {
  World w = world();
  w.addMover(standing({-0.8, 0.6}, MoverKind::Robot));
  OverheadRenderer r(overheadCam(), OverheadRenderer::lookDownFrom(0.0, 0.0, 3.0), RenderScene{}, clean());
  const cv::Mat img = r.render(w);
  // The whole top is one grey: no tag cells on it.
  std::vector<int> greys;
  for (double dx : {-0.15, 0.0, 0.15})
    for (double dy : {-0.15, 0.0, 0.15}) {
      cv::Point2d px;
      ASSERT_TRUE(r.project({-0.8 + dx, 0.6 + dy, 0.35}, px));
      const cv::Vec3b v = pixelAt(img, px);
      EXPECT_EQ(v[0], v[2]) << "grey";
      greys.push_back(v[0]);
    }
  for (int g : greys) EXPECT_EQ(g, greys.front());
  EXPECT_EQ(greys.front(), 95) << "robot_bgr";
}

TEST(MoverRendering, AMoverChangesNoPixelOutsideItsOwnBox) {
  RenderParams p;  // noise and blur on: the same seed gives the same frame
  OverheadRenderer plain(overheadCam(), OverheadRenderer::lookDownFrom(0.5, 0.0, 3.0), RenderScene{}, p);
  OverheadRenderer with(overheadCam(), OverheadRenderer::lookDownFrom(0.5, 0.0, 3.0), RenderScene{}, p);
  World a = world(), b = world();
  b.addMover(standing({1.0, -0.4}));
  const cv::Mat ia = plain.render(a), ib = with.render(b);
  // The person's image: its bounding cylinder (up to the head) projected, and
  // a margin for the blur.
  cv::Rect box;
  for (int k = 0; k < 32; ++k)
    for (double z : {0.0, 1.7}) {
      cv::Point2d px;
      const double t = 2.0 * kPi * k / 32;
      ASSERT_TRUE(with.project({1.0 + 0.26 * std::cos(t), -0.4 + 0.26 * std::sin(t), z}, px));
      const cv::Rect pt(cvFloor(px.x), cvFloor(px.y), 1, 1);
      box = box.area() > 0 ? (box | pt) : pt;
    }
  box = cv::Rect(box.x - 4, box.y - 4, box.width + 8, box.height + 8);
  cv::Mat diff;
  cv::absdiff(ia, ib, diff);
  int inside = 0, outside = 0;
  for (int y = 0; y < diff.rows; ++y)
    for (int x = 0; x < diff.cols; ++x) {
      if (diff.at<cv::Vec3b>(y, x) == cv::Vec3b(0, 0, 0)) continue;
      (box.contains(cv::Point(x, y)) ? inside : outside)++;
    }
  EXPECT_GT(inside, 1000) << "the person is drawn";
  EXPECT_EQ(outside, 0) << "pixels away from the mover changed";
}

TEST(MoverRendering, OnboardAPersonInFrontFillsTheViewWithClothes) {
  World w = world();
  w.addMover(standing({1.5, 0.0}));
  OnboardScene scene;
  OnboardRenderer r(CameraIntrinsics::fromFov(320, 240, 60.0 * kPi / 180.0), cameraOpticalPose(0.15, 0.0, 0.40, 0.0, 0.0, 0.0),
                    scene, clean());
  const cv::Mat img = r.render(w);
  dump(img, "mover_onboard_person");
  cv::Point2d chest, above;
  ASSERT_TRUE(r.project({1.5 - 0.25 * 0.55, 0.0, 0.9}, w.robotPose(), chest));
  const cv::Vec3b c = pixelAt(img, chest);
  EXPECT_GT(static_cast<int>(c[0]) - static_cast<int>(c[2]), 30) << "the shirt is bluish: " << c;
  // Beside the person at the same height: not the shirt.
  ASSERT_TRUE(r.project({1.5, 0.6, 0.9}, w.robotPose(), above));
  const cv::Vec3b b = pixelAt(img, above);
  EXPECT_LT(static_cast<int>(b[0]) - static_cast<int>(b[2]), 30) << b;
}
