#pragma once
// Where a calibration's frames come from (image files, a video file or
// stream URL, or a camera device) and the loop that feeds them, one at a
// time, to a calibrator, showing a live window for a camera unless headless
// (`calibrate intrinsics` and `calibrate floor`). The messages name the
// command-line option the source came from (--images / --image, --video,
// --camera, --every).
#include <opencv2/core.hpp>

#include <functional>
#include <string>
#include <vector>

namespace cp::calib {

struct FrameFeed {
  std::vector<std::string> images;  ///< files or glob patterns
  std::string video;                ///< video file or stream URL
  int camera = -1;                  ///< device index; < 0: none
  int every = 1;                    ///< video: use every Nth frame
  int max_frames = 3000;            ///< video / camera: stop after this many frames
};

/// The files the patterns match, sorted, each once; InputError naming
/// --images and the pattern when one matches nothing.
std::vector<std::string> expandImageGlobs(const std::vector<std::string>& patterns);

/// InputError unless exactly one source is given (`images_option` names the
/// image option: --images or --image) and every >= 1.
void requireOneFrameSource(const FrameFeed& feed, const std::string& images_option);

/// "--images", "camera N" or "'video'": for "no board seen in ..." messages.
std::string describeFrameSource(const FrameFeed& feed);

/// A frame and the name of where it came from; returns false to stop.
using TakeFrame = std::function<bool(const cv::Mat& frame, const std::string& source)>;
/// The live window's picture of a frame.
using DrawFrame = std::function<cv::Mat(const cv::Mat& frame)>;

/// Feeds every frame of the feed to `take` (unreadable image files are
/// skipped with a warning; a video every `every`th frame, at most
/// max_frames). A camera shows `draw(frame)` in `window` unless headless; q
/// or Esc stops. A camera that stops delivering is a cp::RuntimeFault; a
/// source that cannot be opened is a cp::InputError naming its option.
void forEachFrame(const FrameFeed& feed, bool headless, const std::string& window, const TakeFrame& take,
                  const DrawFrame& draw);

}  // namespace cp::calib
