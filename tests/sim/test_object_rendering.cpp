// The overhead view of a room of several objects: every object is drawn
// where it lies, in its colour; the pushed one carries the object's tag;
// one taken away is gone; the other objects change no pixel elsewhere.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/angles.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

ObjectSpec box(const std::string& name, std::array<std::uint8_t, 3> rgb) {
  ObjectSpec o;
  o.name = name;
  o.parts = {makeBoxPart(0.30, 0.30)};
  o.height = 0.2;
  o.colour_rgb = rgb;
  finalizeObjectSpec(o, name);
  return o;
}

OverheadRenderer renderer() {
  RenderParams p;
  p.noise_sigma = 0.0;
  p.blur_sigma = 0.0;
  return OverheadRenderer(CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0),
                          OverheadRenderer::lookDownFrom(0.5, 0.0, 3.0), RenderScene{}, p);
}

cv::Vec3b at(const OverheadRenderer& r, const cv::Mat& img, const Vec2& p, double z) {
  cv::Point2d px;
  EXPECT_TRUE(r.project(Eigen::Vector3d(p.x(), p.y(), z), px));
  return img.at<cv::Vec3b>(cvRound(px.y), cvRound(px.x));
}

}  // namespace

TEST(ObjectRendering, EveryObjectIsDrawnWhereItLies) {
  World w(WorldParams{}, box("a", {200, 60, 40}), nullptr, {-0.6, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  OverheadRenderer r = renderer();
  const cv::Mat one = r.render(w);
  w.addObject(box("b", {40, 60, 200}), {1.2, 0.6, 0.3});
  const cv::Mat two = r.render(w);
  // b's top (away from its centre, where a tag would be): its colour, BGR.
  const cv::Vec3b b = at(r, two, Vec2(1.2, 0.6) + Vec2(0.1, 0.0), 0.2);
  EXPECT_EQ(b, cv::Vec3b(200, 60, 40));
  EXPECT_NE(at(r, one, Vec2(1.3, 0.6), 0.0), b);  // floor before it was there
  // Away from b, the two views are the same pixel for pixel.
  cv::Point2d bp;
  r.project(Eigen::Vector3d(1.2, 0.6, 0.1), bp);
  cv::Mat diff;
  cv::absdiff(one, two, diff);
  cv::Mat mask(diff.size(), CV_8U, cv::Scalar(255));
  cv::circle(mask, cv::Point(cvRound(bp.x), cvRound(bp.y)), 90, cv::Scalar(0), -1);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey & mask), 0);
  // The pushed object is the one with the tag: b pushed, a drawn plain.
  w.setPushedObject(1);
  const cv::Mat swapped = r.render(w);
  EXPECT_EQ(at(r, swapped, Vec2(0.1, 0.0), 0.2), cv::Vec3b(40, 60, 200));
  // Taken away: gone.
  w.setPushedObject(0);
  w.removeObject(1);
  const cv::Mat gone = r.render(w);
  cv::absdiff(one, gone, diff);
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey), 0);
}

// With the room's tags named (RenderScene::room_tag_ids), every object
// carries its own tag on its top face, the pushed one's by its index too;
// an object's tag shows the tag's black and white where before it showed
// the object's colour only.
TEST(ObjectRendering, WithTheRoomsTagsEveryObjectCarriesItsOwn) {
  RenderParams p;
  p.noise_sigma = 0.0;
  p.blur_sigma = 0.0;
  const auto make = [&p](std::vector<int> ids) {
    RenderScene s;
    s.room_tag_ids = std::move(ids);
    return OverheadRenderer(CameraIntrinsics::fromFov(640, 480, 60.0 * kPi / 180.0),
                            OverheadRenderer::lookDownFrom(0.5, 0.0, 3.0), s, p);
  };
  World w(WorldParams{}, box("a", {200, 60, 40}), nullptr, {-0.6, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1);
  w.addObject(box("b", {40, 60, 200}), {1.2, 0.6, 0.3});
  OverheadRenderer plain = renderer(), tagged = make({1, 7});
  const cv::Mat before = plain.render(w), after = tagged.render(w);
  // The pushed object's tag id 1 is the scene's object tag: the same pixels.
  const auto disc = [&](const OverheadRenderer& r, const Vec2& c, int radius_px) {
    cv::Point2d px;
    r.project(Eigen::Vector3d(c.x(), c.y(), 0.2), px);
    cv::Mat m(before.size(), CV_8U, cv::Scalar(0));
    cv::circle(m, cv::Point(cvRound(px.x), cvRound(px.y)), radius_px, cv::Scalar(255), -1);
    return m;
  };
  cv::Mat diff, grey;
  cv::absdiff(before, after, diff);
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey & disc(plain, Vec2(0.0, 0.0), 40)), 0);
  // b's top round its centre: its colour only before, the tag's greys now.
  const cv::Mat b_top = disc(plain, Vec2(1.2, 0.6), 12);
  const auto greys = [&](const cv::Mat& img) {
    int black = 0, white = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        if (!b_top.at<std::uint8_t>(y, x)) continue;
        const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
        if (v[0] == v[1] && v[1] == v[2]) ++(v[0] < 128 ? black : white);
      }
    return std::pair<int, int>(black, white);
  };
  EXPECT_EQ(greys(before), std::make_pair(0, 0));
  const auto [black, white] = greys(after);
  EXPECT_GT(black, 20);
  EXPECT_GT(white, 20);
  // Pushing b: its tag is still id 7 (the same pixels), a's still id 1.
  w.setPushedObject(1);
  const cv::Mat swapped = tagged.render(w);
  cv::absdiff(after, swapped, diff);
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey & (disc(plain, Vec2(1.2, 0.6), 12) | disc(plain, Vec2(0.0, 0.0), 12))), 0)
      << "each object keeps its own tag whichever is pushed";
}
