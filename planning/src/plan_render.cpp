#include "planning/plan_render.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cp::planning {

namespace {
const cv::Scalar kFree(255, 255, 255), kOccupied(60, 60, 60), kUnknown(170, 170, 170);
const cv::Scalar kCorridor(80, 220, 255), kEdge(0, 140, 220), kPath(0, 0, 220);
const cv::Scalar kRobot(200, 90, 20), kObject(40, 160, 40), kTarget(200, 0, 200), kGoal(0, 0, 160);

cv::Point toPoint(const cv::Point2d& p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

void drawPolyline(cv::Mat& img, const cp::OccupancyGrid& grid, int scale, const std::vector<cp::Vec2>& pts,
                  const cv::Scalar& colour, int thickness) {
  for (std::size_t i = 1; i < pts.size(); ++i)
    cv::line(img, toPoint(worldToPixel(grid, scale, pts[i - 1])), toPoint(worldToPixel(grid, scale, pts[i])),
             colour, thickness, cv::LINE_AA);
}
}  // namespace

cv::Point2d worldToPixel(const cp::OccupancyGrid& grid, int scale, const cp::Vec2& world) {
  const cp::Vec2 local = grid.origin.transformToLocal(world) / grid.resolution;
  return {local.x() * scale, (grid.height - local.y()) * scale};
}

int renderScale(const cp::OccupancyGrid& grid, const RenderOptions& o) {
  if (o.pixels_per_cell > 0) return o.pixels_per_cell;
  const int longer = std::max(1, std::max(grid.width, grid.height));
  return std::max(1, o.target_size_px / longer);
}

cv::Mat renderPlan(const cp::OccupancyGrid& grid, const cp::Corridor& corridor, const RenderOptions& o) {
  const int scale = renderScale(grid, o);
  cv::Mat img(grid.height * scale, grid.width * scale, CV_8UC3, kFree);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const std::uint8_t c = grid.at(cx, cy);
      if (c == 0) continue;
      const int row = (grid.height - 1 - cy) * scale;
      cv::rectangle(img, cv::Rect(cx * scale, row, scale, scale), c == 1 ? kOccupied : kUnknown, cv::FILLED);
    }

  const cp::Path& path = corridor.path();
  if (!path.empty()) {
    // The corridor is every point within w_i / 2 of the path: a mask of discs
    // and thick segments, blended in, with its outline as the edges.
    cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(0));
    const double px_per_m = scale / grid.resolution;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const int r = std::max(1, static_cast<int>(std::lround(0.5 * corridor.widthAt(i) * px_per_m)));
      const cv::Point p = toPoint(worldToPixel(grid, scale, path[i]));
      cv::circle(mask, p, r, cv::Scalar(255), cv::FILLED);
      if (i + 1 < path.size()) {
        const double w = std::min(corridor.widthAt(i), corridor.widthAt(i + 1));
        cv::line(mask, p, toPoint(worldToPixel(grid, scale, path[i + 1])), cv::Scalar(255),
                 std::max(1, static_cast<int>(std::lround(w * px_per_m))));
      }
    }
    cv::Mat tinted = img.clone();
    tinted.setTo(kCorridor, mask);
    cv::addWeighted(img, 0.45, tinted, 0.55, 0.0, img);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(img, contours, -1, kEdge, std::max(1, scale / 3), cv::LINE_AA);
    drawPolyline(img, grid, scale, path.points(), kPath, std::max(2, scale / 2));
  }

  const int thin = std::max(1, scale / 3);
  drawPolyline(img, grid, scale, o.robot_trajectory, kRobot, std::max(1, scale / 2));
  drawPolyline(img, grid, scale, o.object_trajectory, kObject, std::max(1, scale / 2));
  for (const cp::Vec2& t : o.target_points)
    cv::circle(img, toPoint(worldToPixel(grid, scale, t)), std::max(2, scale / 2), kTarget, cv::FILLED, cv::LINE_AA);
  const double px_per_m = scale / grid.resolution;
  if (o.draw_robot_radius && !o.robot_trajectory.empty())
    cv::circle(img, toPoint(worldToPixel(grid, scale, o.robot_trajectory.back())),
               static_cast<int>(std::lround(corridor.robotRadius() * px_per_m)), kRobot, thin, cv::LINE_AA);
  if (o.start)
    cv::circle(img, toPoint(worldToPixel(grid, scale, *o.start)),
               std::max(2, static_cast<int>(std::lround(corridor.objectRadius() * px_per_m))), kObject, thin + 1,
               cv::LINE_AA);
  if (o.goal) {
    const cv::Point g = toPoint(worldToPixel(grid, scale, *o.goal));
    const int s = std::max(4, 2 * scale);
    cv::line(img, g - cv::Point(s, s), g + cv::Point(s, s), kGoal, thin + 1, cv::LINE_AA);
    cv::line(img, g - cv::Point(s, -s), g + cv::Point(s, -s), kGoal, thin + 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace cp::planning
