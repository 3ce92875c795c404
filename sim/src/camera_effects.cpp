#include "sim/camera_effects.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace cp::sim {

CameraEffects CameraEffects::cheapIpCamera() {
  CameraEffects e;
  e.exposure_time = 1.0 / 60.0;
  e.shot_noise = 0.15;  // sigma ~5.9 grey levels on white paper, ~1.9 on black
  e.light_gradient = 0.30;
  e.light_direction = 0.5;
  e.vignetting = 0.15;
  e.jpeg_quality = 70;
  return e;
}

void validate(const CameraEffects& e) {
  auto fail = [](const std::string& what) { throw InputError("camera effects: " + what); };
  if (!(e.exposure_time >= 0.0) || !std::isfinite(e.exposure_time)) fail("exposure_time must be >= 0");
  if (e.max_subframes < 1 || e.max_subframes > 64) fail("max_subframes must be in 1..64");
  if (!(e.shot_noise >= 0.0) || !std::isfinite(e.shot_noise)) fail("shot_noise must be >= 0");
  if (!(e.light_gradient >= 0.0 && e.light_gradient < 1.0)) fail("light_gradient must be in [0, 1)");
  if (!std::isfinite(e.light_direction)) fail("light_direction must be finite");
  if (!(e.vignetting >= 0.0 && e.vignetting < 1.0)) fail("vignetting must be in [0, 1)");
  if (e.jpeg_quality < 0 || e.jpeg_quality > 100) fail("jpeg_quality must be in 0..100 (0 = off)");
}

double lightGain(const CameraEffects& e, int width, int height, double u, double v) {
  const double hw = 0.5 * width, hh = 0.5 * height;
  const double x = (u - hw) / hw, y = (v - hh) / hh;  // -1..1
  double g = 1.0;
  if (e.light_gradient > 0.0) {
    // Projection on the direction of the fall, normalised to 0..1 over the image.
    const double c = std::cos(e.light_direction), s = std::sin(e.light_direction);
    const double extent = std::abs(c) + std::abs(s);
    const double t = 0.5 * ((x * c + y * s) / extent + 1.0);
    g *= 1.0 - e.light_gradient * std::clamp(t, 0.0, 1.0);
  }
  if (e.vignetting > 0.0) g *= 1.0 - e.vignetting * std::min(1.0, 0.5 * (x * x + y * y));
  return g;
}

void ShotNoise::apply(cv::Mat& img, double shot_noise, std::uint64_t seed, std::uint64_t frame) {
  if (!(shot_noise > 0.0) || img.empty()) return;
  constexpr float kScale = 1024.0f;  // unit normals as int16: +-32 sigma
  const std::size_t n = img.total() * static_cast<std::size_t>(img.channels());
  if (pool_.size() != 2 * n || pool_seed_ != seed) {
    cv::Mat pool(1, static_cast<int>(2 * n), CV_16SC1);
    cv::RNG rng(seed * 0x9E3779B97F4A7C15ULL + 0x5107);
    rng.fill(pool, cv::RNG::NORMAL, 0.0, kScale);
    pool_.assign(pool.ptr<std::int16_t>(), pool.ptr<std::int16_t>() + 2 * n);
    pool_seed_ = seed;
  }
  cv::RNG pick(seed * 0xBF58476D1CE4E5B9ULL + frame);
  const std::int16_t* noise = pool_.data() + static_cast<std::size_t>(pick.uniform(0, static_cast<int>(n)));
  float sd[256];
  for (int i = 0; i < 256; ++i) sd[i] = static_cast<float>(std::sqrt(shot_noise * i)) / kScale;
  const int row_len = img.cols * img.channels();
  for (int y = 0; y < img.rows; ++y) {
    std::uint8_t* row = img.ptr<std::uint8_t>(y);
    const std::int16_t* nz = noise + static_cast<std::size_t>(y) * row_len;
    for (int x = 0; x < row_len; ++x) row[x] = cv::saturate_cast<std::uint8_t>(row[x] + sd[row[x]] * nz[x]);
  }
}

cv::Mat jpegRoundTrip(const cv::Mat& img, int quality) {
  std::vector<unsigned char> buf;
  cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, std::clamp(quality, 1, 100)});
  return cv::imdecode(buf, cv::IMREAD_UNCHANGED);
}

}  // namespace cp::sim
