#pragma once
// The colours of the overlay drawn on camera frames (overlay.mp4, the
// console's video), from core's palette, and the legend that names them.
#include <opencv2/core.hpp>

#include "core/palette.hpp"

namespace cp::pipeline {

/// OpenCV's BGR order of a palette colour.
inline cv::Scalar bgr(palette::Rgb c) { return cv::Scalar(c.b, c.g, c.r); }

/// The relocation direction's arrow: overlay only (no figure draws it).
inline constexpr palette::Rgb kRelocateArrow{200, 60, 200};

/// Draws the legend of the overlay's circles, lines and arrows into the
/// frame's lower right corner: robot, object, path, corridor, target point,
/// push and relocation direction. Skipped on frames under 320 x 200 px.
void drawOverlayLegend(cv::Mat& frame);

}  // namespace cp::pipeline
