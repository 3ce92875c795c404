#pragma once
// The camera's pose over the floor from the scene's anchor tags, averaged
// over frames, with a per-anchor error report and a verdict: a result above
// the reprojection limits is refused rather than written.
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

#include "perception/camera_model.hpp"
#include "perception/floor_pose.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"

namespace cp::calib {

struct FloorCalibParams {
  /// Refuse a result whose RMS reprojection error over all anchor corners
  /// exceeds this, px.
  double max_reprojection_px = 1.5;
  /// Refuse when one anchor's RMS error exceeds this, px: that anchor was
  /// moved, or its x / y / yaw / size in the scene is wrong.
  double max_anchor_error_px = 3.0;
  /// Frames averaged (video, live camera); calibration stops collecting then.
  int max_frames = 30;
  /// Warn when the per-frame camera positions spread more than this, metres
  /// (the camera moved while calibrating, or the detections are unstable).
  double max_position_spread_m = 0.01;
  /// Detections below this decision margin are ignored (libapriltag's
  /// confidence; weak ones have poorly located corners).
  double min_decision_margin = 20.0;
  /// Detections with more corrected bits than this are ignored.
  int max_hamming = 1;
  /// Detector settings. Full resolution (decimate 1): calibration is not time
  /// critical and decimation costs corner accuracy on small, far tags.
  perception::DetectorParams detector = [] {
    perception::DetectorParams d;
    d.decimate = 1.0f;
    return d;
  }();
};

struct AnchorReport {
  int id = -1;
  int frames = 0;        // frames in which it was detected
  double rms_px = 0.0;   // reprojection error of its corners under the result
  /// Its error under the pose estimated from the other anchors alone (with 3
  /// or more anchors; else 0): a misplaced anchor drags the joint fit and
  /// spreads its error over all, but stands out clearly here.
  double leave_one_out_px = 0.0;
};

struct FloorResult {
  perception::FloorCalibration calibration;
  std::vector<AnchorReport> anchors;     // anchors used, by id
  std::vector<int> missing_anchor_ids;   // scene anchors never seen
  int frames_used = 0;                   // frames with at least one anchor
  int frames_seen = 0;
  double position_spread_m = 0.0;        // max distance of a per-frame camera position from their mean
  std::vector<std::string> warnings;
  std::string refusal;                   // non-empty: do not use the result, and why

  bool acceptable() const { return refusal.empty(); }
};

class FloorCalibrator {
 public:
  /// Throws InputError when the layout has no anchors.
  FloorCalibrator(perception::TagLayout layout, const CameraIntrinsics& intrinsics, FloorCalibParams params = {});
  ~FloorCalibrator();
  FloorCalibrator(const FloorCalibrator&) = delete;
  FloorCalibrator& operator=(const FloorCalibrator&) = delete;

  /// Detects the anchors in one frame and accumulates their corners. Returns
  /// the number of anchors seen. InputError when the frame's size is not the
  /// intrinsics' size (`source` names the frame).
  int addFrame(const cv::Mat& frame, const std::string& source = "frame");
  /// True once max_frames frames with anchors were collected.
  bool enoughFrames() const;

  /// Pose from every anchor's corners averaged over the frames that saw it.
  /// Throws InputError when no anchor was ever in view.
  FloorResult estimate() const;

  /// `frame` (BGR) with the detected anchors, their corners reprojected through
  /// the result, and the world axes (1 m; x red, y green, z blue) drawn on it.
  cv::Mat drawResult(const cv::Mat& frame, const FloorResult& result) const;

  /// `frame` (BGR) with the last frame's anchor detections outlined and
  /// labelled, and the frame count so far: the live display.
  cv::Mat drawLive(const cv::Mat& frame) const;

  /// Anchor detections of the last frame (for a live display).
  const std::vector<perception::TagDetection>& lastDetections() const { return last_; }

 private:
  struct Accumulator;
  perception::TagLayout layout_;
  perception::CameraModel camera_;
  FloorCalibParams params_;
  std::unique_ptr<perception::TagDetector> detector_;
  std::unique_ptr<Accumulator> acc_;
  std::vector<perception::TagDetection> last_;
};

}  // namespace cp::calib
