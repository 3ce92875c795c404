#include "synthetic_scene.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "perception/camera_model.hpp"

namespace cp::perception::test {

Eigen::Isometry3d lookDown(double x, double y, double height, double tilt) {
  Eigen::Matrix3d R;
  R << 0, -1, 0,  //
      -1, 0, 0,   //
      0, 0, -1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, height);
  return T;
}

Eigen::Isometry3d faceUpTag(double x, double y, double z, double yaw) {
  Eigen::Matrix3d r0;
  r0 << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r0;
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

cp::CameraIntrinsics testCamera(bool distorted, int width, int height) {
  cp::CameraIntrinsics c = cp::CameraIntrinsics::fromFov(width, height, 70.0 * M_PI / 180.0);
  c.name = "synthetic";
  if (distorted) c.D = {-0.25, 0.08, 1e-3, -5e-4, 0.0};
  return c;
}

std::vector<cp::Vec2> discFootprint(const cp::Vec2& centre, double radius, int n) {
  std::vector<cp::Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    out.push_back(centre + radius * cp::Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

std::vector<cp::Vec2> placeFootprint(const std::vector<cp::Vec2>& body, const cp::Pose2& pose) {
  std::vector<cp::Vec2> out;
  for (const auto& p : body) out.push_back(pose.transformToWorld(p));
  return out;
}

namespace {

struct IdealCamera {
  Eigen::Matrix3d K;
  Eigen::Isometry3d T_camera_world;
  cv::Point2f project(const Eigen::Vector3d& w) const {
    const Eigen::Vector3d p = K * (T_camera_world * w);
    return {static_cast<float>(p.x() / p.z()), static_cast<float>(p.y() / p.z())};
  }
};

void drawPrism(cv::Mat& img, const IdealCamera& cam, const SynthPrism& prism) {
  const std::size_t n = prism.footprint.size();
  const cv::Scalar side = prism.colour * 0.8;
  // Side walls first, then the top face (always in front for a camera above).
  for (std::size_t i = 0; i < n; ++i) {
    const cp::Vec2& a = prism.footprint[i];
    const cp::Vec2& b = prism.footprint[(i + 1) % n];
    std::vector<cv::Point> quad;
    for (const auto& w : {Eigen::Vector3d(a.x(), a.y(), 0), Eigen::Vector3d(b.x(), b.y(), 0),
                          Eigen::Vector3d(b.x(), b.y(), prism.height), Eigen::Vector3d(a.x(), a.y(), prism.height)}) {
      const cv::Point2f p = cam.project(w);
      quad.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
    }
    cv::fillConvexPoly(img, quad, side, cv::LINE_AA, 4);
  }
  std::vector<cv::Point> top;
  for (const auto& f : prism.footprint) {
    const cv::Point2f p = cam.project(Eigen::Vector3d(f.x(), f.y(), prism.height));
    top.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  }
  std::vector<std::vector<cv::Point>> polys{top};
  cv::fillPoly(img, polys, prism.colour, cv::LINE_AA, 4);
}

void drawTag(cv::Mat& img, const IdealCamera& cam, const SynthTag& tag, const TagFamilyHandle& family) {
  constexpr int kUpscale = 8;  // nearest-neighbour upscale so linear warping keeps cells sharp
  const cv::Mat bits = family.bitmap(tag.id);
  cv::Mat big, big_bgr;
  cv::resize(bits, big, cv::Size(), kUpscale, kUpscale, cv::INTER_NEAREST);
  cv::cvtColor(big, big_bgr, cv::COLOR_GRAY2BGR);
  const double W = family.totalWidth(), B = family.widthAtBorder();
  const double cell = tag.size / B;
  // Bitmap pixel (col, row) -> tag plane metres (x right, y top).
  Eigen::Matrix3d A;
  A << cell / kUpscale, 0, (0.5 / kUpscale - W / 2) * cell,  //
      0, -cell / kUpscale, -(0.5 / kUpscale - W / 2) * cell,  //
      0, 0, 1;
  const Eigen::Isometry3d T_ct = cam.T_camera_world * tag.T_world_tag;
  Eigen::Matrix3d Rt;
  Rt.col(0) = T_ct.linear().col(0);
  Rt.col(1) = T_ct.linear().col(1);
  Rt.col(2) = T_ct.translation();
  Eigen::Matrix3d H = cam.K * Rt * A;
  // Warp only into the tag's bounding box.
  std::vector<cv::Point2f> outline;
  for (const auto& c : {cv::Point2f(0, 0), cv::Point2f(big.cols, 0), cv::Point2f(big.cols, big.rows),
                        cv::Point2f(0, big.rows)}) {
    const Eigen::Vector3d p = H * Eigen::Vector3d(c.x - 0.5, c.y - 0.5, 1);
    outline.emplace_back(static_cast<float>(p.x() / p.z()), static_cast<float>(p.y() / p.z()));
  }
  const cv::Rect box = cv::boundingRect(outline) & cv::Rect(0, 0, img.cols, img.rows);
  if (box.empty()) return;
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = -box.x;
  shift(1, 2) = -box.y;
  H = shift * H;
  cv::Mat Hcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv.at<double>(r, c) = H(r, c);
  cv::Mat roi = img(box);
  cv::warpPerspective(big_bgr, roi, Hcv, roi.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
}

}  // namespace

cv::Mat renderScene(const SynthScene& scene, const TagFamilyHandle& family) {
  const int S = std::max(1, scene.supersample);
  const auto& in = scene.intrinsics;
  IdealCamera cam;
  cam.K << S * in.fx(), 0, S * in.cx() + 0.5 * (S - 1),  //
      0, S * in.fy(), S * in.cy() + 0.5 * (S - 1),       //
      0, 0, 1;
  cam.T_camera_world = scene.T_world_camera.inverse();
  cv::Mat big(in.height * S, in.width * S, CV_8UC3, scene.floor);
  for (const auto& p : scene.prisms) drawPrism(big, cam, p);
  for (const auto& t : scene.tags) drawTag(big, cam, t, family);
  cv::Mat ideal;
  cv::resize(big, ideal, cv::Size(in.width, in.height), 0, 0, cv::INTER_AREA);
  cv::Mat out = ideal;
  if (in.hasDistortion()) {
    // Each distorted output pixel samples the ideal image at its undistorted
    // position. The maps depend on the intrinsics only: cache the last one.
    static std::vector<double> cached_key;
    static cv::Mat mapx, mapy;
    std::vector<double> key(in.K.begin(), in.K.end());
    key.insert(key.end(), in.D.begin(), in.D.end());
    key.push_back(in.width);
    key.push_back(in.height);
    if (key != cached_key) {
      const CameraModel model(in);
      std::vector<cv::Point2d> px;
      px.reserve(static_cast<std::size_t>(in.width * in.height));
      for (int v = 0; v < in.height; ++v)
        for (int u = 0; u < in.width; ++u) px.emplace_back(u, v);
      const auto und = model.undistortPixels(px);
      mapx.create(in.height, in.width, CV_32F);
      mapy.create(in.height, in.width, CV_32F);
      for (int v = 0; v < in.height; ++v)
        for (int u = 0; u < in.width; ++u) {
          const auto& p = und[static_cast<std::size_t>(v * in.width + u)];
          mapx.at<float>(v, u) = static_cast<float>(p.x);
          mapy.at<float>(v, u) = static_cast<float>(p.y);
        }
      cached_key = key;
    }
    cv::remap(ideal, out, mapx, mapy, cv::INTER_LINEAR, cv::BORDER_CONSTANT, scene.floor);
  }
  if (scene.noise_sigma > 0) {
    cv::Mat noise(out.size(), CV_16SC3);
    cv::RNG rng(scene.noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, scene.noise_sigma);
    cv::Mat tmp;
    out.convertTo(tmp, CV_16SC3);
    tmp += noise;
    tmp.convertTo(out, CV_8UC3);
  }
  return out;
}

}  // namespace cp::perception::test
