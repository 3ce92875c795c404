#include "pipeline/console.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "console_log_sink.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "planning/map_io.hpp"
#include "planning/planner.hpp"
#include "pipeline/overlay_colours.hpp"
#include "pipeline/push_outputs.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

ui::ConsoleOptions consoleOptions(const ConsoleSetup& setup) {
  ui::ConsoleOptions o;
  const std::string& a = setup.address;
  const auto colon = a.rfind(':');
  const std::string port = colon == std::string::npos ? a : a.substr(colon + 1);
  if (colon != std::string::npos) o.host = a.substr(0, colon);
  try {
    std::size_t used = 0;
    o.port = std::stoi(port, &used);
    if (used != port.size() || o.port < 0 || o.port > 65535) throw std::invalid_argument(port);
  } catch (const std::exception&) {
    throw InputError("--ui: expected [HOST:]PORT with PORT in 0..65535 (got '" + a + "')");
  }
  if (o.host.empty()) throw InputError("--ui: empty HOST in '" + a + "'");
  o.token = setup.token;
  return o;
}

double consoleLinger(const ConsoleSetup& setup, bool interactive) {
  if (setup.linger_s >= 0.0) return setup.linger_s;
  return interactive ? 60.0 : 0.0;
}

namespace {

ui::SceneInfo sceneInfo(const OccupancyGrid& map, const Scene& scene) {
  ui::SceneInfo s;
  // The grid's row 0 is the bottom (y = origin); the page wants an image with row 0 on top.
  cv::Mat img(map.height, map.width, CV_8UC1);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) img.at<std::uint8_t>(map.height - 1 - y, x) = map.blocked(x, y) ? 0 : 254;
  s.map = img;
  s.map_origin = map.origin.position();
  s.map_resolution = map.resolution;
  s.goal = scene.goal;
  s.robot_radius = scene.robot_radius;
  if (scene.object_radius) s.object_radius = *scene.object_radius;
  return s;
}

double orNaN(double v) { return std::isfinite(v) ? v : ui::kUnknown; }

}  // namespace

Console::Console(const ConsoleSetup& setup, const Scene& scene)
    : Console(setup, scene, planning::loadMap(scene.map), /*room_run=*/false) {}

Console::Console(const ConsoleSetup& setup, const Scene& scene, const OccupancyGrid& map)
    : Console(setup, scene, map, /*room_run=*/true) {}

Console::Console(const ConsoleSetup& setup, const Scene& scene, const OccupancyGrid& map, bool room_run)
    : setup_(setup), map_(map), planner_params_(scene.planner), robot_radius_(scene.robot_radius),
      object_radius_guess_(scene.object_radius.value_or(0.2)), room_run_(room_run) {
  server_ = std::make_unique<ui::ConsoleServer>(consoleOptions(setup));
  goal_ = scene.goal;
  // On the console's stop worker, which nothing else queues on: the zero
  // goes out now, before the next tick, even while the loop's own command
  // is in flight. The loop itself sees server_->stopRequested() at once.
  server_->onStop([this] {
    stop_ = true;
    if (safety_) safety_->operatorStop("console Stop");
  });
  if (setup.hold) {
    // A room's goals are its objects' own: no goal is taken from the page.
    if (!room_run_) server_->onGoal([this](double x, double y) { return checkGoal(x, y); });
    server_->onStart([this] {
      if (!stop_) started_ = true;  // a Stop is final: nothing starts after it
    });
  }
  last_scene_ = sceneInfo(map_, scene);
  server_->setScene(last_scene_);
  server_->start();
  if (!setup.hold) server_->markStarted();
  forwardWarnings([this](const ui::LogLine& line) { log(line); });
  std::printf("ui: %s\n", server_->url().c_str());
  std::fflush(stdout);
}

