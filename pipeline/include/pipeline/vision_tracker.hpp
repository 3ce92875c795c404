#pragma once
// The overhead camera in the loop: tag detection -> floor-plane poses ->
// object footprint (radius and the tag-to-centre offset, once, against the
// background) -> perception's StateEstimator (fused with odometry) -> the
// tick's estimates with their ages. Also draws the
// operator's overlay, since it owns the camera geometry.
#include <memory>
#include <optional>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "perception/background_model.hpp"
#include "perception/camera_model.hpp"
#include "perception/floor_pose.hpp"
#include "perception/frame_check.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/detection_screen.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_prediction.hpp"
#include "perception/tag_tracker.hpp"
#include "perception/tag_layout.hpp"
#include "perception/perception_config.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tick_state.hpp"

namespace cp::pipeline {

struct VisionParams {
  perception::PerceptionConfig perception;  ///< the scene's perception: section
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

  /// Wheel odometry [x, y, phi, ...] (Robotino /data/odometry) measured at `stamp`.
  void addOdometry(double stamp, const std::array<double, 7>& odometry);
  /// Feeds one frame taken at `stamp` and fills `out` with the fused
  /// estimates (and their ages) at time `now`, and the detect and estimate
  /// stage times.
  void update(const cv::Mat& frame, double stamp, double now, TickState& out);
  /// No new frame: the estimates at `now` (their ages keep growing).
  void refresh(double now, TickState& out) const;

  /// Corridor, path, target, robot and object discs, push/relocate vectors
  /// and the skill's numbers, drawn onto the camera image.
  void drawOverlay(cv::Mat& frame, const Corridor* corridor, const TickState& state,
                   const control::SkillOutput* out) const;

  bool floorKnown() const { return floor_.has_value(); }
  const perception::FloorCalibration& floor() const { return *floor_; }
  int framesProcessed() const { return frames_; }
  /// Frames refused by the frame check (too small, too large, wrong size for the camera).
  int framesRefused() const { return refused_; }
  /// Detections the screen refused (low margin, unknown id, wrong size or height).
  const perception::ScreenCounters& refusedDetections() const { return screen_.counters(); }
  /// The counts above for summary.json, with `source_dropped` frames the
  /// frame source refused before they reached the tracker.
  PerceptionCounts counts(long source_dropped) const;

 private:
  bool project(const Vec2& world, double height, cv::Point& px) const;
  void adoptFloor(const perception::FloorCalibration& floor);

  perception::CameraModel camera_;
  perception::TagLayout layout_;
  std::optional<perception::FloorCalibration> floor_;
  Eigen::Isometry3d T_camera_world_ = Eigen::Isometry3d::Identity();  ///< floor_'s inverse, for the overlay
  std::unique_ptr<perception::OverheadPoseEstimator> estimator_;
  perception::TagDetector detector_;    ///< whole-frame search, until the floor is known
  perception::TagTracker tag_tracker_;  ///< full-resolution regions around the predicted tags, after
  perception::DetectionScreen screen_;
  perception::BackgroundModel background_;
  VisionParams params_;
  perception::StateEstimator state_;
  bool footprint_done_ = false;
  perception::FrameLimits limits_;
  int frames_ = 0, refused_ = 0;
};

/// The scene's camera (intrinsics, floor.yaml or anchors), tags and perception settings.
std::unique_ptr<VisionTracker> makeVisionTracker(const Scene& scene);

}  // namespace cp::pipeline
