#pragma once
// One fixed camera (mount overhead or wall: a pose over the floor) in the
// loop: each frame -> the frame check -> tag detection (the whole frame
// until the floor pose is known, then full-resolution regions where the
// robot's tag is predicted) -> perception's OverheadPoseEstimator (robot
// and object on their tag planes) -> the StateEstimator, at the frame's own
// stamp. A camera that looks straight down also measures the object's
// footprint against the background, finds the movers without tags, and
// tells the estimator where the robot's body hides the object from it.
// Every fixed camera is this one class; the VisionTracker holds a list.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera_info.hpp"
#include "perception/background_model.hpp"
#include "perception/camera_model.hpp"
#include "perception/detection_screen.hpp"
#include "perception/floor_pose.hpp"
#include "perception/frame_check.hpp"
#include "perception/mover_detector.hpp"
#include "perception/mover_tracker.hpp"
#include "perception/object_footprint.hpp"
#include "perception/perception_config.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"
#include "perception/tag_tracker.hpp"
#include "pipeline/tick_state.hpp"

namespace cp::pipeline {

struct VisionParams {
  perception::PerceptionConfig perception;  ///< the scene's perception: section
  double robot_radius = 0.23;
  double fallback_object_radius = 0.15;   ///< when the footprint is not trustworthy
  std::optional<double> configured_object_radius;  ///< scene object.radius (not auto)
};

/// A fixed camera: its name (the scene's, for logs and shadows), intrinsics,
/// its pose over the floor when known, and whether it looks straight down.
struct FixedCameraSpec {
  std::string name = "overhead";
  CameraIntrinsics intrinsics;
  std::optional<perception::FloorCalibration> floor;  ///< absent: from the anchors of the first frame that shows them
  bool looks_down = true;
};

class FixedCameraView {
 public:
  FixedCameraView(const FixedCameraSpec& spec, const perception::TagLayout& layout, const VisionParams& params,
                  perception::StateEstimator& state);
  ~FixedCameraView();

  const std::string& name() const { return name_; }
  bool looksDown() const { return looks_down_; }

  /// The scene without robot and object (footprint segmentation, movers).
  void setBackground(const cv::Mat& frame);
  /// Feeds one frame taken at `stamp` into the estimator; adds its detect
  /// and estimate times to `times`. A frame the check refuses is counted.
  void observe(const cv::Mat& frame, double stamp, StageTimes& times);
  /// Tracks movers: it looks down, its floor is known and perception.movers is on.
  bool findsMovers() const { return mover_tracker_ != nullptr; }
  /// The movers this camera tracks.
  std::vector<MovingObstacle> movers() const;

  bool floorKnown() const { return floor_.has_value(); }
  const perception::FloorCalibration& floor() const { return *floor_; }
  /// Pixel of a world point (distortion included); false without a floor
  /// pose or behind the camera.
  bool project(const Eigen::Vector3d& p_world, cv::Point& px) const;

  int framesProcessed() const { return frames_; }
  int framesRefused() const { return refused_; }
  const perception::ScreenCounters& screenCounters() const { return screen_->counters(); }

 private:
  void adoptFloor(const perception::FloorCalibration& floor);
  void measureFootprint(const cv::Mat& frame, const perception::OverheadObservation& obs);
  /// The frame's movers: blobs that are neither the robot nor the object
  /// where the estimate puts them at the frame's stamp, into the tracker.
  void updateMovers(const cv::Mat& frame, double stamp);

  std::string name_;
  bool looks_down_;
  perception::CameraModel camera_;
  perception::TagLayout layout_;
  VisionParams params_;
  perception::StateEstimator& state_;
  std::optional<perception::FloorCalibration> floor_;
  Eigen::Isometry3d T_camera_world_ = Eigen::Isometry3d::Identity();  ///< floor_'s inverse, for the overlay
  std::unique_ptr<perception::OverheadPoseEstimator> estimator_;
  std::unique_ptr<perception::TagDetector> detector_;    ///< whole-frame search, until the floor is known
  std::unique_ptr<perception::TagTracker> tag_tracker_;  ///< full-resolution regions around the predicted tags, after
  std::unique_ptr<perception::DetectionScreen> screen_;
  perception::BackgroundModel background_;
  std::vector<perception::ObjectFootprint> footprints_;  // trustworthy views so far
  bool footprint_done_ = false;
  std::unique_ptr<perception::MoverDetector> mover_detector_;  ///< once the floor is known
  std::unique_ptr<perception::MoverTracker> mover_tracker_;
  bool background_given_ = false;  ///< else the mover detector learns one from the frames
  perception::FrameLimits limits_;
  int frames_ = 0, refused_ = 0;
};

}  // namespace cp::pipeline
