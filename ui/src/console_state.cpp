#include "console_state.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "console_json.hpp"

namespace cp::ui {

using nlohmann::json;

ConsoleState::ConsoleState(std::size_t history_capacity)
    : ring_(history_capacity > 0 ? history_capacity : 1) {}

void ConsoleState::setScene(const SceneInfo& scene) {
  SceneInfo copy = scene;
  copy.map = scene.map.clone();  // the caller may reuse its buffer
  std::lock_guard lock(mutex_);
  scene_ = std::move(copy);
  if (scene_.goal) goal_ = scene_.goal;
  ++scene_version_;
}

void ConsoleState::publishTick(const TickInfo& tick) {
  std::lock_guard lock(mutex_);
  latest_ = tick;
  ring_[next_seq_ % ring_.size()] = tick;
  ++next_seq_;
}

void ConsoleState::publishEnd(const json& summary) {
  std::lock_guard lock(mutex_);
  ended_ = true;
  summary_ = summary;
}

void ConsoleState::publishLog(const LogLine& line, std::size_t capacity) {
  std::lock_guard lock(mutex_);
  log_.push_back(line);
  if (latest_ && !std::isfinite(log_.back().t)) log_.back().t = latest_->t;
  while (log_.size() > capacity) log_.pop_front();
  ++log_next_;
}

void ConsoleState::setGoal(const Vec2& goal) {
  std::lock_guard lock(mutex_);
  goal_ = goal;
}

void ConsoleState::markStarted() {
  std::lock_guard lock(mutex_);
  started_ = true;
}

void ConsoleState::markStopped() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
}

bool ConsoleState::started() const {
  std::lock_guard lock(mutex_);
  return started_;
}

json ConsoleState::stateJson(std::uint64_t frame_seq) const {
  std::optional<TickInfo> latest;
  json out;
  {
    std::lock_guard lock(mutex_);
    latest = latest_;
    out["goal"] = goal_ ? vecJson(*goal_) : json(nullptr);
    out["started"] = started_;
    out["stopped"] = stopped_;
    out["ended"] = ended_;
    out["summary"] = summary_;
    out["scene_version"] = scene_version_;
    out["history_next"] = next_seq_;
    json log = json::array();
    for (const LogLine& l : log_) log.push_back({{"level", l.level}, {"text", l.text}, {"t", l.t}});
    out["log"] = std::move(log);
    out["log_next"] = log_next_;
  }
  out["frame_seq"] = frame_seq;
  if (latest) {
    out.update(tickJson(*latest));
  } else {
    out["t"] = nullptr;
    out["state"] = "waiting";
    out["reason"] = "no tick yet";
  }
  return out;
}

json ConsoleState::sceneJson() const {
  SceneInfo scene;
  std::uint64_t version = 0;
  {
    std::lock_guard lock(mutex_);
    // Copy without the pixels: the map image goes out as PNG separately.
    scene.map_origin = scene_.map_origin;
    scene.map_resolution = scene_.map_resolution;
    scene.path = scene_.path;
    scene.corridor_widths = scene_.corridor_widths;
    scene.goal = scene_.goal;
    scene.robot_radius = scene_.robot_radius;
    scene.object_radius = scene_.object_radius;
    scene.room = scene_.room;
    scene.map = scene_.map;  // shares the buffer (cv::Mat is reference counted); only size is read
    version = scene_version_;
  }
  json out = cp::ui::sceneJson(scene);
  out["version"] = version;
  return out;
}

std::string ConsoleState::mapPng() const {
  cv::Mat map;
  std::uint64_t version = 0;
  {
    std::lock_guard lock(mutex_);
    map = scene_.map;  // reference: setScene replaces, never writes into, this buffer
    version = scene_version_;
  }
  std::lock_guard png_lock(png_mutex_);
  if (png_version_ != version || png_.empty()) {
    std::vector<unsigned char> bytes;
    if (!map.empty()) cv::imencode(".png", map, bytes);
    png_.assign(bytes.begin(), bytes.end());
    png_version_ = version;
  }
  return png_;
}

json ConsoleState::historyJson(std::uint64_t since) const {
  std::vector<TickInfo> ticks;
  std::uint64_t first = 0, next = 0;
  {
    std::lock_guard lock(mutex_);
    next = next_seq_;
    const std::uint64_t oldest = next_seq_ > ring_.size() ? next_seq_ - ring_.size() : 0;
    // A client ahead of us (the server restarted) starts again from the oldest.
    first = since > next_seq_ ? oldest : std::max(since, oldest);
    ticks.reserve(static_cast<std::size_t>(next_seq_ - first));
    for (std::uint64_t n = first; n < next_seq_; ++n) ticks.push_back(ring_[n % ring_.size()]);
  }
  // Columns, the shape uPlot plots directly.
  json t = json::array(), push_t = json::array(), rx = json::array(), ry = json::array(), ryaw = json::array(),
       ox = json::array(), oy = json::array(), tx = json::array(), ty = json::array(),
       speed = json::array(), gamma = json::array(), mu_gamma = json::array(),
       psi = json::array(), alpha = json::array(), mu_alpha = json::array(),
       sigma_alpha = json::array(), state = json::array();
  const double nan = kUnknown;
  for (const TickInfo& k : ticks) {
    t.push_back(k.t);
    push_t.push_back(k.push_t);
    rx.push_back(k.robot_ok ? k.robot.x : nan);
    ry.push_back(k.robot_ok ? k.robot.y : nan);
    ryaw.push_back(k.robot_ok ? k.robot.yaw : nan);
    ox.push_back(k.object_ok ? k.object.x() : nan);
    oy.push_back(k.object_ok ? k.object.y() : nan);
    tx.push_back(k.target ? k.target->x() : nan);
    ty.push_back(k.target ? k.target->y() : nan);
    speed.push_back(k.speed);
    gamma.push_back(k.gamma);
    mu_gamma.push_back(k.mu_gamma);
    psi.push_back(k.psi_push);
    alpha.push_back(k.alpha);
    mu_alpha.push_back(k.mu_alpha);
    sigma_alpha.push_back(k.sigma_alpha);
    state.push_back(k.state);
  }
  return {{"first", first},
          {"next", next},
          {"columns",
           {{"t", t}, {"push_t", push_t}, {"robot_x", rx}, {"robot_y", ry}, {"robot_yaw", ryaw},
            {"object_x", ox}, {"object_y", oy}, {"target_x", tx}, {"target_y", ty},
            {"speed", speed}, {"gamma", gamma}, {"mu_gamma", mu_gamma}, {"psi_push", psi},
            {"alpha", alpha}, {"mu_alpha", mu_alpha}, {"sigma_alpha", sigma_alpha},
            {"state", state}}}};
}

}  // namespace cp::ui