Console::~Console() {
  forwardWarnings({});
  // The push is over and the robot stopped: the console stays up for review
  // (the end state, the summary, the plots) until the linger ends or Ctrl-C
  // (which StopGuard turns into stopRequested(); a Ctrl-C that ended the
  // push ends this at once too).
  // An operator at a terminal: both ends of it (a test or script that
  // redirects the output to a file is not held up).
  const double linger = consoleLinger(setup_, isatty(STDIN_FILENO) == 1 && isatty(STDOUT_FILENO) == 1);
  const bool review = linger > 0.0 && !robot_io::StopGuard::stopRequested();
  if (review) {
    std::printf("ui: the push has ended; the console stays up at %s for %.0f s (Ctrl-C ends it)\n",
                server_->url().c_str(), linger);
    std::fflush(stdout);
    const double until = monotonicNow() + linger;
    while (monotonicNow() < until && !robot_io::StopGuard::stopRequested())
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // Open pages poll every 100 ms: let them see the end before the server goes
  // (the robot was stopped before; only the exit waits). After a review they
  // have; and a Ctrl-C leaves StopGuard's 3 s to exit.
  if (!review) server_->lingerForPages(2.0);
  server_->stop();
}

void Console::watchRobot(robot_io::Driver& driver, const std::string& kind) {
  driver_ = &driver;
  driver_kind_ = kind;
}

void Console::bind(SessionControl& control, robot_io::SafetyLayer& safety) {
  safety_ = &safety;
  auto previous_stop = control.stop_requested;
  control.stop_requested = [this, previous_stop] {
    return stop_.load() || server_->stopRequested() || (previous_stop && previous_stop());
  };
  if (setup_.hold) {
    control.holding = [this] { return !started_.load(); };
    if (!room_run_) control.goal = [this] {
      std::lock_guard lock(mutex_);
      return goal_;
    };
  }
}

std::optional<std::string> Console::checkGoal(double x, double y) {
  const Vec2 g(x, y);
  int cx, cy;
  map_.worldToCell(g, cx, cy);
  if (!map_.inBounds(cx, cy)) return "goal (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the map";
  if (map_.blocked(cx, cy)) return "goal (" + std::to_string(x) + ", " + std::to_string(y) + ") lies in an obstacle";
  std::optional<Vec2> object;
  double radius = object_radius_guess_;
  {
    std::lock_guard lock(mutex_);
    object = object_;
    if (object_radius_ > 0.0) radius = object_radius_;
  }
  if (object) {
    // Can the object get there? The same planner the push will use.
    try {
      planning::Planner planner(map_, planner_params_);
      planner.plan(*object, g, radius);
    } catch (const std::exception& e) {
      return std::string("goal cannot be reached: ") + e.what();
    }
  }
  std::lock_guard lock(mutex_);
  goal_ = g;
  return std::nullopt;
}

void Console::onPlan(const PlanInfo& plan) {
  ui::SceneInfo s = sceneInfo(map_, Scene{});
  for (const Vec2& p : plan.corridor.path().points()) s.path.push_back(p);
  for (std::size_t i = 0; i < plan.corridor.path().size(); ++i) s.corridor_widths.push_back(plan.corridor.widthAt(i));
  s.goal = plan.goal;
  s.robot_radius = plan.robot_radius;
  s.object_radius = plan.object_radius;
  {
    std::lock_guard lock(mutex_);
    s.room = room_;
    last_scene_ = s;
  }
  server_->setScene(s);
  server_->markStarted();
}

void Console::showRoom(std::vector<ui::RoomObjectView> room) {
  ui::SceneInfo s;
  {
    std::lock_guard lock(mutex_);
    room_ = std::move(room);
    last_scene_.room = room_;
    s = last_scene_;
  }
  server_->setScene(s);
}

void Console::endRoom(const nlohmann::json& summary) { server_->publishEnd(summary); }

void Console::onTick(const TickRecord& tick) {
  const TickState& st = tick.state;
  if (t0_ < 0) t0_ = st.t;
  if (st.object_ok) {
    std::lock_guard lock(mutex_);
    object_ = st.object;
    object_radius_ = st.object_radius;
  }
  ui::TickInfo t;
  t.t = st.t - t0_;
  // The push's clock (summary.json's time_s) starts at its first tick.
  if (tick.out && push_t0_ < 0) push_t0_ = st.t;
  if (tick.out) t.push_t = st.t - push_t0_;
  if (driver_) {
    ui::RobotLink link;
    link.driver = driver_kind_;
    link.state = robot_io::toString(driver_->state());
    link.error = driver_->lastError();
    link.bumper = driver_->bumper();
    if (const auto power = driver_->power()) link.battery_v = power->voltage, link.battery_low = power->battery_low;
    t.link = link;
  }
  t.state = tick.row.state.empty() ? "waiting" : tick.row.state;
  if (!tick.out) t.state = setup_.hold && !started_ ? "holding" : "waiting";
  t.robot = st.robot;
  t.robot_ok = st.robot_ok;
  if (st.object_ok) t.object = st.object, t.object_radius = st.object_radius;
  t.object_ok = st.object_ok;
  t.command = tick.sent;
  t.speed = std::hypot(tick.sent.vx, tick.sent.vy);
  if (tick.out) {
    const control::SkillOutput& o = *tick.out;
    t.reason = o.reason;
    if (isFinite(o.target)) t.target = o.target;
    t.gamma = orNaN(o.gamma);
    t.mu_gamma = orNaN(o.mu_gamma);
    t.psi_push = orNaN(o.psi_push);
    t.alpha = orNaN(o.alpha);
    t.mu_alpha = orNaN(o.mu_alpha);
    t.sigma_alpha = orNaN(o.sigma_alpha);
  }
  for (const MovingObstacle& m : st.movers.movers) t.movers.push_back({m.position, m.velocity, m.radius});
  t.monitor = tick.row.monitor;
  t.monitor_scale = orNaN(tick.row.monitor_scale);
  if (tick.monitor && tick.monitor->direction.norm() > 0.5)
    t.zone = ui::MonitorZone{tick.monitor->direction, tick.monitor->stop_distance, tick.monitor->slowdown_distance,
                             tick.monitor->object_swept};
  t.timings = {orNaN(st.times.detect_ms), orNaN(st.times.estimate_ms), orNaN(st.times.skill_ms),
               orNaN(st.times.send_ms)};
  server_->publishTick(t);
}

void Console::onFrame(const cv::Mat& overlay, const TickRecord&) {
  // The legend on a copy: the frame is the session's, shared with the others.
  overlay.copyTo(frame_);
  drawOverlayLegend(frame_);
  server_->publishFrame(frame_);
}

void Console::onEnd(const SessionResult& r) {
  // Exactly what summary.json says: the page's end message reads it. A
  // room's push is one of many: its end is endRoom's.
  if (!room_run_) server_->publishEnd(summaryJson(r));
}

}  // namespace cp::pipeline
