#pragma once
// The pieces both ray-tracing renderers (overhead, onboard) share: a ray
// sample, the object's solids (prisms and cylinders) and their ray
// intersections, the side shading, the per-pixel loop that supersamples only
// where a pixel's corner samples disagree, and the frame's finish (blur,
// seeded read noise, photon noise, JPEG).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.hpp"
#include "sim/camera_effects.hpp"
#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"

namespace cp::sim::render {

using Vec3 = Eigen::Vector3d;
using Colour = std::array<float, 3>;  // BGR

/// One ray sample: its colour and which surface it came from (pixels whose
/// corner samples agree on both are uniform and not supersampled).
struct Sample {
  Colour bgr{0, 0, 0};
  int key = -1;  ///< -1: nothing was hit (the pixel's current colour shows)
  bool sameAs(const Sample& o) const { return key == o.key && bgr == o.bgr; }
};

inline Colour toColour(const std::array<double, 3>& c) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

/// floor() without the libm call (the march and the checker call it for
/// every ray); |x| < 2^31.
inline int floorInt(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i ? 1 : 0);
}

/// The floor's colour at world point p: params.floor_bgr with the faint
/// checker of params.floor_tile (texture for the eye and the detector).
inline Colour tiledFloor(const RenderParams& params, const Vec2& p) {
  Colour c = toColour(params.floor_bgr);
  if (params.floor_tile <= 0.0) return c;
  const double tx = p.x() / params.floor_tile, ty = p.y() / params.floor_tile;
  if (!(std::abs(tx) < 1e9 && std::abs(ty) < 1e9)) return c;  // at the horizon
  const float delta = ((floorInt(tx) + floorInt(ty)) & 1) ? 6.0f : -6.0f;
  for (float& v : c) v += delta;
  return c;
}

inline Colour scaled(const Colour& c, double f) {
  return {static_cast<float>(c[0] * f), static_cast<float>(c[1] * f), static_cast<float>(c[2] * f)};
}

/// A convex vertical prism (polygon footprint, 0 <= z <= height) in the world.
struct Prism {
  std::vector<Vec2> vertices;  ///< CCW, world
  double height = 0.0;
  /// Unit outward normal of edge i (vertices i -> i + 1); filled by
  /// placeObjectSolids (or computed in intersect when empty).
  std::vector<Vec2> normals;
};

/// A vertical cylinder standing on the floor.
struct Cylinder {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  double height = 0.0;
};

enum class Face { None, Top, Side };

struct RayHit {
  double s = std::numeric_limits<double>::infinity();
  Face face = Face::None;
  Vec3 point = Vec3::Zero();
  Vec2 normal = Vec2::Zero();  ///< side faces
  int index = 0;               ///< side faces of a prism: which edge
};

/// The unit outward normal of the CCW edge a -> b.
Vec2 edgeNormal(const Vec2& a, const Vec2& b);
/// First hit of the ray o + s d (s > 0) with the prism (Cyrus-Beck); none
/// when the ray starts inside.
RayHit intersect(const Prism& p, const Vec3& o, const Vec3& d);
/// First hit with the cylinder's side or (from above) its top.
RayHit intersect(const Cylinder& c, const Vec3& o, const Vec3& d);

/// Brightness of a vertical face with this outward normal under the fixed light.
double sideShade(const Vec2& normal);

/// The object's footprint parts at `pose` as solids of `height`.
void placeObjectSolids(const ObjectSpec& spec, const Pose2& pose, double height, std::vector<Prism>& prisms,
                       std::vector<Cylinder>& cylinders);

