#include "perception/object_footprint.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace cp::perception {
namespace {

ObjectFootprint fallback(const cp::Vec2& tag_centre, double radius, std::string reason) {
  ObjectFootprint f;
  f.trustworthy = false;
  f.reason = std::move(reason);
  f.centre = tag_centre;
  f.radius = radius;
  return f;
}

/// The difference image between pixel centres, bilinearly; -1 outside.
/// The raster's cells are finer than a pixel, so the nearest pixel would put
/// every edge on a pixel boundary, and a compressed frame's edge pixel that
/// lands on the other side of the threshold would move the edge (and the
/// bounding circle) by a whole pixel: 5 mm on the embedded scene. Between
/// pixel centres the edge moves with the grey levels instead.
double bilinear(const cv::Mat& img, const cv::Point2d& p) {
  if (!(p.x >= 0.0 && p.y >= 0.0 && p.x <= img.cols - 1.0 && p.y <= img.rows - 1.0)) return -1.0;
  const int u = std::min(static_cast<int>(p.x), img.cols - 2), v = std::min(static_cast<int>(p.y), img.rows - 2);
  const double fx = p.x - u, fy = p.y - v;
  const auto at = [&](int du, int dv) { return static_cast<double>(img.at<uint8_t>(v + dv, u + du)); };
  return (1 - fy) * ((1 - fx) * at(0, 0) + fx * at(1, 0)) + fy * ((1 - fx) * at(0, 1) + fx * at(1, 1));
}

}  // namespace

cp::Vec2 ObjectFootprint::centreFromTag(const cp::Vec2& tag_centre, double tag_yaw) const {
  const double c = std::cos(tag_yaw), s = std::sin(tag_yaw);
  return tag_centre + cp::Vec2(c * offset_tag.x() - s * offset_tag.y(), s * offset_tag.x() + c * offset_tag.y());
}

