#include "eval/figures.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "eval/canvas.hpp"
#include "eval/line_plot.hpp"

namespace cp::eval {

namespace {
Vec2 robotOf(const TelemetryRow& r) { return {r.robot_x, r.robot_y}; }
Vec2 objectOf(const TelemetryRow& r) { return {r.object_x, r.object_y}; }
}  // namespace

cv::Mat trajectoryFigure(const Corridor& corridor, const std::vector<TelemetryRow>& trace, const std::string& title) {
  std::vector<Vec2> robot, object, extra;
  for (const auto& r : trace) {
    robot.push_back(robotOf(r));
    object.push_back(objectOf(r));
  }
  extra = robot;
  extra.insert(extra.end(), object.begin(), object.end());
  WorldCanvas canvas = WorldCanvas::around(corridor, extra);
  canvas.drawAxes();
  canvas.drawCorridor(corridor);
  // Target points, thinned so the dots stay readable.
  const std::size_t every = std::max<std::size_t>(1, trace.size() / 60);
  for (std::size_t i = 0; i < trace.size(); i += every)
    canvas.drawDot({trace[i].target_x, trace[i].target_y}, cv::Scalar(60, 170, 60), 3);
  canvas.drawPolyline(robot, cv::Scalar(200, 110, 30), 2);
  canvas.drawPolyline(object, cv::Scalar(40, 40, 200), 2);
  if (!trace.empty()) {
    const auto& a = trace.front();
    const auto& b = trace.back();
    canvas.drawDisc(robotOf(a), corridor.robotRadius(), cv::Scalar(200, 110, 30), 1);
    canvas.drawDisc(objectOf(a), std::isfinite(a.object_r) ? a.object_r : corridor.objectRadius(),
                    cv::Scalar(40, 40, 200), 1);
    canvas.drawDisc(robotOf(b), corridor.robotRadius(), cv::Scalar(200, 110, 30), 2);
    canvas.drawDisc(objectOf(b), std::isfinite(b.object_r) ? b.object_r : corridor.objectRadius(),
                    cv::Scalar(40, 40, 200), 2);
  }
  canvas.drawText(title, {10, 20}, {0, 0, 0}, 0.55);
  canvas.drawText("robot", {10, 40}, cv::Scalar(200, 110, 30));
  canvas.drawText("object", {70, 40}, cv::Scalar(40, 40, 200));
  canvas.drawText("target", {140, 40}, cv::Scalar(60, 170, 60));
  return canvas.image();
}

cv::Mat activationFigure(const std::vector<TelemetryRow>& trace) {
  std::vector<Series> series;
  std::vector<std::size_t> picks;
  std::vector<std::size_t> valid;
  for (std::size_t i = 0; i < trace.size(); ++i)
    if (std::isfinite(trace[i].mu_alpha) && std::isfinite(trace[i].sigma_alpha)) valid.push_back(i);
  if (!valid.empty())
    for (int k = 0; k < 4; ++k) picks.push_back(valid[(valid.size() - 1) * k / 3]);
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const TelemetryRow& r = trace[picks[k]];
    Series s;
    char label[48];
    std::snprintf(label, sizeof label, "t%zu = %.0f s", k + 1, r.t - trace.front().t);
    s.label = label;
    s.colour = seriesColour(k);
    for (int j = 0; j <= 360; ++j) {
      const double alpha = 2.0 * kPi * j / 360.0;
      const double d = wrapAngle(alpha - r.mu_alpha);
      s.x.push_back(alpha);
      s.y.push_back(std::exp(-d * d / (2.0 * r.sigma_alpha * r.sigma_alpha)));
    }
    series.push_back(std::move(s));
  }
  return linePlot(series, {"push activation psi_push(alpha) over time", "alpha [rad]", "psi_push"});
}

cv::Mat signalsFigure(const std::vector<TelemetryRow>& trace, const std::string& title) {
  Series speed{"speed [m/s]", {}, {}, seriesColour(0)};
  Series gamma{"gamma [rad]", {}, {}, seriesColour(1)};
  Series mu_gamma{"mu_gamma [rad]", {}, {}, seriesColour(3)};
  Series psi{"psi_push", {}, {}, seriesColour(2)};
  const double t0 = trace.empty() ? 0.0 : trace.front().t;
  for (const auto& r : trace) {
    const double t = r.t - t0;
    speed.x.push_back(t), speed.y.push_back(std::hypot(r.cmd_vx, r.cmd_vy));
    gamma.x.push_back(t), gamma.y.push_back(r.gamma);
    mu_gamma.x.push_back(t), mu_gamma.y.push_back(r.mu_gamma);
    psi.x.push_back(t), psi.y.push_back(r.psi_push);
  }
  return stacked({linePlot({speed}, {title + ": commanded speed", "t [s]", "m/s"}),
                  linePlot({gamma, mu_gamma}, {"object movement error", "t [s]", "rad"}),
                  linePlot({psi}, {"push activation", "t [s]", ""})});
}

cv::Mat sideBySide(const std::vector<cv::Mat>& images) {
  int h = 0;
  for (const auto& m : images) h = std::max(h, m.rows);
  std::vector<cv::Mat> scaled;
  for (const auto& m : images) {
    cv::Mat s;
    cv::resize(m, s, {std::max(1, m.cols * h / std::max(1, m.rows)), h});
    scaled.push_back(s);
  }
  cv::Mat out;
  if (!scaled.empty()) cv::hconcat(scaled, out);
  return out;
}

cv::Mat stacked(const std::vector<cv::Mat>& images) {
  int w = 0;
  for (const auto& m : images) w = std::max(w, m.cols);
  std::vector<cv::Mat> scaled;
  for (const auto& m : images) {
    cv::Mat s;
    cv::resize(m, s, {w, std::max(1, m.rows * w / std::max(1, m.cols))});
    scaled.push_back(s);
  }
  cv::Mat out;
  if (!scaled.empty()) cv::vconcat(scaled, out);
  return out;
}

}  // namespace cp::eval
