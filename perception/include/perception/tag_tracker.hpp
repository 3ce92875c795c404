#pragma once
// Tag detection for a live stream: at full resolution in small regions of
// interest around where each tag is expected, and over the whole (decimated)
// frame only now and then or when an expected tag is missing.
//
// Why: decimation is what makes a whole-frame search cheap, and it is also
// what loses small tags (an 0.10 m tag 3 m away is ~15 px at 720p, ~7 px after
// decimating by 2). A tag that was seen last frame is almost where it was, so
// searching a crop around it at decimate 1 is both cheaper and more complete
// than searching the whole frame at decimate 2 (bench/perception).
//
// Predictions come from the caller (the state estimator's prediction projected
// through the camera, see tag_prediction.hpp) or, for tags without one, from
// the tracker's own last detections (constant pixel velocity). A tag that was
// lost keeps a region at its last position that grows with the frames missed.
#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include "perception/tag_detector.hpp"

namespace cp::perception {

class DetectionScreen;

/// Where a tag is expected in this frame.
struct TagPrediction {
  int id = -1;
  cp::Vec2 center = cp::Vec2::Zero();  ///< px, libapriltag's convention (as TagDetection)
  double size_px = 0.0;                ///< expected edge of the black square in px; <= 0 = unknown
};

struct TrackerParams {
  /// Detector for the regions of interest: full resolution.
  DetectorParams roi = DetectorParams::live();
  /// Detector for the whole-frame search: decimated (DetectorParams' member
  /// defaults; live, the scene's perception.detector: liveTrackerParams).
  DetectorParams full = DetectorParams::liveFullFrame();
  /// A whole-frame search every this many frames even when every expected tag
  /// was found (catches new tags and ids that are not expected); 0 = only
  /// when something is missing.
  int full_search_period = 30;
  /// While an expected tag is still missing after the decimated whole-frame
  /// search, the whole frame is searched at decimate 1 (the complete, slow
  /// search) at most every this many frames (the first time at once), so a
  /// tag too small for the decimated search is still found.
  int fine_search_period = 10;
  /// Detector for that complete whole-frame search. Its cost is a bare
  /// decimate-1 frame (bench/perception: ~0.1 s at 720p, far more at 1080p
  /// on a noisy stream); a blur of 0.8 makes it several times cheaper but
  /// misses a 16 px tag in some frames.
  DetectorParams fine = DetectorParams::live();
  /// Region of interest: a square of half side roi_scale * size + roi_margin_px
  /// around the predicted centre (the tag's own half diagonal is 0.71 size).
  double roi_scale = 1.0;
  double roi_margin_px = 16.0;
  /// Size assumed for a prediction without one and no earlier detection.
  double default_size_px = 40.0;
  /// Extra margin per frame a tag has been missing (it may have moved), up to
  /// max_lost_margin_px; after max_lost_frames its region is dropped.
  double lost_margin_px_per_frame = 8.0;
  double max_lost_margin_px = 96.0;
  int max_lost_frames = 60;
  /// Ids the scene must show (robot, object; anchors too when they are
  /// wanted every frame): only these get regions of interest, and one of them
  /// missing after the regions triggers the whole-frame search. Others are
  /// reported when a whole-frame search finds them. Empty: every id seen is
  /// tracked, and a lost one triggers the search.
  std::vector<int> expected_ids;

  /// The live pipeline's defaults: the member initialisers above, which the
  /// scene's `perception.tracker` keys override (perception_config.hpp;
  /// their table: docs/formats.md).
  static TrackerParams live() { return {}; }
};

/// Time spent per step of one track() call (ms), like libapriltag's own
/// time profile: the regions of interest, the whole-frame searches, the total.
struct TrackerTimes {
  double convert_ms = 0.0;  ///< colour -> gray
  double roi_ms = 0.0;
  double full_ms = 0.0;     ///< decimated whole-frame search (0 when not run)
  double fine_ms = 0.0;     ///< decimate-1 whole-frame search (0 when not run)
  double screen_ms = 0.0;   ///< false-positive checks
  double total_ms = 0.0;
  int rois = 0;             ///< regions searched (after merging overlaps)
  int roi_pixels = 0;       ///< pixels in them
  bool full_search = false;
  bool fine_search = false;
};

/// A detection the false-positive checks refused, and why.
struct RejectedDetection {
  TagDetection detection;
  std::string reason;  ///< DetectionScreen::accept's: "low_margin", "unknown_id", "wrong_size", ...
};

struct TrackResult {
  std::vector<TagDetection> detections;  ///< accepted, one per tag
  std::vector<RejectedDetection> rejected;
  std::vector<int> missing;              ///< expected ids not found this frame
  TrackerTimes times;
};

class TagTracker {
 public:
  /// Throws cp::InputError naming the parameter when a value is out of range.
  explicit TagTracker(const TrackerParams& params = TrackerParams::live());
  ~TagTracker();
  TagTracker(const TagTracker&) = delete;
  TagTracker& operator=(const TagTracker&) = delete;

  /// Detects the tags of one frame (gray or BGR 8-bit). `predictions` may be
  /// empty or cover only some ids; the others use the tracker's own tracks.
  /// With a `screen`, detections that fail its checks are returned in
  /// `rejected` (and counted by the screen) and never start a track.
  TrackResult track(const cv::Mat& image, const std::vector<TagPrediction>& predictions = {},
                    DetectionScreen* screen = nullptr);

  /// Forgets every track (a new video, a jump in time).
  void reset();

  const TrackerParams& params() const { return params_; }
  long framesTracked() const { return frame_; }

 private:
  struct Track {
    TagDetection last;
    cp::Vec2 velocity = cp::Vec2::Zero();  // px per frame
    double size_px = 0.0;
    int lost = 0;  // frames since last seen
  };
  TrackerParams params_;
  TagDetector roi_detector_, full_detector_, fine_detector_;
  std::map<int, Track> tracks_;
  cv::Mat gray_;
  long frame_ = 0;
  long last_fine_ = -1000000;
};

/// Mean edge length of a detection's quad in px.
double tagSizePx(const TagDetection& det);

}  // namespace cp::perception
