#include "core/camera_info.hpp"

#include <cmath>
#include <string>

#include "core/atomic_file.hpp"
#include "core/config.hpp"

namespace cp {

bool CameraIntrinsics::hasDistortion() const {
  for (double d : D)
    if (d != 0.0) return true;
  return false;
}

CameraIntrinsics CameraIntrinsics::fromFov(int width, int height, double hfov_rad) {
  CameraIntrinsics c;
  c.width = width;
  c.height = height;
  const double f = 0.5 * width / std::tan(0.5 * hfov_rad);
  c.K = {f, 0, 0.5 * width, 0, f, 0.5 * height, 0, 0, 1};
  c.D = {0, 0, 0, 0, 0};
  return c;
}

namespace {
std::vector<double> matrixData(const YamlReader& r, const std::string& key, std::size_t expect_min) {
  const YamlReader m = r.child(key);
  auto data = m.get<std::vector<double>>("data");
  if (data.size() < expect_min) m.fail("data", "expected at least " + std::to_string(expect_min) + " numbers");
  for (double v : data)
    if (!std::isfinite(v)) m.fail("data", "contains a non-finite number");
  return data;
}
}  // namespace

CameraIntrinsics loadCameraIntrinsics(const std::filesystem::path& file) {
  const YamlReader r = YamlReader::fromFile(file);
  CameraIntrinsics c;
  c.width = r.get<int>("image_width");
  c.height = r.get<int>("image_height");
  if (c.width <= 0) r.fail("image_width", "must be > 0");
  if (c.height <= 0) r.fail("image_height", "must be > 0");
  c.name = r.get<std::string>("camera_name", "camera");
  const auto k = matrixData(r, "camera_matrix", 9);
  std::copy(k.begin(), k.begin() + 9, c.K.begin());
  if (!(c.fx() > 0.0) || !(c.fy() > 0.0)) r.fail("camera_matrix", "focal lengths must be > 0");
  c.distortion_model = r.get<std::string>("distortion_model", "plumb_bob");
  if (c.distortion_model != "plumb_bob" && c.distortion_model != "rational_polynomial")
    r.fail("distortion_model", "unsupported model '" + c.distortion_model + "' (plumb_bob or rational_polynomial)");
  if (r.has("distortion_coefficients")) c.D = matrixData(r, "distortion_coefficients", 0);
  return c;
}

void saveCameraIntrinsics(const CameraIntrinsics& c, const std::filesystem::path& file) {
  YAML::Emitter e;
  auto matrix = [&](const char* name, int rows, int cols, const std::vector<double>& data) {
    e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "rows" << YAML::Value << rows << YAML::Key << "cols" << YAML::Value << cols;
    e << YAML::Key << "data" << YAML::Value << YAML::Flow << data << YAML::EndMap;
  };
  e << YAML::BeginMap;
  e << YAML::Key << "image_width" << YAML::Value << c.width;
  e << YAML::Key << "image_height" << YAML::Value << c.height;
  e << YAML::Key << "camera_name" << YAML::Value << c.name;
  matrix("camera_matrix", 3, 3, std::vector<double>(c.K.begin(), c.K.end()));
  e << YAML::Key << "distortion_model" << YAML::Value << c.distortion_model;
  matrix("distortion_coefficients", 1, static_cast<int>(c.D.size()), c.D);
  matrix("rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  matrix("projection_matrix", 3, 4, {c.K[0], c.K[1], c.K[2], 0, c.K[3], c.K[4], c.K[5], 0, 0, 0, 1, 0});
  e << YAML::EndMap;
  writeFileAtomically(file, std::string(e.c_str()) + "\n");
}

}  // namespace cp
