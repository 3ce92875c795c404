#include "pipeline/overlay_video.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>

#include "pipeline/overlay_colours.hpp"

namespace cp::pipeline {

void drawOverlayLegend(cv::Mat& frame) {
  if (frame.cols < 320 || frame.rows < 200 || frame.type() != CV_8UC3) return;
  enum class Mark { Ring, Line, Dot, Arrow };
  struct Entry {
    const char* name;
    palette::Rgb colour;
    Mark mark;
  };
  static const Entry kEntries[] = {
      {"robot", palette::kRobot, Mark::Ring},          {"object", palette::kObject, Mark::Ring},
      {"path", palette::kPath, Mark::Line},            {"corridor edge", palette::kCorridorEdge, Mark::Line},
      {"target point", palette::kTarget, Mark::Dot},   {"push direction", palette::kTarget, Mark::Arrow},
      {"relocate direction", kRelocateArrow, Mark::Arrow},
  };
  const int n = static_cast<int>(std::size(kEntries));
  const int row = 18, w = 190, h = n * row + 10;
  // Above the reason line the overlay writes at the bottom left; on the right.
  const cv::Rect box(frame.cols - w - 8, frame.rows - h - 36, w, h);
  cv::Mat area = frame(box);
  cv::Mat shade(area.size(), area.type(), cv::Scalar(0, 0, 0));
  cv::addWeighted(area, 0.45, shade, 0.55, 0.0, area);
  for (int i = 0; i < n; ++i) {
    const Entry& e = kEntries[i];
    const cv::Scalar c = bgr(e.colour);
    const int y = box.y + 14 + i * row, x = box.x + 8;
    switch (e.mark) {
      case Mark::Ring: cv::circle(frame, {x + 12, y - 4}, 6, c, 2, cv::LINE_AA); break;
      case Mark::Line: cv::line(frame, {x, y - 4}, {x + 24, y - 4}, c, 2, cv::LINE_AA); break;
      case Mark::Dot: cv::circle(frame, {x + 12, y - 4}, 5, c, cv::FILLED, cv::LINE_AA); break;
      case Mark::Arrow: cv::arrowedLine(frame, {x, y - 4}, {x + 24, y - 4}, c, 2, cv::LINE_AA, 0, 0.35); break;
    }
    cv::putText(frame, e.name, {x + 34, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
  }
}

OverlayVideo::OverlayVideo(const std::filesystem::path& dir, double fps, WhenBehind when_behind)
    : video_(dir, {{"overlay.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v')},
                   {"overlay.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}},
             fps, /*with_stamps=*/false, when_behind) {}

void OverlayVideo::onFrame(const cv::Mat& overlay, const TickRecord&) {
  // The session's frame is shared with the other observers: the legend goes
  // on a copy.
  overlay.copyTo(frame_);
  drawOverlayLegend(frame_);
  video_.write(frame_);
}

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
