#include "pipeline/overlay_video.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>

namespace cp::pipeline {

OverlayVideo::OverlayVideo(const std::filesystem::path& dir, double fps, WhenBehind when_behind)
    : video_(dir, {{"overlay.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v')},
                   {"overlay.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}},
             fps, /*with_stamps=*/false, when_behind) {}

void OverlayVideo::onFrame(const cv::Mat& overlay, const TickRecord&) { video_.write(overlay); }

void LiveWindow::onFrame(const cv::Mat& overlay, const TickRecord&) {
  cv::imshow("corridor_push", overlay);
  shown_ = true;
  const int key = cv::waitKey(1);
  if (key == 'q' || key == 27) stop_ = true;
}

void LiveWindow::onEnd(const SessionResult&) {
  if (shown_) cv::destroyAllWindows();
}

bool LiveWindow::available(bool headless) { return !headless && std::getenv("DISPLAY") != nullptr; }

}  // namespace cp::pipeline
