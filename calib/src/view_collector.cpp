#include "calib/view_collector.hpp"

#include <opencv2/imgproc.hpp>

#include <cstdio>

#include "core/errors.hpp"

namespace cp::calib {

ViewCollector::ViewCollector(const BoardDetector& detector, const ViewCollectorParams& params)
    : detector_(detector), params_(params) {}

ViewCollector::Feed ViewCollector::feed(const cv::Mat& frame, const std::string& source) {
  Feed out;
  if (frame.empty()) throw InputError(source + ": empty or unreadable image");
  if (size_.area() == 0) {
    size_ = frame.size();
    grid_.emplace(size_, params_.coverage);
  } else if (frame.size() != size_) {
    throw InputError(source + ": image is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                     " but the first was " + std::to_string(size_.width) + "x" + std::to_string(size_.height) +
                     " (one calibration is for one resolution)");
  }
  ++frames_seen_;
  out.view = detector_.detect(frame);
  if (!out.view) return out;
  ++frames_with_board_;
  out.view->source = source;
  if (!params_.select_informative || grid_->addsInformation(*out.view)) {
    grid_->add(*out.view);
    views_.push_back(*out.view);
    out.accepted = true;
  }
  return out;
}

void ViewCollector::drawOverlay(cv::Mat& bgr, const Feed& last) const {
  if (grid_) grid_->draw(bgr);
  if (last.view) detector_.draw(bgr, *last.view);
  char text[160];
  std::snprintf(text, sizeof text, "views %zu  coverage %.0f%%  %s", views_.size(), 100.0 * coverage(),
                last.view ? (last.accepted ? "view taken" : "board seen, nothing new") : "no board");
  cv::putText(bgr, text, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(bgr, text, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void ViewCollector::requireBoardSeen(const std::string& input) const {
  if (frames_with_board_ > 0) return;
  throw InputError("no " + detector_.spec().describe() + " found in any of the " + std::to_string(frames_seen_) +
                   " frames of " + input +
                   " (check --board: it counts inner corners, i.e. squares minus one, and --board-type)");
}

}  // namespace cp::calib
