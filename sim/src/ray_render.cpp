#include "ray_render.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cp::sim::render {

Vec2 edgeNormal(const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  return Vec2(e.y(), -e.x()).normalized();  // outward for CCW
}

RayHit intersect(const Prism& p, const Vec3& o, const Vec3& d) {
  double s_in = 0.0, s_out = std::numeric_limits<double>::infinity();
  Face face = Face::None;
  Vec2 normal = Vec2::Zero();
  int index = 0;
  // Clips the ray by the half-space n . x <= k, given den = n . d and
  // num = k - n . o.
  auto clip = [&](double den, double num, Face f, const Vec2& n2, int i) {
    if (den == 0.0) return num >= 0.0;
    const double t = num / den;
    if (den < 0.0) {
      if (t > s_in) {
        s_in = t;
        face = f;
        normal = n2;
        index = i;
      }
    } else {
      s_out = std::min(s_out, t);
    }
    return s_in <= s_out;
  };
  RayHit hit;
  if (!clip(d.z(), p.height - o.z(), Face::Top, Vec2::Zero(), -1)) return hit;  // n = +z, k = height
  if (!clip(-d.z(), o.z(), Face::Side, Vec2::Zero(), -1)) return hit;           // n = -z, k = 0
  const std::size_t n = p.vertices.size();
  const bool cached = p.normals.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = p.vertices[i];
    const Vec2 out = cached ? p.normals[i] : edgeNormal(a, p.vertices[(i + 1) % n]);
    // Vertical planes: the dot products are 2-D.
    const double den = out.x() * d.x() + out.y() * d.y(), num = out.dot(a) - (out.x() * o.x() + out.y() * o.y());
    if (!clip(den, num, Face::Side, out, static_cast<int>(i))) return hit;
  }
  if (face == Face::None) return hit;  // ray starts inside
  hit.s = s_in;
  hit.face = face;
  hit.point = o + s_in * d;
  hit.normal = normal;
  hit.index = index;
  return hit;
}

RayHit intersect(const Cylinder& c, const Vec3& o, const Vec3& d) {
  RayHit hit;
  if (o.z() > c.height && d.z() < 0.0) {
    const double s = (c.height - o.z()) / d.z();
    const Vec3 p = o + s * d;
    if ((p.head<2>() - c.centre).squaredNorm() <= c.radius * c.radius) {
      hit.s = s;
      hit.face = Face::Top;
      hit.point = p;
      return hit;
    }
  }
  const Vec2 oo = o.head<2>() - c.centre;
  const Vec2 dd = d.head<2>();
  const double a = dd.squaredNorm();
  if (a < 1e-18) return hit;
  const double b = 2.0 * oo.dot(dd), cc = oo.squaredNorm() - c.radius * c.radius;
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return hit;
  const double s = (-b - std::sqrt(disc)) / (2.0 * a);
  if (s <= 0.0) return hit;
  const Vec3 p = o + s * d;
  if (p.z() < 0.0 || p.z() > c.height) return hit;
  hit.s = s;
  hit.face = Face::Side;
  hit.point = p;
  hit.normal = (p.head<2>() - c.centre) / c.radius;
  return hit;
}

double sideShade(const Vec2& normal) {
  const Vec2 light = Vec2(0.6, 0.8);
  return 0.55 + 0.3 * std::max(0.0, normal.dot(light));
}

void placeObjectSolids(const ObjectSpec& spec, const Pose2& pose, double height, std::vector<Prism>& prisms,
                       std::vector<Cylinder>& cylinders) {
  prisms.clear();
  cylinders.clear();
  for (const ObjectPart& part : spec.parts) {
    if (part.kind == ObjectPart::Kind::Circle) {
      cylinders.push_back(Cylinder{pose.transformToWorld(part.centre), part.radius, height});
    } else {
      Prism p;
      p.height = height;
      for (const Vec2& v : part.vertices) p.vertices.push_back(pose.transformToWorld(v));
      for (std::size_t i = 0; i < p.vertices.size(); ++i)
        p.normals.push_back(edgeNormal(p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]));
      prisms.push_back(std::move(p));
    }
  }
}

// Pixel noise: drawing 3 normals per pixel per frame costs more than the
// whole rendering, so one pool of two frames' worth is drawn once (seeded)
// and each frame adds a window of it at a seeded random offset. Every
// frame's noise is white and Gaussian; frames differ.
void FrameFinisher::addNoise(cv::Mat& img, const RenderParams& params) {
  const std::size_t n = img.total() * 3;
  if (noise_pool_.size() != 2 * n) {
    cv::Mat pool(1, static_cast<int>(2 * n), CV_16SC1);
    cv::RNG rng(params.seed * 0x9E3779B97F4A7C15ULL + 1);
    rng.fill(pool, cv::RNG::NORMAL, 0.0, params.noise_sigma);
    noise_pool_.assign(pool.ptr<std::int16_t>(), pool.ptr<std::int16_t>() + 2 * n);
  }
  cv::RNG pick(params.seed * 0xD1B54A32D192ED03ULL + frame_);
  const std::size_t offset = static_cast<std::size_t>(pick.uniform(0, static_cast<int>(n)));
  const std::int16_t* noise = noise_pool_.data() + offset;
  for (int y = 0; y < img.rows; ++y) {
    std::uint8_t* row = img.ptr<std::uint8_t>(y);
    const std::size_t base = static_cast<std::size_t>(y) * img.cols * 3;
    for (int x = 0; x < img.cols * 3; ++x) {
      const int v = row[x] + noise[base + x];
      row[x] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
    }
  }
}

cv::Mat FrameFinisher::finish(const cv::Mat& clean, const RenderParams& params) {
  cv::Mat out;
  if (params.blur_sigma > 0.0)
    cv::GaussianBlur(clean, out, cv::Size(0, 0), params.blur_sigma, params.blur_sigma, cv::BORDER_REPLICATE);
  else
    out = clean.clone();
  ++frame_;
  if (params.effects.shot_noise > 0.0) shot_noise_.apply(out, params.effects.shot_noise, params.seed, frame_);
  if (params.noise_sigma > 0.0) addNoise(out, params);
  if (params.effects.jpeg_quality > 0) out = jpegRoundTrip(out, params.effects.jpeg_quality);
  return out;
}

}  // namespace cp::sim::render
