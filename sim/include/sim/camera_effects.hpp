#pragma once
// What a real (cheap) camera does to the overhead view, as options of the
// renderer: uneven light, photon (shot) noise, motion blur of moving bodies
// over the exposure, JPEG compression. Every effect is off by default, so a
// RenderParams{} renders exactly as before; cheapIpCamera() is the level of a
// cheap IP camera, which sim-server's stream uses by default.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace cp::sim {

struct CameraEffects {
  /// s, exposure time: moving bodies are rendered at sub-frame poses spread
  /// over the exposure (centred on the frame's instant, so the blurred tag
  /// stays centred on the true pose) and averaged. 0 = no motion blur.
  double exposure_time = 0.0;
  /// Most sub-frames per frame (enough for ~0.5 px of motion each).
  int max_subframes = 16;
  /// Photon noise: a pixel of grey level I gets Gaussian noise of variance
  /// shot_noise * I (grey levels), on top of RenderParams::noise_sigma's
  /// read noise. 0 = none.
  double shot_noise = 0.0;
  /// 0..1: the light falls linearly by this fraction across the image (one
  /// side lit, the other in shade) along light_direction.
  double light_gradient = 0.0;
  /// rad, image direction in which the light falls (0 = towards the right,
  /// pi/2 = towards the bottom).
  double light_direction = 0.0;
  /// 0..1: brightness lost at the image corners (quadratic in the distance
  /// from the centre).
  double vignetting = 0.0;
  /// 1..100: the frame goes through a JPEG encode and decode at this
  /// quality. 0 = off.
  int jpeg_quality = 0;

  bool any() const {
    return exposure_time > 0.0 || shot_noise > 0.0 || light_gradient > 0.0 || vignetting > 0.0 || jpeg_quality > 0;
  }
  bool lit() const { return light_gradient > 0.0 || vignetting > 0.0; }

  /// A cheap IP camera: 1/60 s exposure, photon noise, light falling by 30 %
  /// across the room plus 15 % vignetting, JPEG quality 70.
  static CameraEffects cheapIpCamera();
};

/// Throws cp::InputError naming the field when a value is out of range.
void validate(const CameraEffects& e);

/// Brightness factor of the light at pixel (u, v) of a width x height image.
double lightGain(const CameraEffects& e, int width, int height, double u, double v);

/// Photon noise (variance shot_noise * I) for a stream of 8-bit frames.
/// Drawing a normal per pixel per frame costs more than rendering, so unit
/// normals for two frames are drawn once (seeded) and each frame uses a
/// window of them at a seeded random offset: every frame's noise is Gaussian
/// and frames differ.
class ShotNoise {
 public:
  void apply(cv::Mat& img, double shot_noise, std::uint64_t seed, std::uint64_t frame);

 private:
  std::vector<std::int16_t> pool_;  // unit normals x kScale
  std::uint64_t pool_seed_ = 0;
};

/// The image after a JPEG encode and decode at `quality` (1..100).
cv::Mat jpegRoundTrip(const cv::Mat& img, int quality);

}  // namespace cp::sim
