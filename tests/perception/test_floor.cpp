// Tag layout loading, floor.yaml I/O and the camera pose from anchors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "core/errors.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_layout.hpp"
#include "fixtures/synthetic_scene.hpp"
#include "temp_dir.hpp"

namespace cp::perception {
namespace {

namespace fs = std::filesystem;

// This process's folder, removed when its tests are done (temp_dir.hpp).
fs::path tempDir() { return cp::test::processTempDir("perception"); }

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path p = tempDir() / name;
  std::ofstream(p) << text;
  return p;
}

TagLayout layoutFrom(const std::string& yaml) {
  return loadTagLayout(YamlReader(YAML::Load(yaml), "scene.yaml", "tags"));
}

const char* kDefaultTags = R"(
family: tag36h11
robot:  {id: 0, size: 0.16, height: 0.30}
object: {id: 1, size: 0.10, height: 0.20}
anchors:
  - {id: 10, size: 0.16, x: -0.6, y: 1.0, yaw: 0.0}
  - {id: 11, size: 0.16, x: 0.6, y: 1.0, yaw: 1.57}
  - {id: 12, size: 0.16, x: 0.6, y: -0.9, yaw: 3.1}
  - {id: 13, size: 0.16, x: -0.6, y: -0.9, yaw: -1.0}
)";

TEST(TagLayout, LoadsTheDefaultSceneTags) {
  const TagLayout l = layoutFrom(kDefaultTags);
  EXPECT_EQ(l.family, "tag36h11");
  EXPECT_EQ(l.robot.id, 0);
  EXPECT_DOUBLE_EQ(l.robot.height, 0.30);
  EXPECT_DOUBLE_EQ(l.object.size, 0.10);
  ASSERT_EQ(l.anchors.size(), 4u);
  EXPECT_DOUBLE_EQ(l.anchors[1].yaw, 1.57);
  ASSERT_NE(l.findAnchor(12), nullptr);
  EXPECT_EQ(l.findAnchor(99), nullptr);
}

void expectErrorMentions(const std::string& yaml, const std::string& what) {
  try {
    layoutFrom(yaml);
    FAIL() << "no exception for: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.yaml"), std::string::npos) << e.what();
  }
}

TEST(TagLayout, BadValuesNameFileAndKey) {
  expectErrorMentions("robot: {id: 0, size: 0.16}\n", "tags.object");
  expectErrorMentions("robot: {id: 0, size: -1}\nobject: {id: 1, size: 0.1}\n", "tags.robot.size");
  expectErrorMentions("robot: {id: 0, size: 0.1}\nobject: {id: 0, size: 0.1}\n", "tags.object.id");
  expectErrorMentions("family: nope\nrobot: {id: 0, size: 0.1}\nobject: {id: 1, size: 0.1}\n", "nope");
  expectErrorMentions("robot: {id: 0, size: 0.1, offset: [1]}\nobject: {id: 1, size: 0.1}\n", "tags.robot.offset");
  expectErrorMentions(
      "robot: {id: 0, size: 0.1}\nobject: {id: 1, size: 0.1}\nanchors:\n  - {id: 0, size: 0.1, x: 0, y: 0}\n",
      "tags.anchors[0].id");
}