ObjectFootprint estimateObjectFootprint(const cv::Mat& frame, const BackgroundModel& background,
                                        const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                                        const cp::Vec2& tag_centre, double tag_yaw, double top_height,
                                        const RobotSilhouette& robot, double fallback_radius,
                                        const FootprintParams& params) {
  if (!(params.resolution > 0) || !(params.search_radius > params.resolution))
    throw InputError("footprint: resolution must be > 0 and below search_radius");
  if (!background.ready()) return fallback(tag_centre, fallback_radius, "no background model");
  if (frame.empty()) return fallback(tag_centre, fallback_radius, "empty frame");
  const cv::Mat diff = background.difference(frame);
  const double threshold = background.threshold();

  // Raster in the top-face plane: cell (col, row) centre = tag + (col - c0, row - c0) * res.
  const int half = static_cast<int>(std::ceil(params.search_radius / params.resolution));
  const int n = 2 * half + 1;
  const double res = params.resolution;
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  std::vector<cv::Point3d> pts;
  pts.reserve(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const Eigen::Vector3d w(tag_centre.x() + (c - half) * res, tag_centre.y() + (r - half) * res, top_height);
      const Eigen::Vector3d pc = T_camera_world * w;
      pts.emplace_back(pc.x(), pc.y(), pc.z());
    }
  const std::vector<cv::Point2d> px = camera.project(pts);
  cv::Mat region(n, n, CV_8U, cv::Scalar(0));
  cv::Mat inside_circle(n, n, CV_8U, cv::Scalar(0));
  cv::circle(inside_circle, {half, half}, half, cv::Scalar(255), cv::FILLED);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * n + c);
      if (pts[i].z <= 0) continue;
      if (inside_circle.at<uint8_t>(r, c) && bilinear(diff, px[i]) > threshold) region.at<uint8_t>(r, c) = 255;
    }

  // The robot's silhouette in this plane: its points at height z project onto
  // the plane scaled about the camera's nadir by (H - top) / (H - z).
  const Eigen::Vector3d cam = T_world_camera.translation();
  const double H = cam.z();
  if (!(H > top_height)) return fallback(tag_centre, fallback_radius, "camera is not above the object's top");
  cv::Mat robot_mask(n, n, CV_8U, cv::Scalar(0));
  if (robot.known) {
    // All of the body from the floor up: its walls below the top plane show
    // in the image too.
    for (const PlaneDisc& d : robotSilhouetteInPlane(robot, cam, top_height, 0.0, params.robot_margin)) {
      const cv::Point pc(static_cast<int>(std::lround((d.centre.x() - tag_centre.x()) / res)) + half,
                         static_cast<int>(std::lround((d.centre.y() - tag_centre.y()) / res)) + half);
      cv::circle(robot_mask, pc, static_cast<int>(std::ceil(d.radius / res)), cv::Scalar(255), cv::FILLED);
    }
    region.setTo(0, robot_mask);
  }
  if (params.open_radius_cells > 0) {
    const int k = 2 * params.open_radius_cells + 1;
    cv::morphologyEx(region, region, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  }

  // The connected region under the tag.
  cv::Mat labels;
  const int count = cv::connectedComponents(region, labels, 8, CV_32S);
  if (count <= 1) return fallback(tag_centre, fallback_radius, "no foreground around the object's tag");
  std::vector<int> votes(static_cast<std::size_t>(count), 0);
  const int tag_cells = 3;
  for (int r = half - tag_cells; r <= half + tag_cells; ++r)
    for (int c = half - tag_cells; c <= half + tag_cells; ++c) ++votes[static_cast<std::size_t>(labels.at<int>(r, c))];
  votes[0] = 0;
  const int label = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  if (votes[static_cast<std::size_t>(label)] == 0)
    return fallback(tag_centre, fallback_radius, "the object's tag is not in the foreground");
  cv::Mat object = (labels == label);
  // Seen from above the object is one region without holes; the holes are
  // pixels that match the floor by chance: the grey edges between a tag's
  // black and white cells. Left in, they cut the side-wall test's segments
  // below and drop much of the top face (the embedded scene's box kept 26 %
  // of its bounding circle instead of 64 %), so they are filled first. The
  // bounding circle is unchanged by it: it rests on the outer contour only.
  {
    std::vector<std::vector<cv::Point>> outer;
    cv::findContours(object.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(object, outer, -1, cv::Scalar(255), cv::FILLED);
  }

  // Leak tests before the side-wall correction, on the raw region.
  cv::Mat rim;
  cv::circle(rim = cv::Mat::zeros(n, n, CV_8U), {half, half}, half, cv::Scalar(255), 2);
  if (cv::countNonZero(object & rim) > 0)
    return fallback(tag_centre, fallback_radius, "segmented region reaches the search radius (leak into clutter?)");
  if (robot.known) {
    cv::Mat grown;
    cv::dilate(object, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    if (cv::countNonZero(grown & robot_mask) > 0)
      return fallback(tag_centre, fallback_radius, "object touches the robot in the image (may be occluded)");
  }

  // Remove the visible side walls. A wall point at height z projects onto the
  // top plane at nadir + s * (q - nadir), s = (H - top) / (H - z) in [k, 1],
  // k = (H - top) / H: the region is the top face swept by that scaling. Keep
  // a cell only if its whole scaled segment towards the nadir is in the
  // region (the exact inverse for a convex top face, and a close one for
  // mildly concave faces).
  const cp::Vec2 nadir_cells((cam.x() - tag_centre.x()) / res + half, (cam.y() - tag_centre.y()) / res + half);
  const double k_scale = (H - top_height) / H;
  cv::Mat top_face = cv::Mat::zeros(n, n, CV_8U);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      if (!object.at<uint8_t>(r, c)) continue;
      const cp::Vec2 p(c, r);
      const cp::Vec2 span = (p - nadir_cells) * (1.0 - k_scale);  // from p to its k-scaled image
      const int steps = static_cast<int>(std::ceil(span.norm()));
      bool keep = true;
      for (int i = 1; i <= steps && keep; ++i) {
        const cp::Vec2 q = p - span * (static_cast<double>(i) / steps);
        const int qc = static_cast<int>(std::lround(q.x())), qr = static_cast<int>(std::lround(q.y()));
        keep = qc >= 0 && qr >= 0 && qc < n && qr < n && object.at<uint8_t>(qr, qc);
      }
      if (keep) top_face.at<uint8_t>(r, c) = 255;
    }
  object = top_face;

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(object, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<cv::Point2f> all;
  for (const auto& c : contours) all.insert(all.end(), c.begin(), c.end());
  if (all.size() < 3) return fallback(tag_centre, fallback_radius, "region vanished after the side-wall correction");
  cv::Point2f mc;
  float mr = 0;
  cv::minEnclosingCircle(all, mc, mr);
  ObjectFootprint f;
  // Contour points are cell centres; the region's edge lies half a cell out.
  f.radius = (mr + 0.5) * res;
  f.centre = tag_centre + cp::Vec2((mc.x - half) * res, (mc.y - half) * res);
  f.region_cells = cv::countNonZero(object);
  f.fill = f.region_cells * res * res / (M_PI * f.radius * f.radius);
  f.offset_world = f.centre - tag_centre;
  const double c = std::cos(tag_yaw), s = std::sin(tag_yaw);
  f.offset_tag = {c * f.offset_world.x() + s * f.offset_world.y(), -s * f.offset_world.x() + c * f.offset_world.y()};
  if (f.fill < params.min_fill) {
    ObjectFootprint fb = fallback(tag_centre, fallback_radius, "segmented region too thin for an object");
    fb.fill = f.fill;
    return fb;
  }
  if (f.radius >= params.search_radius)
    return fallback(tag_centre, fallback_radius, "bounding circle as large as the search radius");
  f.trustworthy = true;
  f.reason = "segmented footprint";
  return f;
}

ObjectFootprint medianFootprint(const std::vector<ObjectFootprint>& estimates) {
  if (estimates.empty()) throw InputError("footprint: no estimates to take the median of");
  const auto median = [&](auto member) {
    std::vector<double> v;
    for (const ObjectFootprint& f : estimates) v.push_back(member(f));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  ObjectFootprint m = estimates.back();
  m.radius = median([](const ObjectFootprint& f) { return f.radius; });
  m.offset_tag = {median([](const ObjectFootprint& f) { return f.offset_tag.x(); }),
                  median([](const ObjectFootprint& f) { return f.offset_tag.y(); })};
  m.fill = median([](const ObjectFootprint& f) { return f.fill; });
  return m;
}

}  // namespace cp::perception
