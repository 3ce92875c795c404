#pragma once
// Which parts of the image the accepted views have covered, and whether a new
// view adds information. Distortion is only observable where corners were
// seen: a calibration from views all in the centre extrapolates badly.
#include <opencv2/core.hpp>

#include <vector>

#include "calib/board.hpp"

namespace cp::calib {

struct CoverageParams {
  /// The image is split into cells_x x cells_y cells; a cell is covered once a
  /// corner of an accepted view fell into it.
  int cells_x = 8;
  int cells_y = 6;
  /// A view adds information when it covers at least this many new cells ...
  int min_new_cells = 2;
  /// ... or when its corners moved, on average, at least this fraction of the
  /// image diagonal from those of every accepted view (a new tilt or distance
  /// over the same cells still constrains the focal length and distortion).
  double min_novelty = 0.03;
};

class CoverageGrid {
 public:
  CoverageGrid(cv::Size image_size, const CoverageParams& params = {});

  /// Covered fraction of the cells, 0..1.
  double fraction() const;
  /// Cells `view` would newly cover.
  int newCells(const BoardView& view) const;
  /// True when `view` adds information over the views accepted so far.
  bool addsInformation(const BoardView& view) const;
  /// Records an accepted view.
  void add(const BoardView& view);
  /// Shades uncovered cells red and covered cells green on a BGR image.
  void draw(cv::Mat& bgr) const;

  cv::Size imageSize() const { return size_; }

 private:
  int cellOf(const cv::Point2f& p) const;
  /// Mean corner displacement from `a` to `b` over the corners both saw,
  /// as a fraction of the image diagonal; 1 when they share no corner.
  double novelty(const BoardView& a, const BoardView& b) const;

  cv::Size size_;
  CoverageParams params_;
  std::vector<unsigned char> covered_;
  std::vector<BoardView> accepted_;
};

}  // namespace cp::calib
