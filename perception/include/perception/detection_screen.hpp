#pragma once
// The false-positive checks every detection passes before it is believed:
// a weak decode (low decision margin, too many corrected bits), an id the
// scene's layout does not have, or a layout id seen at the wrong size on its
// known height plane (a printed copy of the robot's tag lying on the floor, a
// tag of the right id but another size, a mis-detected quad) is rejected and
// counted, so that telemetry can report how often it happens.
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "perception/camera_model.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::perception {

struct ScreenParams {
  int max_hamming = 1;               ///< as PoseEstimatorParams::max_hamming
  double min_decision_margin = 15.0; ///< as PoseEstimatorParams::min_decision_margin
  double max_size_error = 0.15;      ///< as PoseEstimatorParams::max_size_error
  /// m, largest difference between the implied and the layout height. From
  /// 3 m a tag of the nominal size lying on the floor instead of at 0.30 m is
  /// only 10 % small (inside max_size_error) but implies height 0: this
  /// catches it. 0.12 m is ~4x the height noise of a 16 px tag from 3 m.
  double max_height_error = 0.12;
  bool reject_unknown_ids = true;    ///< ids (or a family) not in the layout

  /// The thresholds of the pose estimator, so both agree.
  static ScreenParams from(const PoseEstimatorParams& p);
};

/// How many detections each check refused (and how many passed) so far.
struct ScreenCounters {
  long accepted = 0;
  long low_margin = 0;
  long hamming = 0;
  long unknown_id = 0;
  long wrong_size = 0;
  long wrong_height = 0;
  long rejected() const { return low_margin + hamming + unknown_id + wrong_size + wrong_height; }
};

class DetectionScreen {
 public:
  DetectionScreen(const TagLayout& layout, const CameraModel& camera, const ScreenParams& params = {});

  /// The camera's pose over the floor (z up, floor at z = 0): enables the
  /// size check. Overhead: FloorCalibration::T_world_camera; onboard:
  /// T_robot_camera. Without it only the decode and id checks run.
  void setCameraPose(const Eigen::Isometry3d& T_frame_camera) { T_frame_camera_ = T_frame_camera; }
  bool hasCameraPose() const { return T_frame_camera_.has_value(); }

  /// True when `det` passes every check; otherwise false with `reason` one of
  /// "low_margin", "hamming", "unknown_id", "wrong_size", "wrong_height".
  /// Counts either way.
  bool accept(const TagDetection& det, std::string& reason);
  /// The detections that pass.
  std::vector<TagDetection> filter(const std::vector<TagDetection>& dets);

  /// The height (frame z) at which `det`'s measured edge equals its nominal
  /// size: the layout height for a genuine tag. Every point of a plane seen
  /// from the camera centre C scales by (C_z - h) with the plane's height, so
  /// this is exact for any camera orientation. NaN without a camera pose or
  /// for an id not in the layout.
  double impliedHeight(const TagDetection& det) const;
  /// Measured edge on the layout plane / nominal - 1; NaN as impliedHeight.
  double sizeError(const TagDetection& det) const;

  const ScreenCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  struct Nominal {
    double size = 0, height = 0;
  };
  std::optional<Nominal> nominal(const TagDetection& det) const;

  TagLayout layout_;
  CameraModel camera_;
  ScreenParams params_;
  std::optional<Eigen::Isometry3d> T_frame_camera_;
  ScreenCounters counters_;
};

}  // namespace cp::perception
