#pragma once
// A top-down drawing of a map-less world (metres -> pixels, y up), for the
// evaluation figures (like the paper's Fig. 6 and 8); on a map,
// planning::renderPlan draws trajectory.png.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "core/corridor.hpp"

namespace cp::eval {

class WorldCanvas {
 public:
  /// A canvas showing [min, max] (plus `margin` metres) at `pixels_per_metre`.
  WorldCanvas(const Vec2& min, const Vec2& max, double pixels_per_metre = 120.0, double margin = 0.5);
  /// Bounds that contain the corridor and every given point.
  static WorldCanvas around(const Corridor& corridor, const std::vector<Vec2>& extra, double pixels_per_metre = 120.0);

  cv::Point toPixel(const Vec2& p) const;
  int pixels(double metres) const;

  void drawCorridor(const Corridor& corridor);  ///< band of the corridor in yellow, path in red
  void drawPolyline(const std::vector<Vec2>& pts, const cv::Scalar& colour, int thickness = 2);
  void drawDisc(const Vec2& centre, double radius, const cv::Scalar& colour, int thickness = 1);
  void drawDot(const Vec2& p, const cv::Scalar& colour, int radius_px = 3);
  void drawText(const std::string& text, const cv::Point& at, const cv::Scalar& colour = {0, 0, 0}, double scale = 0.5);
  void drawAxes();  ///< metre grid with labels

  cv::Mat& image() { return image_; }

 private:
  Vec2 min_;
  double scale_;
  cv::Mat image_;
};

/// Writes a PNG; InputError naming the file when it cannot.
void writePng(const cv::Mat& image, const std::string& file);

}  // namespace cp::eval
