#pragma once
// The cameras in the loop, one state estimate for them all:
//   fixed cameras, any number (overhead or wall: a pose over the floor,
//     fixed_camera_view.hpp): tag detection -> floor-plane poses; a camera
//     looking down also gives the object's footprint (radius and the
//     tag-to-centre offset, once, against the background) and the movers
//     without tags (foreground blobs that are neither the robot nor the
//     object, tracked with a velocity: TickState::movers.movers);
//   at most one camera on the robot (onboard_view.hpp): face / top tag ->
//     the object relative to the robot; anchors in view -> the robot's pose;
// -> perception's StateEstimator (fused with odometry, each frame at its own
// stamp, whichever camera took it) -> the tick's estimates with their ages.
// Also draws the operator's overlay, since it owns the camera geometry.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/push_controller.hpp"
#include "core/corridor.hpp"
#include "perception/floor_pose.hpp"
#include "perception/state_estimator.hpp"
#include "perception/detection_screen.hpp"
#include "perception/tag_layout.hpp"
#include "perception/perception_config.hpp"
#include "pipeline/fixed_camera_view.hpp"
#include "pipeline/onboard_view.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tick_state.hpp"

namespace cp::pipeline {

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
  /// Any number of fixed cameras (overhead, wall; names unique) and the
  /// camera on the robot, if any: at least one camera in all.
  VisionTracker(const perception::TagLayout& layout, const VisionParams& params, std::vector<FixedCameraSpec> fixed,
                std::optional<OnboardCameraSpec> onboard);
  ~VisionTracker();

  /// At least one fixed camera (overhead or wall).
  bool hasOverhead() const { return !fixed_.empty(); }
  bool hasOnboard() const { return onboard_ != nullptr; }
  std::size_t fixedCameraCount() const { return fixed_.size(); }
  /// The index of the fixed camera named `name`, or -1.
  int fixedCameraIndex(const std::string& name) const;
  const FixedCameraView& fixedCamera(std::size_t i) const { return *fixed_.at(i); }

  /// The first fixed camera's scene without robot and object, for its
  /// footprint segmentation (handed on to the shadows' camera of its name).
  void setBackground(const cv::Mat& frame);
  /// Likewise for fixed camera `i`.
  void setBackground(std::size_t i, const cv::Mat& frame);

  /// Another tracker (typically of one of this tracker's cameras alone) fed
  /// the very same frames and odometry as this one: each frame of a fixed
  /// camera goes to the shadow's fixed camera of the same name, each onboard
  /// frame to its onboard camera. Its estimates reach no tick; read them with its
  /// refresh(). So the fused estimate and each camera's own are compared on
  /// one trajectory (tests/pipeline/test_fused_push.cpp). Not owned; must
  /// outlive this tracker's updates.
  void addShadow(VisionTracker& shadow) { shadows_.push_back(&shadow); }

  /// Wheel odometry [x, y, phi, ...] (Robotino /data/odometry) measured at `stamp`.
  void addOdometry(double stamp, const std::array<double, 7>& odometry);
  /// Feeds one frame of the first fixed camera taken at `stamp` and fills
  /// `out` with the fused estimates (and their ages) at time `now`, and the
  /// detect and estimate stage times. Without a fixed camera: the onboard
  /// camera's frame.
  void update(const cv::Mat& frame, double stamp, double now, TickState& out);
  /// Feeds one frame of fixed camera `i` (< fixedCameraCount()).
  void updateFixed(std::size_t i, const cv::Mat& frame, double stamp, double now, TickState& out);
  /// Feeds one frame of the camera on the robot (requires hasOnboard()).
  void updateOnboard(const cv::Mat& frame, double stamp, double now, TickState& out);
  /// No new frame: the estimates at `now` (their ages keep growing).
  void refresh(double now, TickState& out) const;

  /// Corridor, path, target, robot and object discs, push/relocate vectors
  /// and the skill's numbers, drawn onto the camera image (the first fixed
  /// camera's, else the onboard one's).
  void drawOverlay(cv::Mat& frame, const Corridor* corridor, const TickState& state,
                   const control::SkillOutput* out) const;

  /// The first fixed camera's pose over the floor.
  bool floorKnown() const { return !fixed_.empty() && fixed_.front()->floorKnown(); }
  const perception::FloorCalibration& floor() const { return fixed_.front()->floor(); }
  /// Frames processed, of every camera.
  int framesProcessed() const;
  /// Frames refused by the frame check (too small, too large, wrong size for the camera).
  int framesRefused() const;
  /// Detections the first fixed camera's screen refused (low margin, unknown
  /// id, wrong size or height); zeros without one.
  const perception::ScreenCounters& refusedDetections() const;
  /// The counts above (every fixed camera's detections) for summary.json,
  /// with `source_dropped` frames the frame source refused before they
  /// reached the tracker.
  PerceptionCounts counts(long source_dropped) const;

 private:
  /// Pixel of a world point in the overlay's camera (the first fixed one,
  /// or onboard at the robot's estimate `robot`).
  bool project(const Vec2& world, double height, const Pose2& robot, cv::Point& px) const;

  perception::TagLayout layout_;
  VisionParams params_;
  perception::StateEstimator state_;
  std::vector<std::unique_ptr<FixedCameraView>> fixed_;
  std::unique_ptr<OnboardView> onboard_;
  std::vector<VisionTracker*> shadows_;
};

/// The scene's cameras (fixed: intrinsics, floor.yaml, the simulated pose
/// with `floor: sim`, or the anchors; onboard: intrinsics, on_robot), tags
/// and perception settings.
std::unique_ptr<VisionTracker> makeVisionTracker(const Scene& scene);

}  // namespace cp::pipeline
