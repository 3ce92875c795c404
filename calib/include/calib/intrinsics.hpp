#pragma once
// Camera intrinsics from board views: OpenCV's calibration, per-view errors,
// rejection of the worst views, and a verdict on whether the result is good
// enough to use.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "calib/board.hpp"
#include "calib/coverage.hpp"
#include "core/camera_info.hpp"

namespace cp::calib {

struct IntrinsicsParams {
  /// Refuse to calibrate from fewer views: with five distortion terms and six
  /// pose terms per view, fewer views fit noise.
  int min_views = 6;
  /// Warn below this many views.
  int recommended_views = 12;
  /// Warn when the used views cover less than this fraction of the image cells.
  double min_coverage = 0.5;
  /// Refuse a result whose overall RMS reprojection error exceeds this, px.
  double max_rms_px = 1.0;
  /// A view is rejected when its RMS error exceeds reject_factor x the median
  /// view error and reject_floor_px (so a set of uniformly good views is kept).
  double reject_factor = 2.5;
  double reject_floor_px = 0.3;
  /// Never reject more than this fraction of the views.
  double max_rejected_fraction = 0.3;
  /// Estimate k3 (wide-angle lenses); off by default since k3 overfits
  /// ordinary lenses.
  bool estimate_k3 = false;
  /// Grid used for the coverage warning.
  CoverageParams coverage;
};

struct ViewReport {
  std::string source;
  double rms_px = 0.0;
  bool rejected = false;
};

struct IntrinsicsResult {
  CameraIntrinsics camera;
  double rms_px = 0.0;               // over the used views
  std::vector<ViewReport> views;     // every input view, in input order
  int used_views = 0;
  double coverage = 0.0;             // of the used views, 0..1
  std::vector<std::string> warnings; // poor coverage, few views, ...
  std::string refusal;               // non-empty: the result must not be used, and why

  bool acceptable() const { return refusal.empty(); }
};

/// Calibrates from `views` of images of `image_size`. Throws InputError when
/// there are fewer than params.min_views views; a result above max_rms_px
/// comes back with `refusal` set, so the caller can still show the per-view
/// errors before refusing.
IntrinsicsResult calibrateIntrinsics(const std::vector<BoardView>& views, cv::Size image_size,
                                     const IntrinsicsParams& params = {}, const std::string& camera_name = "camera");

/// RMS reprojection error of one view under a camera and a board pose.
double viewRmsError(const BoardView& view, const cv::Mat& K, const cv::Mat& D, const cv::Mat& rvec,
                    const cv::Mat& tvec);

}  // namespace cp::calib
