#include "fake_session.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

namespace cp::ui::testing {

namespace {

constexpr double kResolution = 0.05;
constexpr int kMapW = 200, kMapH = 120;  // 10 m x 6 m
constexpr double kDt = 0.05;             // simulated seconds per step
constexpr double kSpeed = 0.4;           // m/s along the path
constexpr double kRobotRadius = 0.23, kObjectRadius = 0.15;
const Vec2 kStart(1.2, 1.5);

bool inObstacle(double x, double y) {
  return x >= FakeSession::kObstacleX0 && x <= FakeSession::kObstacleX1 &&
         y >= FakeSession::kObstacleY0 && y <= FakeSession::kObstacleY1;
}

cv::Mat makeMap() {
  cv::Mat map(kMapH, kMapW, CV_8UC1, cv::Scalar(254));
  cv::rectangle(map, cv::Rect(0, 0, kMapW, kMapH), cv::Scalar(0), 3);
  const auto px = [](double x) { return static_cast<int>(std::lround(x / kResolution)); };
  const auto py = [](double y) { return kMapH - static_cast<int>(std::lround(y / kResolution)); };
  cv::rectangle(map, cv::Point(px(FakeSession::kObstacleX0), py(FakeSession::kObstacleY1)),
                cv::Point(px(FakeSession::kObstacleX1), py(FakeSession::kObstacleY0)),
                cv::Scalar(0), cv::FILLED);
  return map;
}

// A smooth path from a to b that passes below the obstacle: a quadratic
// Bezier curve whose control point lies under the obstacle's lower edge.
std::vector<Vec2> planPath(const Vec2& a, const Vec2& b) {
  const Vec2 c(0.5 * (FakeSession::kObstacleX0 + FakeSession::kObstacleX1),
               std::min(a.y(), b.y()) - 0.5);
  std::vector<Vec2> path;
  const int n = 80;
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    path.push_back((1 - u) * (1 - u) * a + 2 * (1 - u) * u * c + u * u * b);
  }
  return path;
}

Vec2 pointAt(const std::vector<Vec2>& path, double s, Vec2* tangent) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const double len = d.norm();
    if (s <= len || i + 1 == path.size()) {
      if (tangent) *tangent = len > 0 ? Vec2(d / len) : Vec2(1, 0);
      return path[i - 1] + d * std::min(1.0, s / std::max(len, 1e-9));
    }
    s -= len;
  }
  if (tangent) *tangent = Vec2(1, 0);
  return path.back();
}

double pathLength(const std::vector<Vec2>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

}  // namespace

FakeSession::FakeSession(ConsoleServer& server, double wall_step_s)
    : server_(server), wall_step_s_(wall_step_s) {
  server_.onGoal([this](double x, double y) { return onGoal(x, y); });
  server_.onStart([this] {
    ++starts_;
    started_ = true;
  });
  server_.onStop([this] {
    if (stops_++ == 0)
      first_stop_ms_ = std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
    stopped_ = true;  // the app would zero the robot here
  });
  replan(Vec2(8.5, 2.0));
}

FakeSession::~FakeSession() { join(); }

std::optional<std::string> FakeSession::onGoal(double x, double y) {
  std::ostringstream where;
  where.precision(3);
  where << "(" << x << ", " << y << ")";
  if (x < 0.3 || y < 0.3 || x > kMapW * kResolution - 0.3 || y > kMapH * kResolution - 0.3)
    return "goal " + where.str() + " is off the map";
  if (inObstacle(x, y)) return "goal " + where.str() + " lies in an obstacle";
  if (started_) return "goal: the push has started; stop first";
  replan(Vec2(x, y));
  return std::nullopt;
}

void FakeSession::replan(const Vec2& goal) {
  SceneInfo scene;
  scene.map = makeMap();
  scene.map_origin = Vec2(0, 0);
  scene.map_resolution = kResolution;
  {
    std::lock_guard lock(mutex_);
    path_ = planPath(kStart + Vec2(0.4, 0.0), goal);
    goal_ = goal;
    scene.path = path_;
  }
  scene.corridor_widths.assign(scene.path.size(), 1.2);
  scene.goal = goal;
  scene.robot_radius = kRobotRadius;
  scene.object_radius = kObjectRadius;
  server_.setScene(scene);
}

