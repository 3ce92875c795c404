#pragma once
// Minimal line charts (time series, activation curves) drawn with OpenCV,
// so that the figures need no plotting stack at run time.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace cp::eval {

struct Series {
  std::string label;
  std::vector<double> x, y;
  cv::Scalar colour{200, 60, 30};
};

struct PlotLabels {
  std::string title, x, y;
};

/// One chart: axes with ticks from the data range, one polyline per series,
/// a legend. Non-finite samples break the line.
cv::Mat linePlot(const std::vector<Series>& series, const PlotLabels& labels, cv::Size size = {900, 300});

/// Colours for up to 8 series that stay distinct in print.
cv::Scalar seriesColour(std::size_t i);

}  // namespace cp::eval
