#pragma once
// Gathers board views from a stream of frames (images, a video, a live
// camera): detects the board, keeps a view only when it adds information, and
// draws what it sees for the live display.
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "calib/board.hpp"
#include "calib/coverage.hpp"

namespace cp::calib {

struct ViewCollectorParams {
  /// Keep only views that add information (video, live camera). Off for an
  /// image list: the operator chose each image.
  bool select_informative = true;
  CoverageParams coverage;
};

class ViewCollector {
 public:
  explicit ViewCollector(const BoardDetector& detector, const ViewCollectorParams& params = {});

  struct Feed {
    std::optional<BoardView> view;  // the board, when found
    bool accepted = false;          // the view joined the calibration set
  };
  /// Detects the board in `frame`; every frame must have the size of the first
  /// (InputError naming `source` otherwise).
  Feed feed(const cv::Mat& frame, const std::string& source);

  /// The board, the coverage so far and the counts, drawn onto a BGR frame.
  void drawOverlay(cv::Mat& bgr, const Feed& last) const;

  /// Throws InputError unless the board was found at least once: names the
  /// board, the input and the likely cause (a wrong --board size).
  void requireBoardSeen(const std::string& input) const;

  const std::vector<BoardView>& views() const { return views_; }
  cv::Size imageSize() const { return size_; }
  double coverage() const { return grid_ ? grid_->fraction() : 0.0; }
  int framesSeen() const { return frames_seen_; }
  int framesWithBoard() const { return frames_with_board_; }

 private:
  const BoardDetector& detector_;
  ViewCollectorParams params_;
  cv::Size size_;
  std::optional<CoverageGrid> grid_;
  std::vector<BoardView> views_;
  int frames_seen_ = 0;
  int frames_with_board_ = 0;
};

}  // namespace cp::calib
