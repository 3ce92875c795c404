#include "calib/floor_calibration.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <map>

#include "core/errors.hpp"
#include "perception/tag_pose.hpp"

namespace cp::calib {

struct FloorCalibrator::Accumulator {
  struct Sum {
    std::array<Vec2, 4> corners{Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
    Vec2 center = Vec2::Zero();
    int frames = 0;
  };
  std::map<int, Sum> anchors;                 // by id
  std::vector<Eigen::Vector3d> frame_positions;  // camera position per frame (where its own estimate worked)
  int frames_used = 0;                           // frames with at least one anchor
  int frames_seen = 0;
};

FloorCalibrator::FloorCalibrator(perception::TagLayout layout, const CameraIntrinsics& intrinsics,
                                 FloorCalibParams params)
    : layout_(std::move(layout)), camera_(intrinsics), params_(std::move(params)), acc_(std::make_unique<Accumulator>()) {
  if (layout_.anchors.empty())
    throw InputError("tags.anchors: the scene has no anchor tags; the floor calibration needs at least one tag "
                     "lying on the floor at a known pose (3 or more, spread out, for a good result)");
  params_.detector.family = layout_.family;
  detector_ = std::make_unique<perception::TagDetector>(params_.detector);
}

FloorCalibrator::~FloorCalibrator() = default;

bool FloorCalibrator::enoughFrames() const {
  return acc_->frames_used >= params_.max_frames;
}

int FloorCalibrator::addFrame(const cv::Mat& frame, const std::string& source) {
  const auto& in = camera_.intrinsics();
  if (frame.empty()) throw InputError(source + ": empty or unreadable image");
  if (frame.cols != in.width || frame.rows != in.height)
    throw InputError(source + ": image is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                     " but the intrinsics are for " + std::to_string(in.width) + "x" + std::to_string(in.height));
  ++acc_->frames_seen;
  last_.clear();
  for (const auto& d : detector_->detect(frame)) {
    if (!layout_.findAnchor(d.id)) continue;
    if (d.hamming > params_.max_hamming || d.decision_margin < params_.min_decision_margin) continue;
    last_.push_back(d);
  }
  if (last_.empty()) return 0;
  ++acc_->frames_used;
  for (const auto& d : last_) {
    auto& s = acc_->anchors[d.id];
    for (std::size_t k = 0; k < 4; ++k) s.corners[k] += d.corners[k];
    s.center += d.center;
    ++s.frames;
  }
  // The per-frame pose only measures the spread (did the camera move?); a
  // frame whose own estimate fails still contributes its corners.
  try {
    const auto single = perception::estimateFloorFromAnchors(last_, layout_, camera_);
    acc_->frame_positions.push_back(single.T_world_camera.translation());
  } catch (const cv::Exception&) {
  } catch (const InputError&) {
  }
  return static_cast<int>(last_.size());
}

namespace {
/// RMS distance (px) between a detection's corners and the anchor's corners
/// projected through T_world_camera.
double anchorError(const perception::TagDetection& d, const perception::AnchorTag& a,
                   const perception::CameraModel& camera, const Eigen::Isometry3d& T_world_camera) {
  const Eigen::Isometry3d T_camera_tag = T_world_camera.inverse() * perception::anchorPose(a);
  std::vector<cv::Point3d> pts;
  for (const auto& c : perception::tagCornersInTagFrame(a.size)) {
    const Eigen::Vector3d p = T_camera_tag * c;
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  const auto px = camera.project(pts);
  double sq = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const cv::Point2d e = px[k] - perception::openCvPixel(d.corners[k]);
    sq += e.dot(e);
  }
  return std::sqrt(sq / 4.0);
}
}  // namespace

FloorResult FloorCalibrator::estimate() const {
  if (acc_->anchors.empty()) {
    std::string ids;
    for (const auto& a : layout_.anchors) ids += (ids.empty() ? "" : ", ") + std::to_string(a.id);
    throw InputError("no anchor tag (" + layout_.family + " ids " + ids + ") was found in any of the " +
                     std::to_string(acc_->frames_seen) +
                     " frames: are the anchors in view, large enough and lit, and is tags.family right?");
  }
  // Averaging corners (not poses) keeps one joint estimate over every corner.
  std::vector<perception::TagDetection> mean;
  for (const auto& [id, s] : acc_->anchors) {
    perception::TagDetection d;
    d.id = id;
    d.family = layout_.family;
    for (std::size_t k = 0; k < 4; ++k) d.corners[k] = s.corners[k] / s.frames;
    d.center = s.center / s.frames;
    mean.push_back(d);
  }
  FloorResult r;
  r.calibration = perception::estimateFloorFromAnchors(mean, layout_, camera_);
  r.frames_used = acc_->frames_used;
  r.frames_seen = acc_->frames_seen;

  for (std::size_t i = 0; i < mean.size(); ++i) {
    const perception::AnchorTag& a = *layout_.findAnchor(mean[i].id);
    AnchorReport rep{a.id, acc_->anchors.at(a.id).frames, anchorError(mean[i], a, camera_, r.calibration.T_world_camera),
                     0.0};
    if (mean.size() >= 3) {
      std::vector<perception::TagDetection> others = mean;
      others.erase(others.begin() + static_cast<long>(i));
      const auto pose = perception::estimateFloorFromAnchors(others, layout_, camera_);
      rep.leave_one_out_px = anchorError(mean[i], a, camera_, pose.T_world_camera);
    }
    r.anchors.push_back(rep);
  }
  for (const auto& a : layout_.anchors)
    if (!acc_->anchors.count(a.id)) r.missing_anchor_ids.push_back(a.id);

  if (!acc_->frame_positions.empty()) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : acc_->frame_positions) centre += p;
    centre /= static_cast<double>(acc_->frame_positions.size());
    for (const auto& p : acc_->frame_positions)
      r.position_spread_m = std::max(r.position_spread_m, (p - centre).norm());
  }