/// Renders `roi` of `img` (8UC3): `corner(x, y)` is the sample at pixel
/// corner (x - 0.5, y - 0.5) (a caller may have its rays tabulated there),
/// `sample(u, v)` one anywhere. A pixel whose four corner samples agree takes
/// their colour, others are supersampled params.supersampling^2 times, or at
/// most 2 x 2 times when none of its corners is `fine(sample)` (an edge
/// where sub-pixel accuracy does not matter, unlike a tag's). Samples that
/// miss (key -1) show the pixel's current colour. The light of
/// params.effects falls on the samples. Two rows of corners are kept.
template <typename CornerFn, typename SampleFn, typename FineFn>
void renderRegionCorners(cv::Mat& img, const cv::Rect& roi, const CornerFn& corner, const SampleFn& sample,
                         const RenderParams& params, const FineFn& fine) {
  if (roi.width <= 0 || roi.height <= 0) return;
  const int S_fine = std::clamp(params.supersampling, 1, 8);
  const int S_coarse = std::min(S_fine, 2);
  const bool lit = params.effects.lit();
  const std::size_t n = static_cast<std::size_t>(roi.width) + 1;
  std::vector<Sample> upper(n), lower(n);
  for (std::size_t i = 0; i < n; ++i) lower[i] = corner(roi.x + static_cast<int>(i), roi.y);
  for (int j = 0; j < roi.height; ++j) {
    upper.swap(lower);
    for (std::size_t i = 0; i < n; ++i) lower[i] = corner(roi.x + static_cast<int>(i), roi.y + j + 1);
    cv::Vec3b* row = img.ptr<cv::Vec3b>(roi.y + j);
    for (int i = 0; i < roi.width; ++i) {
      const Sample& a = upper[i];
      const Sample& b = upper[i + 1];
      const Sample& c = lower[i];
      const Sample& d = lower[i + 1];
      const bool uniform = a.sameAs(b) && a.sameAs(c) && a.sameAs(d);
      cv::Vec3b& px = row[roi.x + i];
      // The light falls on the scene (samples); pixels kept from a
      // background image are lit already.
      const float g =
          lit ? static_cast<float>(lightGain(params.effects, img.cols, img.rows, roi.x + i, roi.y + j)) : 1.0f;
      if (uniform) {
        if (a.key == -1) continue;  // the background stays
        px = cv::Vec3b(cv::saturate_cast<uchar>(a.bgr[0] * g), cv::saturate_cast<uchar>(a.bgr[1] * g),
                       cv::saturate_cast<uchar>(a.bgr[2] * g));
        continue;
      }
      const int S = fine(a) || fine(b) || fine(c) || fine(d) ? S_fine : S_coarse;
      double acc[3] = {0, 0, 0};
      for (int sj = 0; sj < S; ++sj)
        for (int si = 0; si < S; ++si) {
          const Sample s = sample(roi.x + i - 0.5 + (si + 0.5) / S, roi.y + j - 0.5 + (sj + 0.5) / S);
          for (int ch = 0; ch < 3; ++ch) acc[ch] += s.key == -1 ? px[ch] : s.bgr[ch] * g;
        }
      for (int ch = 0; ch < 3; ++ch) px[ch] = cv::saturate_cast<uchar>(acc[ch] / (S * S));
    }
  }
}

/// The same with every sample from `sample(u, v)`.
template <typename SampleFn, typename FineFn>
void renderRegion(cv::Mat& img, const cv::Rect& roi, const SampleFn& sample, const RenderParams& params,
                  const FineFn& fine) {
  renderRegionCorners(
      img, roi, [&sample](int x, int y) { return sample(x - 0.5, y - 0.5); }, sample, params, fine);
}

/// The same, every pixel that is not uniform supersampled fully.
template <typename SampleFn>
void renderRegion(cv::Mat& img, const cv::Rect& roi, const SampleFn& sample, const RenderParams& params) {
  renderRegion(img, roi, sample, params, [](const Sample&) { return true; });
}

/// What happens to a clean frame in the camera: Gaussian blur, photon noise,
/// seeded read noise, JPEG (as RenderParams and its effects say). Frame k of
/// one finisher uses the seed and k, so a renderer's frames are reproducible
/// and differ from each other.
class FrameFinisher {
 public:
  cv::Mat finish(const cv::Mat& clean, const RenderParams& params);

 private:
  void addNoise(cv::Mat& img, const RenderParams& params);
  std::uint64_t frame_ = 0;
  std::vector<std::int16_t> noise_pool_;
  ShotNoise shot_noise_;
};

}  // namespace cp::sim::render
