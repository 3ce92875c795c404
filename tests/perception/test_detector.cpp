// Detector, family, camera model and single-tag pose on exact synthetic frames.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/errors.hpp"
#include "perception/camera_model.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_pose.hpp"
#include "fixtures/synthetic_scene.hpp"

namespace cp::perception {
namespace {

using test::faceUpTag;
using test::lookDown;

TEST(TagDetector, UnknownFamilyIsAnInputErrorNamingIt) {
  DetectorParams p;
  p.family = "tag99h99";
  try {
    TagDetector d(p);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tag99h99"), std::string::npos) << e.what();
  }
}

TEST(TagDetector, BadParametersAreInputErrors) {
  DetectorParams p;
  p.decimate = 0.5f;
  EXPECT_THROW(TagDetector{p}, InputError);
  p = DetectorParams{};
  p.threads = 0;
  EXPECT_THROW(TagDetector{p}, InputError);
}

TEST(TagDetector, EmptyAndBlankFramesGiveNoDetections) {
  TagDetector d(DetectorParams{});
  EXPECT_TRUE(d.detect(cv::Mat()).empty());
  EXPECT_TRUE(d.detect(cv::Mat(720, 1280, CV_8UC1, cv::Scalar(128))).empty());
  EXPECT_THROW(d.detect(cv::Mat(10, 10, CV_32FC1)), InputError);
}

TEST(TagDetector, FindsRenderedTagsWithLibapriltagCornerOrder) {
  test::SynthScene s;
  s.intrinsics = test::testCamera(false);
  s.T_world_camera = lookDown(0, 0, 3.0);
  s.tags.push_back({0, 0.16, faceUpTag(0.3, 0.2, 0.3, 0.0)});
  s.tags.push_back({1, 0.10, faceUpTag(-0.4, -0.5, 0.2, 1.0)});
  const TagFamilyHandle fam("tag36h11");
  const cv::Mat img = test::renderScene(s, fam);
  TagDetector det(DetectorParams{});
  const auto dets = det.detect(img);
  ASSERT_EQ(dets.size(), 2u);
  const TagDetection& t0 = dets[0].id == 0 ? dets[0] : dets[1];
  EXPECT_EQ(t0.family, "tag36h11");
  EXPECT_EQ(t0.hamming, 0);
  // Tag 0 has yaw 0: its top points to world +x = image up (v decreasing),
  // so corners 3 (top-left) and 0 (bottom-left) differ by -v.
  const cp::Vec2 up = t0.corners[3] - t0.corners[0];
  EXPECT_LT(up.y(), -10.0);
  EXPECT_NEAR(up.x(), 0.0, 1.0);
  const cp::Vec2 right = t0.corners[1] - t0.corners[0];
  EXPECT_GT(right.x(), 10.0);
  // Gray input works the same.
  cv::Mat gray;
  cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(det.detect(gray).size(), 2u);
}

TEST(TagDetector, EveryShippedFamilyConstructs) {
  for (const auto& f : supportedTagFamilies()) {
    DetectorParams p;
    p.family = f;
    p.max_bits_corrected = 0;  // the name -> family mapping is under test, not the decoder tables
    EXPECT_NO_THROW(TagDetector{p}) << f;
  }
}

TEST(CameraModel, UndistortInvertsProjectionAcrossTheImage) {
  const CameraModel cam(test::testCamera(true));
  double worst = 0;
  for (double x = -1.1; x <= 1.1; x += 0.1)
    for (double y = -0.6; y <= 0.6; y += 0.1) {
      const auto px = cam.project({cv::Point3d(x, y, 1.0)});
      const cv::Point2d ideal = cam.undistortPixel(px[0]);
      const cv::Point2d expect(cam.intrinsics().fx() * x + cam.intrinsics().cx(),
                               cam.intrinsics().fy() * y + cam.intrinsics().cy());
      worst = std::max(worst, cv::norm(ideal - expect));
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(CameraModel, RejectsUnusableIntrinsics) {
  CameraIntrinsics c = test::testCamera(false);
  c.K[0] = 0;
  EXPECT_THROW(CameraModel{c}, InputError);
  c = test::testCamera(false);
  c.width = 0;
  EXPECT_THROW(CameraModel{c}, InputError);
}

class TagPoseTest : public ::testing::TestWithParam<bool> {};

TEST_P(TagPoseTest, PnPAndPlaneIntersectionRecoverARenderedTag) {
  const bool distorted = GetParam();
  test::SynthScene s;
  s.intrinsics = test::testCamera(distorted);
  s.T_world_camera = lookDown(0.1, -0.1, 3.0, 0.05);
  const Eigen::Isometry3d T_world_tag = faceUpTag(0.8, 0.5, 0.3, 0.7);
  s.tags.push_back({0, 0.16, T_world_tag});
  const TagFamilyHandle fam("tag36h11");
  const cv::Mat img = test::renderScene(s, fam);
  const auto dets = TagDetector(DetectorParams{}).detect(img);
  ASSERT_EQ(dets.size(), 1u);
  const CameraModel cam(s.intrinsics);
  // The detector's corners against the exact projection of the true corners.
  cp::Vec2 mean_offset = cp::Vec2::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigen::Vector3d pc = s.T_world_camera.inverse() * T_world_tag * tagCornersInTagFrame(0.16)[k];
    const cv::Point2d truth = cam.project({cv::Point3d(pc.x(), pc.y(), pc.z())})[0];
    const cv::Point2d d = openCvPixel(dets[0].corners[k]) - truth;
    mean_offset += 0.25 * cp::Vec2(d.x, d.y);
  }
  std::printf("mean corner offset (detected - true): %.3f %.3f px\n", mean_offset.x(), mean_offset.y());
  EXPECT_LT(mean_offset.norm(), 0.2);
  const Eigen::Isometry3d T_ct = estimateTagPose(dets[0], 0.16, cam);
  const Eigen::Isometry3d T_wt = s.T_world_camera * T_ct;
  const double pnp_err = (T_wt.translation() - T_world_tag.translation()).norm();
  const double pnp_normal_deg =
      std::acos(std::clamp(T_wt.linear().col(2).dot(Eigen::Vector3d::UnitZ()), -1.0, 1.0)) * 180 / M_PI;
  const PlanarTag pt = locateTagOnPlane(dets[0], cam, s.T_world_camera, 0.3, 0.16);
  ASSERT_TRUE(pt.valid);
  const double plane_err = (pt.center - T_world_tag.translation().head<2>()).norm();
  const double yaw_err_deg = std::abs(std::remainder(pt.yaw - 0.7, 2 * M_PI)) * 180 / M_PI;
  std::printf("distorted=%d pnp position error %.4f m, normal %.2f deg; plane: %.4f m, yaw %.3f deg, size %.4f\n",
              distorted, pnp_err, pnp_normal_deg, plane_err, yaw_err_deg, pt.size_error);
  EXPECT_LT(pnp_err, 0.03);
  EXPECT_LT(pnp_normal_deg, 5.0);
  EXPECT_LT(plane_err, 0.005);
  EXPECT_LT(yaw_err_deg, 0.5);
  EXPECT_LT(std::abs(pt.size_error), 0.02);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutDistortion, TagPoseTest, ::testing::Bool());

}  // namespace
}  // namespace cp::perception
