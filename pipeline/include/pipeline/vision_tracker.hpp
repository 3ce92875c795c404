#pragma once
// The cameras in the loop, each optional, one state estimate for both:
//   overhead: tag detection -> floor-plane poses -> object footprint (radius
//     and the tag-to-centre offset, once, against the background);
//   onboard (a camera on the robot, onboard_view.hpp): face / top tag ->
//     the object relative to the robot; anchors in view -> the robot's pose;
// -> perception's StateEstimator (fused with odometry, each frame at its own
// stamp) -> the tick's estimates with their ages; and, in the overhead
// camera, the movers without tags (foreground blobs that are neither the
// robot nor the object, tracked with a velocity: TickState::movers.movers).
// Also draws the operator's overlay, since it owns the camera geometry.
#include <memory>
#include <optional>
#include <vector>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "perception/background_model.hpp"
#include "perception/camera_model.hpp"
#include "perception/floor_pose.hpp"
#include "perception/frame_check.hpp"
#include "perception/mover_detector.hpp"
#include "perception/mover_tracker.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/detection_screen.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_prediction.hpp"
#include "perception/tag_tracker.hpp"
#include "perception/tag_layout.hpp"
#include "perception/perception_config.hpp"
#include "pipeline/onboard_view.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tick_state.hpp"

namespace cp::pipeline {

struct VisionParams {
  perception::PerceptionConfig perception;  ///< the scene's perception: section
  double robot_radius = 0.23;
  double fallback_object_radius = 0.15;   ///< when the footprint is not trustworthy
  std::optional<double> configured_object_radius;  ///< scene object.radius (not auto)
};

/// The overhead camera: its intrinsics and, when known, its pose over the floor.
struct OverheadCameraSpec {
  CameraIntrinsics intrinsics;
  std::optional<perception::FloorCalibration> floor;  ///< absent: from the anchors of the first frame that shows them
};

class VisionTracker {
 public:
  /// The overhead camera alone. `floor` absent: estimated from the anchors
  /// of the first frame that shows them.
  VisionTracker(const CameraIntrinsics& intrinsics, const perception::TagLayout& layout,
                std::optional<perception::FloorCalibration> floor, const VisionParams& params);
  /// Either camera or both (at least one).
  VisionTracker(const perception::TagLayout& layout, const VisionParams& params,
                std::optional<OverheadCameraSpec> overhead, std::optional<OnboardCameraSpec> onboard);
  ~VisionTracker();

  bool hasOverhead() const { return camera_.has_value(); }
  bool hasOnboard() const { return onboard_ != nullptr; }

  /// The scene without robot and object, for the footprint segmentation
  /// (handed on to the shadows).
  void setBackground(const cv::Mat& frame);

  /// Another tracker (typically of one of this tracker's cameras alone) fed
  /// the very same frames and odometry as this one: each overhead frame goes
  /// to a shadow with an overhead camera, each onboard frame to one with an
  /// onboard camera. Its estimates reach no tick; read them with its
  /// refresh(). So the fused estimate and each camera's own are compared on
  /// one trajectory (tests/pipeline/test_fused_push.cpp). Not owned; must
  /// outlive this tracker's updates.
  void addShadow(VisionTracker& shadow) { shadows_.push_back(&shadow); }

  /// Wheel odometry [x, y, phi, ...] (Robotino /data/odometry) measured at `stamp`.
  void addOdometry(double stamp, const std::array<double, 7>& odometry);
  /// Feeds one overhead frame taken at `stamp` and fills `out` with the fused
  /// estimates (and their ages) at time `now`, and the detect and estimate
  /// stage times. Without an overhead camera: the onboard camera's frame.
  void update(const cv::Mat& frame, double stamp, double now, TickState& out);
  /// Feeds one frame of the camera on the robot (requires hasOnboard()).
  void updateOnboard(const cv::Mat& frame, double stamp, double now, TickState& out);
  /// No new frame: the estimates at `now` (their ages keep growing).
  void refresh(double now, TickState& out) const;

  /// Corridor, path, target, robot and object discs, push/relocate vectors
  /// and the skill's numbers, drawn onto the camera image.
  void drawOverlay(cv::Mat& frame, const Corridor* corridor, const TickState& state,
                   const control::SkillOutput* out) const;

  bool floorKnown() const { return floor_.has_value(); }
  const perception::FloorCalibration& floor() const { return *floor_; }
  /// Frames processed, of either camera.
  int framesProcessed() const { return frames_ + (onboard_ ? onboard_->framesProcessed() : 0); }
  /// Frames refused by the frame check (too small, too large, wrong size for the camera).
  int framesRefused() const { return refused_; }
  /// Detections the screen refused (low margin, unknown id, wrong size or height).
  /// (overhead camera; zeros without one).
  const perception::ScreenCounters& refusedDetections() const;
  /// The counts above for summary.json, with `source_dropped` frames the
  /// frame source refused before they reached the tracker.
  PerceptionCounts counts(long source_dropped) const;

 private:
  /// Pixel of a world point in the overlay's camera (overhead, or onboard at
  /// the robot's estimate `robot`).
  bool project(const Vec2& world, double height, const Pose2& robot, cv::Point& px) const;
  void adoptFloor(const perception::FloorCalibration& floor);
  void updateOverhead(const cv::Mat& frame, double stamp, double now, TickState& out);
  /// The frame's movers: blobs that are neither the robot nor the object
  /// where the estimate puts them at the frame's stamp, into the tracker.
  void updateMovers(const cv::Mat& frame, double stamp);

  std::optional<perception::CameraModel> camera_;  ///< the overhead camera, if any
  perception::TagLayout layout_;
  std::optional<perception::FloorCalibration> floor_;
  Eigen::Isometry3d T_camera_world_ = Eigen::Isometry3d::Identity();  ///< floor_'s inverse, for the overlay
  std::unique_ptr<perception::OverheadPoseEstimator> estimator_;
  std::unique_ptr<perception::TagDetector> detector_;    ///< whole-frame search, until the floor is known
  std::unique_ptr<perception::TagTracker> tag_tracker_;  ///< full-resolution regions around the predicted tags, after
  std::unique_ptr<perception::DetectionScreen> screen_;
  std::unique_ptr<OnboardView> onboard_;
  std::vector<VisionTracker*> shadows_;
  perception::BackgroundModel background_;
  VisionParams params_;
  perception::StateEstimator state_;
  std::vector<perception::ObjectFootprint> footprints_;  // trustworthy views so far
  bool footprint_done_ = false;
  std::unique_ptr<perception::MoverDetector> mover_detector_;  ///< once the floor is known
  std::unique_ptr<perception::MoverTracker> mover_tracker_;
  bool background_given_ = false;  ///< else the mover detector learns one from the frames
  perception::FrameLimits limits_;
  int frames_ = 0, refused_ = 0;
};

/// The scene's cameras (overhead: intrinsics, floor.yaml or anchors;
/// onboard: intrinsics, on_robot), tags and perception settings.
std::unique_ptr<VisionTracker> makeVisionTracker(const Scene& scene);

}  // namespace cp::pipeline
