#include "perception/detection_screen.hpp"

#include <cmath>
#include <limits>

#include "perception/tag_pose.hpp"

namespace cp::perception {

ScreenParams ScreenParams::from(const PoseEstimatorParams& p) {
  ScreenParams s;
  s.max_hamming = p.max_hamming;
  s.min_decision_margin = p.min_decision_margin;
  s.max_size_error = p.max_size_error;
  return s;
}

DetectionScreen::DetectionScreen(const TagLayout& layout, const CameraModel& camera, const ScreenParams& params)
    : layout_(layout), camera_(camera), params_(params) {}

std::optional<DetectionScreen::Nominal> DetectionScreen::nominal(const TagDetection& det) const {
  if (!det.family.empty() && det.family != layout_.family) return std::nullopt;
  if (det.id == layout_.robot.id) return Nominal{layout_.robot.size, layout_.robot.height};
  if (det.id == layout_.object.id) return Nominal{layout_.object.size, layout_.object.height};
  if (const AnchorTag* a = layout_.findAnchor(det.id)) return Nominal{a->size, 0.0};
  return std::nullopt;
}

double DetectionScreen::sizeError(const TagDetection& det) const {
  const auto n = nominal(det);
  if (!n || !T_frame_camera_) return std::numeric_limits<double>::quiet_NaN();
  const PlanarTag t = locateTagOnPlane(det, camera_, *T_frame_camera_, n->height, n->size);
  return t.valid ? t.size_error : std::numeric_limits<double>::quiet_NaN();
}

double DetectionScreen::impliedHeight(const TagDetection& det) const {
  const auto n = nominal(det);
  const double e = sizeError(det);
  if (!n || !std::isfinite(e) || e <= -1.0) return std::numeric_limits<double>::quiet_NaN();
  const double cz = T_frame_camera_->translation().z();
  return cz - (cz - n->height) / (1.0 + e);
}

bool DetectionScreen::accept(const TagDetection& det, std::string& reason) {
  reason.clear();
  const auto n = nominal(det);
  if (det.hamming > params_.max_hamming) {
    reason = "hamming";
    ++counters_.hamming;
  } else if (det.decision_margin < params_.min_decision_margin) {
    reason = "low_margin";
    ++counters_.low_margin;
  } else if (!n && params_.reject_unknown_ids) {
    reason = "unknown_id";
    ++counters_.unknown_id;
  } else if (n && T_frame_camera_) {
    const double e = sizeError(det);
    if (!std::isfinite(e) || std::abs(e) > params_.max_size_error) {
      reason = "wrong_size";
      ++counters_.wrong_size;
    } else if (std::abs(impliedHeight(det) - n->height) > params_.max_height_error) {
      reason = "wrong_height";
      ++counters_.wrong_height;
    }
  }
  if (reason.empty()) ++counters_.accepted;
  return reason.empty();
}

std::vector<TagDetection> DetectionScreen::filter(const std::vector<TagDetection>& dets) {
  std::vector<TagDetection> out;
  std::string reason;
  for (const TagDetection& d : dets)
    if (accept(d, reason)) out.push_back(d);
  return out;
}

}  // namespace cp::perception
