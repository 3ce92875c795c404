#pragma once
// The overhead camera in the loop: tag detection -> floor-plane poses ->
// object footprint (radius and the tag-to-centre offset, once, against the
// background) -> the tick's estimates with their ages. Also draws the
// operator's overlay, since it owns the camera geometry.
#include <memory>
#include <optional>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "perception/background_model.hpp"
#include "perception/camera_model.hpp"
#include "perception/floor_pose.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"
#include "tick_state.hpp"

namespace cp::app {

struct VisionParams {
  perception::DetectorParams detector;
  double robot_radius = 0.23;
  double fallback_object_radius = 0.15;   ///< when the footprint is not trustworthy
  std::optional<double> configured_object_radius;  ///< scene object.radius (not auto)
};

class VisionTracker {
 public:
  /// `floor` absent: estimated from the anchors of the first frame that shows them.
  VisionTracker(const CameraIntrinsics& intrinsics, const perception::TagLayout& layout,
                std::optional<perception::FloorCalibration> floor, const VisionParams& params);

  /// The scene without robot and object, for the footprint segmentation.
  void setBackground(const cv::Mat& frame) { background_.setBackground(frame); }

  /// Updates `out` (robot / object estimates and ages) from one frame at time t.
  void update(const cv::Mat& frame, double t, TickState& out);

  /// Corridor, path, target, robot and object discs, push/relocate vectors
  /// and the skill's numbers, drawn onto the camera image.
  void drawOverlay(cv::Mat& frame, const Corridor* corridor, const TickState& state,
                   const control::SkillOutput* out) const;

  bool floorKnown() const { return floor_.has_value(); }
  const perception::FloorCalibration& floor() const { return *floor_; }
  int framesProcessed() const { return frames_; }

 private:
  bool project(const Vec2& world, double height, cv::Point& px) const;

  perception::CameraModel camera_;
  perception::TagLayout layout_;
  std::optional<perception::FloorCalibration> floor_;
  std::unique_ptr<perception::OverheadPoseEstimator> estimator_;
  perception::TagDetector detector_;
  perception::BackgroundModel background_;
  VisionParams params_;
  std::optional<perception::ObjectFootprint> footprint_;
  double last_robot_t_ = -1.0, last_object_t_ = -1.0;
  int frames_ = 0;
};

}  // namespace cp::app
