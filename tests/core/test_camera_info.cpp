#include <gtest/gtest.h>

#include <fstream>

#include "core/camera_info.hpp"
#include "core/errors.hpp"

using namespace cp;

TEST(CameraInfo, RoundTripsThroughRosYaml) {
  CameraIntrinsics c = CameraIntrinsics::fromFov(1280, 720, 1.2);
  c.D = {-0.1, 0.02, 0.001, -0.002, 0.0};
  const auto f = std::filesystem::temp_directory_path() / "cp_cam_rt.yaml";
  saveCameraIntrinsics(c, f);
  const CameraIntrinsics r = loadCameraIntrinsics(f);
  EXPECT_EQ(r.width, 1280);
  EXPECT_EQ(r.height, 720);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r.K[i], c.K[i], 1e-9);
  ASSERT_EQ(r.D.size(), 5u);
  EXPECT_NEAR(r.D[0], -0.1, 1e-12);
  EXPECT_TRUE(r.hasDistortion());
}

TEST(CameraInfo, ReadsOpenCvFileStorage) {
  const auto f = std::filesystem::temp_directory_path() / "cp_cam_cv.yaml";
  std::ofstream(f) << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                      "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
                      "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
                      "   data: [ 0., 0., 0., 0., 0. ]\n";
  const CameraIntrinsics r = loadCameraIntrinsics(f);
  EXPECT_DOUBLE_EQ(r.fx(), 500.0);
  EXPECT_DOUBLE_EQ(r.cy(), 240.0);
  EXPECT_FALSE(r.hasDistortion());
}

TEST(CameraInfo, BadFilesNameTheKey) {
  const auto f = std::filesystem::temp_directory_path() / "cp_cam_bad.yaml";
  std::ofstream(f) << "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [1, 2]}\n";
  try {
    loadCameraIntrinsics(f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_matrix.data"), std::string::npos) << e.what();
  }
}