TEST(FloorCalibrationFile, RoundTripsAndNeverLeavesATempFile) {
  FloorCalibration c;
  c.T_world_camera = test::lookDown(1.0, -2.0, 3.0, 0.1);
  c.reprojection_error_px = 0.42;
  c.anchor_ids = {10, 11};
  const fs::path f = tempDir() / "floor.yaml";
  saveFloorCalibration(c, f);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
  const FloorCalibration r = loadFloorCalibration(f);
  EXPECT_LT((r.T_world_camera.matrix() - c.T_world_camera.matrix()).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(r.reprojection_error_px, 0.42);
  EXPECT_EQ(r.anchor_ids, (std::vector<int>{10, 11}));
}

TEST(FloorCalibrationFile, MissingOrMalformedFilesAreInputErrors) {
  EXPECT_THROW(loadFloorCalibration(tempDir() / "does_not_exist.yaml"), InputError);
  const auto check = [](const std::string& text, const std::string& what) {
    const fs::path f = writeFile("bad_floor.yaml", text);
    try {
      loadFloorCalibration(f);
      FAIL() << "no exception for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad_floor.yaml"), std::string::npos) << e.what();
    }
  };
  check("reprojection_error_px: 1\n", "T_world_camera");
  check("T_world_camera: {data: [1, 0, 0]}\n", "16 numbers");
  check("T_world_camera: {data: [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\n", "rotation");
  check("T_world_camera: {data: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}\n", "last row");
  check("T_world_camera: {data: [a, b]}\n", "T_world_camera");
  check("T_world_camera: [1, 2\n", "malformed");
  // Finite and in range: a camera 1e308 m away, a NaN entry, a huge error.
  check("T_world_camera: {data: [1,0,0,1e308, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\n", "translation");
  check("T_world_camera: {data: [1,0,0,.nan, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\n", "T_world_camera.data");
  check("T_world_camera: {data: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}\nreprojection_error_px: 1e308\n",
        "reprojection_error_px");
}

TEST(FloorCalibrationFile, UnwritablePathIsAnInputError) {
  FloorCalibration c;
  EXPECT_THROW(saveFloorCalibration(c, "/nonexistent_dir_cp/floor.yaml"), InputError);
}

class FloorFromAnchors : public ::testing::TestWithParam<bool> {};

TEST_P(FloorFromAnchors, RecoversTheCameraPoseWithinACentimetre) {
  const TagLayout layout = layoutFrom(kDefaultTags);
  test::SynthScene s;
  s.intrinsics = test::testCamera(GetParam());
  s.T_world_camera = test::lookDown(0.05, 0.02, 3.0, 0.08);
  for (const auto& a : layout.anchors) s.tags.push_back({a.id, a.size, anchorPose(a)});
  const TagFamilyHandle fam(layout.family);
  const cv::Mat img = test::renderScene(s, fam);
  if (std::getenv("CP_DUMP")) cv::imwrite("/tmp/floor_" + std::to_string(GetParam()) + ".png", img);
  const auto dets = TagDetector(DetectorParams{}).detect(img);
  ASSERT_EQ(dets.size(), 4u);
  const CameraModel cam(s.intrinsics);
  const FloorCalibration c = estimateFloorFromAnchors(dets, layout, cam);
  const double pos_err = (c.T_world_camera.translation() - s.T_world_camera.translation()).norm();
  const double rot_err_deg =
      Eigen::AngleAxisd(c.T_world_camera.linear().transpose() * s.T_world_camera.linear()).angle() * 180 / M_PI;
  std::printf("distorted=%d camera position error %.4f m, rotation %.3f deg, reprojection %.3f px\n", GetParam(),
              pos_err, rot_err_deg, c.reprojection_error_px);
  EXPECT_LT(pos_err, 0.01);
  EXPECT_LT(rot_err_deg, 0.5);
  EXPECT_LT(c.reprojection_error_px, 1.0);
  EXPECT_EQ(c.anchor_ids.size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutDistortion, FloorFromAnchors, ::testing::Bool());

TEST(FloorFromAnchorsErrors, NoAnchorInViewIsAnInputError) {
  const TagLayout layout = layoutFrom(kDefaultTags);
  const CameraModel cam(test::testCamera(false));
  TagDetection robot_only;
  robot_only.id = 0;
  robot_only.family = "tag36h11";
  EXPECT_THROW(estimateFloorFromAnchors({}, layout, cam), InputError);
  EXPECT_THROW(estimateFloorFromAnchors({robot_only}, layout, cam), InputError);
}

}  // namespace
}  // namespace cp::perception