  char buf[256];
  if (r.anchors.size() < 3) {
    std::snprintf(buf, sizeof buf,
                  "only %zu anchor(s) seen: the pose rests on %zu corners close together; 3 or more anchors spread "
                  "over the floor give a far better result",
                  r.anchors.size(), 4 * r.anchors.size());
    r.warnings.emplace_back(buf);
  }
  if (!r.missing_anchor_ids.empty()) {
    std::string ids;
    for (int id : r.missing_anchor_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    r.warnings.push_back("scene anchors never seen: " + ids);
  }
  if (r.position_spread_m > params_.max_position_spread_m) {
    std::snprintf(buf, sizeof buf,
                  "the per-frame camera positions spread %.1f cm (limit %.1f cm): did the camera move?",
                  100.0 * r.position_spread_m, 100.0 * params_.max_position_spread_m);
    r.warnings.emplace_back(buf);
  }

  const double rms = r.calibration.reprojection_error_px;
  if (!std::isfinite(rms)) {
    r.refusal = "the pose estimate is not finite";
  } else if (rms > params_.max_reprojection_px) {
    std::snprintf(buf, sizeof buf, "RMS reprojection error %.2f px exceeds the limit of %.2f px (--max-error)", rms,
                  params_.max_reprojection_px);
    r.refusal = buf;
  }
  std::string bad_anchors;
  for (const auto& a : r.anchors)
    if (a.rms_px > params_.max_anchor_error_px) {
      std::snprintf(buf, sizeof buf, "%s%d (%.2f px)", bad_anchors.empty() ? "" : ", ", a.id, a.rms_px);
      bad_anchors += buf;
    }
  if (!bad_anchors.empty()) {
    std::snprintf(buf, sizeof buf, "anchors reprojecting more than %.2f px off: ", params_.max_anchor_error_px);
    r.refusal += (r.refusal.empty() ? "" : "; ") + std::string(buf) + bad_anchors;
  }
  if (!r.refusal.empty() && r.anchors.size() >= 3) {
    const auto worst = std::max_element(r.anchors.begin(), r.anchors.end(), [](const auto& x, const auto& y) {
      return x.leave_one_out_px < y.leave_one_out_px;
    });
    std::snprintf(buf, sizeof buf,
                  "; anchor %d disagrees most with the others (%.1f px off under the pose from the others): check "
                  "its x, y, yaw and size in the scene, and that it has not moved",
                  worst->id, worst->leave_one_out_px);
    r.refusal += buf;
  }
  return r;
}

namespace {
/// A world segment drawn through the lens (sampled, since distortion bends it);
/// samples behind the camera are skipped.
void drawWorldLine(cv::Mat& img, const perception::CameraModel& cam, const Eigen::Isometry3d& T_camera_world,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b, const cv::Scalar& colour) {
  constexpr int kSamples = 32;
  std::vector<cv::Point3d> pts;
  std::vector<bool> front;
  for (int i = 0; i <= kSamples; ++i) {
    const Eigen::Vector3d p = T_camera_world * (a + (b - a) * (static_cast<double>(i) / kSamples));
    pts.emplace_back(p.x(), p.y(), p.z());
    front.push_back(p.z() > 0.05);
  }
  const auto px = cam.project(pts);
  for (int i = 0; i < kSamples; ++i)
    if (front[static_cast<std::size_t>(i)] && front[static_cast<std::size_t>(i + 1)])
      cv::line(img, px[static_cast<std::size_t>(i)], px[static_cast<std::size_t>(i + 1)], colour, 3, cv::LINE_AA);
}
}  // namespace

cv::Mat FloorCalibrator::drawLive(const cv::Mat& frame) const {
  cv::Mat img;
  if (frame.channels() == 1) cv::cvtColor(frame, img, cv::COLOR_GRAY2BGR);
  else img = frame.clone();
  for (const auto& d : last_) {
    for (std::size_t k = 0; k < 4; ++k)
      cv::line(img, perception::openCvPixel(d.corners[k]), perception::openCvPixel(d.corners[(k + 1) % 4]),
               {0, 255, 0}, 2, cv::LINE_AA);
    cv::putText(img, "anchor " + std::to_string(d.id), perception::openCvPixel(d.center) + cv::Point2d(10, -10),
                cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 255, 255}, 2, cv::LINE_AA);
  }
  char text[96];
  std::snprintf(text, sizeof text, "%zu anchors in view, %d/%d frames", last_.size(), acc_->frames_used,
                params_.max_frames);
  cv::putText(img, text, {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {255, 255, 255}, 2, cv::LINE_AA);
  return img;
}

cv::Mat FloorCalibrator::drawResult(const cv::Mat& frame, const FloorResult& r) const {
  cv::Mat img;
  if (frame.channels() == 1) cv::cvtColor(frame, img, cv::COLOR_GRAY2BGR);
  else img = frame.clone();
  const Eigen::Isometry3d T_camera_world = r.calibration.T_world_camera.inverse();
  drawWorldLine(img, camera_, T_camera_world, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), {0, 0, 255});
  drawWorldLine(img, camera_, T_camera_world, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), {0, 200, 0});
  drawWorldLine(img, camera_, T_camera_world, Eigen::Vector3d::Zero(), 0.5 * Eigen::Vector3d::UnitZ(), {255, 0, 0});
  for (const auto& a : layout_.anchors) {
    const auto corners = perception::tagCornersInTagFrame(a.size);
    const Eigen::Isometry3d T_world_tag = perception::anchorPose(a);
    for (std::size_t k = 0; k < 4; ++k)
      drawWorldLine(img, camera_, T_camera_world, T_world_tag * corners[k], T_world_tag * corners[(k + 1) % 4],
                    {0, 0, 255});
    const Eigen::Vector3d c = T_camera_world * T_world_tag.translation();
    if (c.z() <= 0.05) continue;
    const auto px = camera_.project({cv::Point3d(c.x(), c.y(), c.z())});
    std::string label = "anchor " + std::to_string(a.id);
    for (const auto& rep : r.anchors)
      if (rep.id == a.id) {
        char buf[48];
        std::snprintf(buf, sizeof buf, " %.2f px", rep.rms_px);
        label += buf;
      }
    cv::putText(img, label, px[0] + cv::Point2d(10, -10), cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 3, cv::LINE_AA);
    cv::putText(img, label, px[0] + cv::Point2d(10, -10), cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 255, 255}, 1,
                cv::LINE_AA);
  }
  // Detected corners of the last frame, as libapriltag saw them.
  for (const auto& d : last_)
    for (const auto& c : d.corners) cv::circle(img, perception::openCvPixel(c), 3, {0, 255, 0}, 1, cv::LINE_AA);
  char text[160];
  std::snprintf(text, sizeof text, "reprojection %.2f px, %zu anchors, %d frames%s",
                r.calibration.reprojection_error_px, r.anchors.size(), r.frames_used,
                r.acceptable() ? "" : "  REFUSED");
  cv::putText(img, text, {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {0, 0, 0}, 4, cv::LINE_AA);
  cv::putText(img, text, {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {255, 255, 255}, 2, cv::LINE_AA);
  return img;
}

}  // namespace cp::calib