std::optional<Vec2> FakeSession::acceptedGoal() const {
  std::lock_guard lock(mutex_);
  return goal_;
}

double FakeSession::simTime() const {
  std::lock_guard lock(mutex_);
  return t_;
}

void FakeSession::run() {
  thread_ = std::thread([this] { loop(); });
}

void FakeSession::join() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
}

void FakeSession::loop() {
  while (!quit_) {
    TickInfo tick;
    {
      std::lock_guard lock(mutex_);
      const bool moving = started_ && !stopped_ && s_ < pathLength(path_);
      if (moving) s_ = std::min(s_ + kSpeed * kDt, pathLength(path_));
      if (started_) t_ += kDt;
      Vec2 tangent;
      const Vec2 object = pointAt(path_, s_, &tangent);
      const Vec2 robot = object - (kRobotRadius + kObjectRadius + 0.02) * tangent;
      tick.t = t_;
      tick.state = stopped_ ? "stopped" : !started_ ? "waiting" : moving ? "push" : "done";
      tick.reason = stopped_ ? "stopped by the operator"
                    : !started_ ? "holding: set a goal, then Start"
                    : moving   ? "pushing along the corridor"
                               : "object within tolerance of the goal";
      tick.robot = Pose2{robot.x(), robot.y(), std::atan2(tangent.y(), tangent.x())};
      tick.robot_ok = true;
      tick.object = object;
      tick.object_radius = kObjectRadius;
      // A person standing beside the path, for the map's movers.
      tick.movers.push_back({pointAt(path_, 0.5 * pathLength(path_), nullptr) + Vec2(0.0, 0.8), Vec2::Zero(), 0.25});
      tick.object_ok = true;
      tick.target = pointAt(path_, s_ + 0.5, nullptr);
      const double v = moving ? kSpeed : 0.0;
      tick.command = Twist2{v, 0.02 * std::sin(t_), 0.0};
      tick.speed = v;
      // The collision monitor's zones while pushing: the robot and the object swept along the path.
      if (moving) tick.zone = cp::ui::MonitorZone{tangent, 0.35, 0.5, true};
      tick.gamma = moving ? 0.15 * std::sin(0.7 * t_) : 0.0;
      tick.mu_gamma = 0.05 * std::tanh(t_ / 10.0);
      tick.alpha = M_PI + 0.35 * std::sin(1.3 * t_);
      tick.mu_alpha = M_PI;
      tick.sigma_alpha = 0.6 - 0.3 * std::tanh(t_ / 20.0);
      const double d = tick.alpha - tick.mu_alpha;
      tick.psi_push = std::exp(-d * d / (2 * tick.sigma_alpha * tick.sigma_alpha));
      tick.timings = StageTimings{4.0 + std::sin(t_), 0.3, 0.05, 0.8};
    }
    server_.publishTick(tick);
    server_.publishFrame(renderOverlay());
    std::this_thread::sleep_for(std::chrono::duration<double>(wall_step_s_));
  }
  server_.publishEnd({{"delivered", false}, {"stopped_by_operator", stopped_.load()}});
}

cv::Mat FakeSession::renderOverlay() const {
  // A 320x192 "camera" looking straight down on the room.
  cv::Mat img(192, 320, CV_8UC3, cv::Scalar(60, 60, 60));
  const double k = 32.0;  // px per metre
  const auto px = [&](const Vec2& p) {
    return cv::Point(static_cast<int>(p.x() * k), static_cast<int>(192 - p.y() * k));
  };
  std::lock_guard lock(mutex_);
  for (std::size_t i = 1; i < path_.size(); ++i)
    cv::line(img, px(path_[i - 1]), px(path_[i]), cv::Scalar(255, 160, 60), 2);
  Vec2 tangent;
  const Vec2 object = pointAt(path_, s_, &tangent);
  cv::circle(img, px(object), static_cast<int>(kObjectRadius * k), cv::Scalar(230, 120, 190), -1);
  cv::circle(img, px(object - (kRobotRadius + kObjectRadius) * tangent),
             static_cast<int>(kRobotRadius * k), cv::Scalar(60, 140, 240), 2);
  cv::putText(img, "t=" + std::to_string(t_).substr(0, 5), cv::Point(6, 18),
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
  return img;
}

}  // namespace cp::ui::testing
