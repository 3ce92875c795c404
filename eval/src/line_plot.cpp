#include "eval/line_plot.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cp::eval {

cv::Scalar seriesColour(std::size_t i) {
  static const cv::Scalar palette[] = {{180, 100, 30}, {40, 40, 220}, {60, 160, 60}, {30, 140, 230},
                                       {160, 60, 160}, {120, 120, 0}, {0, 90, 160},  {90, 90, 90}};
  return palette[i % 8];
}

namespace {
std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(v) < 10 ? "%.2g" : "%.0f", v);
  return buf;
}
}  // namespace

cv::Mat linePlot(const std::vector<Series>& series, const PlotLabels& labels, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 20, top = 30, bottom = 45;
  const cv::Rect area(left, top, size.width - left - right, size.height - top - bottom);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-9) x1 = x0 + 1;
  if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  auto px = [&](double x, double y) {
    return cv::Point(area.x + static_cast<int>((x - x0) / (x1 - x0) * area.width),
                     area.y + area.height - static_cast<int>((y - y0) / (y1 - y0) * area.height));
  };
  const cv::Scalar axis(60, 60, 60), grid(230, 230, 230);
  for (int k = 0; k <= 4; ++k) {
    const double xv = x0 + (x1 - x0) * k / 4.0, yv = y0 + (y1 - y0) * k / 4.0;
    cv::line(img, px(xv, y0), px(xv, y1), grid, 1);
    cv::line(img, px(x0, yv), px(x1, yv), grid, 1);
    cv::putText(img, tickLabel(xv), px(xv, y0) + cv::Point(-10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, axis, 1, cv::LINE_AA);
    cv::putText(img, tickLabel(yv), px(x0, yv) + cv::Point(-55, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, axis, 1, cv::LINE_AA);
  }
  cv::rectangle(img, area, axis, 1);
  for (const auto& s : series) {
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() >= 2) cv::polylines(img, run, false, s.colour, 2, cv::LINE_AA);
      run.clear();
    };
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      run.push_back(px(s.x[i], s.y[i]));
    }
    flush();
  }
  cv::putText(img, labels.title, {left, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, axis, 1, cv::LINE_AA);
  cv::putText(img, labels.x, {area.x + area.width / 2 - 20, size.height - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1,
              cv::LINE_AA);
  cv::putText(img, labels.y, {5, top - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1, cv::LINE_AA);
  int ly = top + 16;
  for (const auto& s : series) {
    const cv::Point at(area.x + area.width - 170, ly);
    cv::line(img, at, at + cv::Point(20, 0), s.colour, 2);
    cv::putText(img, s.label, at + cv::Point(26, 4), cv::FONT_HERSHEY_SIMPLEX, 0.42, axis, 1, cv::LINE_AA);
    ly += 16;
  }
  return img;
}

}  // namespace cp::eval
