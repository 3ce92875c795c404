#include "calib/frame_feed.hpp"

#include <glob.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/errors.hpp"

namespace cp::calib {

namespace {

cv::VideoCapture openCapture(const FrameFeed& s) {
  cv::VideoCapture cap;
  if (s.camera >= 0) {
    cap.open(s.camera);
    if (!cap.isOpened()) throw InputError("--camera " + std::to_string(s.camera) + ": cannot open the camera");
  } else {
    cap.open(s.video);
    if (!cap.isOpened()) throw InputError("--video: cannot open '" + s.video + "'");
  }
  return cap;
}

}  // namespace

std::vector<std::string> expandImageGlobs(const std::vector<std::string>& patterns) {
  std::vector<std::string> files;
  for (const auto& pattern : patterns) {
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
    if (rc == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (rc != 0) throw InputError("--images: no file matches '" + pattern + "'");
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

void requireOneFrameSource(const FrameFeed& s, const std::string& images_option) {
  const int n = (s.images.empty() ? 0 : 1) + (s.video.empty() ? 0 : 1) + (s.camera >= 0 ? 1 : 0);
  if (n != 1) throw InputError("give exactly one frame source: " + images_option + ", --video or --camera");
  if (s.every < 1) throw InputError("--every: must be >= 1");
}

std::string describeFrameSource(const FrameFeed& s) {
  if (!s.images.empty()) return "--images";
  if (s.camera >= 0) return "camera " + std::to_string(s.camera);
  return "'" + s.video + "'";
}

void forEachFrame(const FrameFeed& s, bool headless, const std::string& window, const TakeFrame& take,
                  const DrawFrame& draw) {
  if (!s.images.empty()) {
    for (const auto& f : expandImageGlobs(s.images)) {
      const cv::Mat img = cv::imread(f, cv::IMREAD_COLOR);
      if (img.empty()) {
        spdlog::warn("{}: not a readable image, skipped", f);
        continue;
      }
      if (!take(img, f)) break;
    }
    return;
  }
  cv::VideoCapture cap = openCapture(s);
  const bool live = s.camera >= 0;
  const bool show = live && !headless;
  cv::Mat frame;
  for (int i = 0; i < s.max_frames; ++i) {
    if (!cap.read(frame) || frame.empty()) {
      if (live) throw RuntimeFault("camera " + std::to_string(s.camera) + " stopped delivering frames");
      break;
    }
    if (!live && i % s.every != 0) continue;
    const bool more = take(frame, (live ? "camera frame " : "frame ") + std::to_string(i));
    if (show) {
      cv::imshow(window, draw(frame));
      const int key = cv::waitKey(1);
      if (key == 'q' || key == 27) break;
    }
    if (!more) break;
  }
  if (show) cv::destroyWindow(window);
}

}  // namespace cp::calib
