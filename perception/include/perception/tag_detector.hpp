#pragma once
// AprilTag detection with libapriltag. One TagDetector owns one libapriltag
// detector and family; detect() is not re-entrant (libapriltag keeps scratch
// state and a worker pool), so use one TagDetector per thread.
#include <opencv2/core.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace cp::perception {

/// libapriltag's pixel coordinates put the centre of pixel (0,0) at
/// (0.5, 0.5); OpenCV (projectPoints, undistortPoints, remap) puts it at
/// (0, 0). TagDetection keeps libapriltag's numbers; geometry
/// converts with openCvPixel() before using them with a camera model.
constexpr double kApriltagPixelOffset = 0.5;

/// One detected tag, in pixels, exactly as libapriltag reports it. Corner
/// order is libapriltag's: counter-clockwise in tag coordinates starting at
/// the tag's bottom-left, i.e. for an upright tag in the image:
/// corners[0] bottom-left, [1] bottom-right, [2] top-right, [3] top-left.
struct TagDetection {
  int id = -1;
  std::string family;
  int hamming = 0;
  double decision_margin = 0.0;
  cp::Vec2 center = cp::Vec2::Zero();
  std::array<cp::Vec2, 4> corners{};
};

/// A libapriltag pixel in OpenCV's pixel convention.
inline cv::Point2d openCvPixel(const cp::Vec2& apriltag_px) {
  return {apriltag_px.x() - kApriltagPixelOffset, apriltag_px.y() - kApriltagPixelOffset};
}

/// Detector settings (libapriltag's own knobs). The member defaults are the
/// live pipeline's whole-frame search (liveFullFrame()); the named presets
/// below are the one set of defaults perception/README.md documents.
struct DetectorParams {
  /// Tag family: tag36h11 (default), tag36h10, tag25h9, tag16h5,
  /// tagCircle21h7, tagCircle49h12, tagStandard41h12, tagStandard52h13,
  /// tagCustom48h12.
  std::string family = "tag36h11";
  /// Quad detection on an image decimated by this factor (faster; corners
  /// are still refined at full resolution when refine_edges is on). 1 = off.
  float decimate = 2.0f;
  /// Gaussian blur sigma (pixels) applied to the image libapriltag searches
  /// for quads in (corners are still refined on the unblurred image); a
  /// negative value sharpens, 0 = none. 0.8 by default, not libapriltag's 0:
  /// on a noisy sensor (or the simulator's renderer, noise sigma 2) the
  /// unblurred quad search chases noise and costs ~32 ms per 1280x720 frame
  /// instead of ~2.4 ms, with the same detections and accuracy
  /// (bench/perception, tests/perception).
  float blur = 0.8f;
  /// Snap quad edges to strong gradients at full resolution (sub-pixel
  /// corners; strongly recommended with decimation).
  bool refine_edges = true;
  /// Worker threads inside libapriltag.
  int threads = 1;
  /// Bit errors corrected when decoding. 2 is libapriltag's default; more
  /// raises false positives and, for large families, memory use.
  int max_bits_corrected = 2;

  /// Still images, `detect` on files and calibration: the complete search.
  /// Decimate 1 (decimation loses tags under ~2x the decimation in cells),
  /// no blur (a blur merges the cells of small tags), refined edges.
  static DetectorParams stillImage();
  /// The live pipeline's regions of interest (TagTracker): the complete
  /// search too, on small crops. No blur: on a 16 px tag (2 px cells) under
  /// JPEG and motion blur, the 0.8 px quad blur loses the tag in ~1 frame of
  /// 8 where blur 0 finds every one (bench/perception); the cost of chasing
  /// noise without blur is small on a crop.
  static DetectorParams live();
  /// The live pipeline's whole-frame search (TagTracker, at a low rate or
  /// when a tag is missing): the member defaults (decimated, blurred).
  static DetectorParams liveFullFrame();
};

/// The names DetectorParams::family accepts.
const std::vector<std::string>& supportedTagFamilies();

class TagDetector {
 public:
  /// Throws cp::InputError naming the family when it is unknown, or when a
  /// parameter is out of range.
  explicit TagDetector(const DetectorParams& params);
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detects tags in a gray (CV_8UC1) or BGR/BGRA (CV_8UC3/4) 8-bit image.
  /// An empty image yields no detections; any other type throws InputError.
  std::vector<TagDetection> detect(const cv::Mat& image) const;

  const DetectorParams& params() const { return params_; }

 private:
  struct Impl;
  DetectorParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::perception
