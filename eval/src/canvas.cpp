#include "eval/canvas.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace cp::eval {

WorldCanvas::WorldCanvas(const Vec2& min, const Vec2& max, double ppm, double margin)
    : min_(min - Vec2(margin, margin)), scale_(ppm) {
  const Vec2 size = (max - min) + 2.0 * Vec2(margin, margin);
  const int w = std::clamp(static_cast<int>(std::ceil(size.x() * ppm)), 64, 4000);
  const int h = std::clamp(static_cast<int>(std::ceil(size.y() * ppm)), 64, 4000);
  // Keep the metric scale when a huge world would be clamped.
  scale_ = std::min({ppm, w / size.x(), h / size.y()});
  image_ = cv::Mat(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
}

WorldCanvas WorldCanvas::around(const Corridor& c, const std::vector<Vec2>& extra, double ppm) {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  const double half = 0.5 * (c.hasWidthProfile() ? *std::max_element(c.widths().begin(), c.widths().end()) : c.width());
  for (const Vec2& p : c.path().points()) {
    lo = lo.cwiseMin(p - Vec2(half, half));
    hi = hi.cwiseMax(p + Vec2(half, half));
  }
  for (const Vec2& p : extra)
    if (isFinite(p)) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return WorldCanvas(lo, hi, ppm, 0.3);
}

cv::Point WorldCanvas::toPixel(const Vec2& p) const {
  const Vec2 q = (p - min_) * scale_;
  return {static_cast<int>(std::lround(q.x())), image_.rows - 1 - static_cast<int>(std::lround(q.y()))};
}

int WorldCanvas::pixels(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * scale_))); }

void WorldCanvas::drawCorridor(const Corridor& c) {
  const Path& path = c.path();
  cv::Mat band = image_.clone();
  const cv::Scalar yellow(120, 235, 255);
  for (std::size_t i = 0; i < path.size(); ++i) {
    cv::circle(band, toPixel(path[i]), pixels(0.5 * c.widthAt(i)), yellow, cv::FILLED, cv::LINE_AA);
    if (i + 1 < path.size())
      cv::line(band, toPixel(path[i]), toPixel(path[i + 1]), yellow,
               2 * pixels(0.5 * std::min(c.widthAt(i), c.widthAt(i + 1))), cv::LINE_AA);
  }
  cv::addWeighted(band, 0.7, image_, 0.3, 0.0, image_);
  drawPolyline(path.points(), cv::Scalar(40, 40, 220), 2);
}

void WorldCanvas::drawPolyline(const std::vector<Vec2>& pts, const cv::Scalar& colour, int thickness) {
  std::vector<cv::Point> px;
  px.reserve(pts.size());
  for (const Vec2& p : pts)
    if (isFinite(p)) px.push_back(toPixel(p));
  if (px.size() >= 2) cv::polylines(image_, px, false, colour, thickness, cv::LINE_AA);
}

void WorldCanvas::drawDisc(const Vec2& c, double r, const cv::Scalar& colour, int thickness) {
  if (isFinite(c)) cv::circle(image_, toPixel(c), pixels(r), colour, thickness, cv::LINE_AA);
}

void WorldCanvas::drawDot(const Vec2& p, const cv::Scalar& colour, int r) {
  if (isFinite(p)) cv::circle(image_, toPixel(p), r, colour, cv::FILLED, cv::LINE_AA);
}

void WorldCanvas::drawText(const std::string& text, const cv::Point& at, const cv::Scalar& colour, double scale) {
  cv::putText(image_, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

void WorldCanvas::drawAxes() {
  const Vec2 lo = min_;
  const Vec2 hi = min_ + Vec2(image_.cols, image_.rows) / scale_;
  const cv::Scalar grid(225, 225, 225), label(100, 100, 100);
  for (double x = std::ceil(lo.x()); x <= hi.x(); x += 1.0) {
    cv::line(image_, toPixel({x, lo.y()}), toPixel({x, hi.y()}), grid, 1);
    drawText(std::to_string(static_cast<int>(x)), toPixel({x, lo.y()}) + cv::Point(2, -4), label, 0.4);
  }
  for (double y = std::ceil(lo.y()); y <= hi.y(); y += 1.0) {
    cv::line(image_, toPixel({lo.x(), y}), toPixel({hi.x(), y}), grid, 1);
    drawText(std::to_string(static_cast<int>(y)), toPixel({lo.x(), y}) + cv::Point(2, -2), label, 0.4);
  }
}

void writePng(const cv::Mat& image, const std::string& file) {
  bool ok = false;
  try {
    ok = cv::imwrite(file, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError(file + ": cannot write image");
}

}  // namespace cp::eval
