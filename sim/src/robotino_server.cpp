#include "sim/robotino_server.hpp"

// httplib.h: the cp_httplib target carries the CPPHTTPLIB_* macros Debian's
// libcpp-httplib.so was built with (top-level CMakeLists.txt).
#include <httplib.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/clock.hpp"
#include "core/errors.hpp"

namespace cp::sim {

const char* toString(ServerFault f) {
  switch (f) {
    case ServerFault::None: return "none";
    case ServerFault::NoAnswer: return "no-answer";
    case ServerFault::Http500: return "http-500";
    case ServerFault::MalformedJson: return "malformed-json";
    case ServerFault::Slow: return "slow";
  }
  return "unknown";
}

namespace {

constexpr const char* kJson = "application/json";
constexpr const char* kMalformed = "[0.0, 1.0, ";  // truncated on purpose
constexpr const char* kBoundary = "robotinoframe";

/// Parses "[vx, vy, omega]": exactly three finite numbers.
std::optional<cp::Twist2> parseOmnidrive(const std::string& body) {
  const auto j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_array() || j.size() != 3) return std::nullopt;
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    if (!j[i].is_number()) return std::nullopt;
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i])) return std::nullopt;
  }
  return cp::Twist2{v[0], v[1], v[2]};
}

std::string jpegBody(const std::vector<unsigned char>& jpeg) {
  return std::string(reinterpret_cast<const char*>(jpeg.data()), jpeg.size());
}

/// httplib hands every accepted connection to a TaskQueue. Its ThreadPool
/// serves a connection on one worker for the connection's whole life, so 16
/// camera viewers (or 16 idle keep-alive clients) starve every later
/// connection, a stop command included. This queue gives each connection a
/// thread of its own, up to `max_threads`; beyond, connections wait for one.
class ThreadPerConnection : public httplib::TaskQueue {
 public:
  explicit ThreadPerConnection(std::size_t max_threads) : max_(max_threads) {}
  ~ThreadPerConnection() override { shutdown(); }

  void enqueue(std::function<void()> fn) override {
    std::lock_guard lock(mutex_);
    joinFinished();
    if (running_ >= max_) {
      pending_.push_back(std::move(fn));
      return;
    }
    ++running_;
    std::thread t([this, fn = std::move(fn)]() mutable { work(std::move(fn)); });
    const auto id = t.get_id();
    threads_.emplace(id, std::move(t));
  }

  /// Called by httplib after the listener stopped: every connection (the
  /// waiting ones too, so their sockets get closed) runs to its end.
  void shutdown() override {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return running_ == 0; });
    for (auto& [id, t] : threads_)
      if (t.joinable()) t.join();
    threads_.clear();
    finished_.clear();
  }

 private:
  void work(std::function<void()> fn) {
    for (;;) {
      fn();
      std::lock_guard lock(mutex_);
      if (pending_.empty()) {
        finished_.push_back(std::this_thread::get_id());
        --running_;
        idle_.notify_all();
        return;
      }
      fn = std::move(pending_.front());
      pending_.pop_front();
    }
  }

  /// Under the lock: joins threads that have ended (each is about to return).
  void joinFinished() {
    for (const auto id : finished_) {
      auto it = threads_.find(id);
      if (it == threads_.end()) continue;
      it->second.join();
      threads_.erase(it);
    }
    finished_.clear();
  }

  const std::size_t max_;
  std::mutex mutex_;
  std::condition_variable idle_;
  std::size_t running_ = 0;
  std::deque<std::function<void()>> pending_;
  std::map<std::thread::id, std::thread> threads_;
  std::vector<std::thread::id> finished_;
};

}  // namespace

struct RobotinoServer::Impl {
  RobotBackend& backend;
  RobotinoServerParams params;

  std::unique_ptr<httplib::Server> http;
  std::thread listener;
  std::thread watchdog;
  int bound_port = 0;
  std::atomic<bool> serving{false};

  mutable std::mutex mutex;  // record, fault, watchdog state
  std::condition_variable fault_changed;
  std::condition_variable watchdog_wake;
  ServerFault fault = ServerFault::None;
  bool stopping = false;
  bool camera_stalled = false;
  std::optional<ReceivedCommand> last;
  std::deque<double> times;
  std::size_t applied = 0, rejected = 0, requests = 0;
  long watchdog_stops = 0;
  double last_command_time = -1.0;
  bool moving = false;  // a non-zero command is in force

  Impl(RobotBackend& b, RobotinoServerParams p) : backend(b), params(std::move(p)) {
    auto positive = [](double v, const char* name) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw InputError(std::string("sim-server: ") + name + " must be > 0 (got " +
                         std::to_string(v) + ")");
    };
    positive(params.command_timeout, "command_timeout");
    positive(params.watchdog_period, "watchdog_period");
    positive(params.mjpeg_fps, "mjpeg_fps");
    positive(params.slow_delay, "slow_delay");
    positive(params.no_answer_hold, "no_answer_hold");
    if (params.max_connections < 2 || params.max_connections > 10000)
      throw InputError("sim-server: max_connections must be within 2..10000 (got " +
                       std::to_string(params.max_connections) + ")");
    if (params.keep_alive_timeout < 1 || params.keep_alive_timeout > 60)
      throw InputError("sim-server: keep_alive_timeout must be within 1..60 s (got " +
                       std::to_string(params.keep_alive_timeout) + ")");
    if (params.port < 0 || params.port > 65535)
      throw InputError("sim-server: port " + std::to_string(params.port) + " outside 0..65535");
    if (params.host.empty()) throw InputError("sim-server: host must not be empty");
  }

  /// Applies the fault to one request. Returns true when the request was
  /// answered here (and must not be processed).
  bool injectFault(httplib::Response& res, bool& malformed) {
    std::unique_lock lock(mutex);
    ++requests;
    malformed = false;
    switch (fault) {
      case ServerFault::None: return false;
      case ServerFault::NoAnswer: {
        // Hold the request: the client sees no answer and times out.
        fault_changed.wait_for(lock, std::chrono::duration<double>(params.no_answer_hold),
                               [&] { return stopping || fault != ServerFault::NoAnswer; });
        res.status = 503;
        return true;
      }
      case ServerFault::Http500:
        res.status = 500;
        res.set_content("{\"error\": \"injected fault\"}", kJson);
        return true;
      case ServerFault::MalformedJson: malformed = true; return false;
      case ServerFault::Slow: {
        fault_changed.wait_for(lock, std::chrono::duration<double>(params.slow_delay),
                               [&] { return stopping; });
        return false;
      }
    }
    return false;
  }

  void onOmnidrive(const httplib::Request& req, httplib::Response& res) {
    bool malformed = false;
    if (injectFault(res, malformed)) return;
    const auto twist = parseOmnidrive(req.body);
    const double now = monotonicNow();
    std::lock_guard lock(mutex);
    if (stopping) {
      // Shutting down: a connection kept alive must not move the robot.
      res.status = 503;
      return;
    }
    if (!twist) {
      ++rejected;
      res.status = 400;
      res.set_content("{\"error\": \"expected [vx, vy, omega]\"}", kJson);
      return;
    }
    // Under the lock, so the backend sees commands in the recorded order.
    backend.setVelocity(*twist);
    ReceivedCommand rc;
    rc.twist = *twist;
    rc.stamp = now;
    rc.sid = req.has_param("sid") ? req.get_param_value("sid") : "";
    rc.body = req.body;
    rc.content_type = req.get_header_value("Content-Type");
    last = std::move(rc);
    times.push_back(now);
    while (times.size() > params.max_recorded_commands) times.pop_front();
    ++applied;
    last_command_time = now;
    moving = !twist->isZero();
    // Test hook (sim-server --log-level debug): each applied command with its
    // arrival on the monotonic clock, which the process tests share (the
    // dead-man switch's zeros after a crash of `run`, tests/apps), and on the
    // simulated clock (-1 without one), for delays measured in simulated time.
    spdlog::debug("sim-server: omnidrive [{}, {}, {}] at {:.6f} sim {:.6f}", twist->vx, twist->vy, twist->wz, now,
                  backend.simTime().value_or(-1.0));
    res.set_content(malformed ? kMalformed : "{}", kJson);
  }

  void serveJson(httplib::Response& res, const nlohmann::json& j, bool malformed) {
    res.set_content(malformed ? std::string(kMalformed) : j.dump(), kJson);
  }

  void onOdometry(const httplib::Request&, httplib::Response& res) {
    bool malformed = false;
    if (injectFault(res, malformed)) return;
    const auto o = backend.odometry();
    serveJson(res, nlohmann::json(std::vector<double>(o.begin(), o.end())), malformed);
  }

  void onBumper(const httplib::Request&, httplib::Response& res) {
    bool malformed = false;
    if (injectFault(res, malformed)) return;
    serveJson(res, nlohmann::json{{"value", backend.bumper()}}, malformed);
  }

  void onDistances(const httplib::Request&, httplib::Response& res) {
    bool malformed = false;
    if (injectFault(res, malformed)) return;
    serveJson(res, nlohmann::json(backend.distances()), malformed);
  }

  void onPower(const httplib::Request&, httplib::Response& res) {
    bool malformed = false;
    if (injectFault(res, malformed)) return;
    serveJson(res,
              nlohmann::json{{"voltage", params.battery_voltage},
                             {"current", 1.0},
                             {"batteryLow", params.battery_voltage < params.battery_low_below},
                             {"ext_power", false}},
              malformed);
  }

  // `what` names the camera in the 404 body ("overhead", "onboard").
  void onJpeg(httplib::Response& res, const std::vector<unsigned char>& jpeg, const char* what) {
    if (jpeg.empty()) {
      noCamera(res, what);
      return;
    }
    res.set_content(jpegBody(jpeg), "image/jpeg");
  }

  static void noCamera(httplib::Response& res, const char* what) {
    res.status = 404;
    res.set_content(std::string("no ") + what + " camera: this simulated robot was started without one" +
                        (std::string(what) == "onboard" ? " (scene key camera.mount: onboard)" : "") + "\n",
                    "text/plain");
  }

  bool cameraStalled() {
    std::lock_guard lock(mutex);
    return camera_stalled;
  }

  // One camera as a multipart/x-mixed-replace stream at mjpeg_fps: every
  // viewer is a connection with its own thread (ThreadPerConnection), and the
  // frames come from the backend's cache, so viewers never hold up a command.
  // A part starts every period, however long the backend took to give its
  // frame (a camera with latency answers when the frame arrives).
  void onMjpeg(httplib::Response& res, std::function<std::vector<unsigned char>()> frame) {
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / params.mjpeg_fps));
    res.set_content_provider(
        std::string("multipart/x-mixed-replace; boundary=") + kBoundary,
        [this, period, frame = std::move(frame)](size_t, httplib::DataSink& sink) {
          const auto tick = std::chrono::steady_clock::now();
          {
            std::unique_lock lock(mutex);
            if (stopping) return false;
          }
          const auto jpeg = cameraStalled() ? std::vector<unsigned char>{} : frame();
          if (!jpeg.empty()) {
            std::string part = std::string("--") + kBoundary +
                               "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                               std::to_string(jpeg.size()) + "\r\n\r\n";
            part.append(reinterpret_cast<const char*>(jpeg.data()), jpeg.size());
            part += "\r\n";
            if (!sink.is_writable() || !sink.write(part.data(), part.size())) return false;
          }
          std::unique_lock lock(mutex);
          fault_changed.wait_until(lock, tick + period, [&] { return stopping; });
          return !stopping;
        });
  }

  // A single frame of a camera (GET /cam0, /overhead.jpg).
  template <typename FrameFn>
  void onFrame(httplib::Response& res, const FrameFn& frame, const char* what) {
    bool malformed = false;
    if (injectFault(res, malformed)) return;
    if (cameraStalled()) {
      res.status = 503;
      res.set_content("camera stalled", "text/plain");
      return;
    }
    onJpeg(res, frame(), what);
  }

  void watchdogLoop() {
    std::unique_lock lock(mutex);
    while (!stopping) {
      watchdog_wake.wait_for(lock, std::chrono::duration<double>(params.watchdog_period),
                             [&] { return stopping; });
      if (stopping) break;
      const double now = monotonicNow();
      if (moving && now - last_command_time > params.command_timeout) {
        backend.setVelocity(cp::Twist2{});
        moving = false;
        ++watchdog_stops;
      }
    }
  }

  std::unique_ptr<httplib::Server> build() {
    auto s = std::make_unique<httplib::Server>();
    const auto max_connections = static_cast<std::size_t>(params.max_connections);
    s->new_task_queue = [max_connections] { return new ThreadPerConnection(max_connections); };
    // Keep-alive like the robot's web server: the driver reuses one connection.
    s->set_keep_alive_max_count(1000000);
    // Idle connections are closed after this (also bounds how long stop() waits for them).
    s->set_keep_alive_timeout(params.keep_alive_timeout);
    s->set_tcp_nodelay(true);
    // SO_REUSEADDR only (httplib's default adds SO_REUSEPORT, which would let
    // a second server silently share a port that is in use).
    s->set_socket_options([](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
    });
    s->set_read_timeout(1, 0);
    s->set_write_timeout(1, 0);
    s->Post("/data/omnidrive",
            [this](const httplib::Request& q, httplib::Response& r) { onOmnidrive(q, r); });
    s->Get("/data/odometry",
           [this](const httplib::Request& q, httplib::Response& r) { onOdometry(q, r); });
    s->Get("/data/bumper",
           [this](const httplib::Request& q, httplib::Response& r) { onBumper(q, r); });
    s->Get("/data/distancesensorarray",
           [this](const httplib::Request& q, httplib::Response& r) { onDistances(q, r); });
    s->Get("/data/powermanagement",
           [this](const httplib::Request& q, httplib::Response& r) { onPower(q, r); });
    // The onboard camera (the Robotino's own /cam0: one JPEG, image/jpeg) and,
    // like the overhead camera, a stream of it.
    s->Get("/cam0", [this](const httplib::Request&, httplib::Response& r) {
      onFrame(r, [this] { return backend.cameraJpeg(); }, "onboard");
    });
    s->Get("/cam0.mjpg", [this](const httplib::Request&, httplib::Response& r) {
      bool malformed = false;
      if (injectFault(r, malformed)) return;
      // No camera: a clear 404 at once rather than a stream that never sends.
      if (!cameraStalled() && backend.cameraJpeg().empty()) return noCamera(r, "onboard");
      onMjpeg(r, [this] { return backend.cameraJpeg(); });
    });
    s->Get("/overhead.jpg", [this](const httplib::Request&, httplib::Response& r) {
      onFrame(r, [this] { return backend.overheadJpeg(); }, "overhead");
    });
    s->Get("/overhead.mjpg", [this](const httplib::Request&, httplib::Response& r) {
      bool malformed = false;
      if (injectFault(r, malformed)) return;
      onMjpeg(r, [this] { return backend.overheadJpeg(); });
    });
    // The cameras this server has (a corridor_push extension): `run` asks it
    // for a scene whose camera.source is `sim` (pipeline/sim_server_cameras.hpp).
    s->Get("/sim/cameras", [this](const httplib::Request&, httplib::Response& r) {
      bool malformed = false;
      if (injectFault(r, malformed)) return;
      nlohmann::json cameras = nlohmann::json::array();
      if (backend.hasOverheadCamera())
        cameras.push_back({{"mount", "overhead"}, {"stream", "/overhead.mjpg"}, {"still", "/overhead.jpg"}});
      if (backend.hasOnboardCamera())
        cameras.push_back({{"mount", "onboard"}, {"stream", "/cam0.mjpg"}, {"still", "/cam0"}});
      serveJson(r, nlohmann::json{{"cameras", cameras}}, malformed);
    });
    // The movers' truth (a corridor_push extension, for process tests: did
    // anyone get touched?).
    s->Get("/sim/movers", [this](const httplib::Request&, httplib::Response& r) {
      bool malformed = false;
      if (injectFault(r, malformed)) return;
      const auto m = backend.moverTruth();
      if (!m) {
        r.status = 404;
        r.set_content("{\"error\": \"no simulated world\"}", kJson);
        return;
      }
      serveJson(r,
                nlohmann::json{{"movers", m->movers},
                               {"contacts", m->contacts},
                               {"min_gap_m", std::isfinite(m->min_gap_m) ? nlohmann::json(m->min_gap_m) : nlohmann::json()}},
                malformed);
    });
    // Every object's truth (a corridor_push extension, for process tests:
    // where did each object of a room end, which were taken away?).
    s->Get("/sim/objects", [this](const httplib::Request&, httplib::Response& r) {
      bool malformed = false;
      if (injectFault(r, malformed)) return;
      const auto objects = backend.objectTruth();
      if (!objects) {
        r.status = 404;
        r.set_content("{\"error\": \"no simulated world\"}", kJson);
        return;
      }
      nlohmann::json list = nlohmann::json::array();
      for (const ObjectTruth& o : *objects)
        list.push_back({{"index", o.index},
                        {"x", o.pose.x},
                        {"y", o.pose.y},
                        {"yaw", o.pose.yaw},
                        {"centre", {o.centre.x(), o.centre.y()}},
                        {"radius", o.radius},
                        {"removed", o.removed}});
      serveJson(r, nlohmann::json{{"objects", list}}, malformed);
    });
    s->Get("/sim/time", [this](const httplib::Request&, httplib::Response& r) {
      bool malformed = false;
      if (injectFault(r, malformed)) return;
      const auto t = backend.simTime();
      if (!t) {
        r.status = 404;
        r.set_content("{\"error\": \"no simulated clock\"}", kJson);
        return;
      }
      serveJson(r, nlohmann::json{{"time", *t}}, malformed);
    });
    return s;
  }
};

RobotinoServer::RobotinoServer(RobotBackend& backend, RobotinoServerParams params)
    : impl_(std::make_unique<Impl>(backend, std::move(params))) {}

RobotinoServer::~RobotinoServer() { stop(); }

void RobotinoServer::start() {
  if (impl_->serving) return;
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = false;
  }
  impl_->http = impl_->build();
  const int want = impl_->bound_port > 0 ? impl_->bound_port : impl_->params.port;
  int port = want;
  if (want == 0) {
    port = impl_->http->bind_to_any_port(impl_->params.host);
    if (port <= 0)
      throw RuntimeFault("sim-server: cannot bind " + impl_->params.host + " (any port)");
  } else if (!impl_->http->bind_to_port(impl_->params.host, want)) {
    throw RuntimeFault("sim-server: cannot bind " + impl_->params.host + ":" +
                       std::to_string(want) + " (in use, or not an address of this machine)");
  }
  impl_->bound_port = port;
  impl_->serving = true;
  impl_->listener = std::thread([this] { impl_->http->listen_after_bind(); });
  // httplib's stop() does nothing until the listener runs: wait for it, so a
  // stop() right after start() cannot leave the thread blocked in accept().
  const double deadline = monotonicNow() + 5.0;
  while (!impl_->http->is_running() && monotonicNow() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  impl_->watchdog = std::thread([this] { impl_->watchdogLoop(); });
  spdlog::info("sim-server: serving the simulated Robotino at {}", url());
}

void RobotinoServer::setCameraStalled(bool stalled) {
  std::lock_guard lock(impl_->mutex);
  impl_->camera_stalled = stalled;
}

void RobotinoServer::stop() {
  if (!impl_->serving) return;
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
    // No more commands can arrive: like the robot, stop.
    impl_->backend.setVelocity(cp::Twist2{});
    impl_->moving = false;
  }
  impl_->fault_changed.notify_all();
  impl_->watchdog_wake.notify_all();
  impl_->http->stop();
  if (impl_->listener.joinable()) impl_->listener.join();
  if (impl_->watchdog.joinable()) impl_->watchdog.join();
  impl_->http.reset();
  impl_->backend.setVelocity(cp::Twist2{});  // after the last worker is gone
  impl_->serving = false;
}

bool RobotinoServer::running() const { return impl_->serving; }

int RobotinoServer::port() const { return impl_->bound_port; }

std::string RobotinoServer::url() const {
  return "http://" + impl_->params.host + ":" + std::to_string(impl_->bound_port);
}

void RobotinoServer::setFault(ServerFault f) {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->fault = f;
  }
  impl_->fault_changed.notify_all();
}

ServerFault RobotinoServer::fault() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->fault;
}

std::optional<ReceivedCommand> RobotinoServer::lastCommand() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->last;
}

std::vector<double> RobotinoServer::commandTimes() const {
  std::lock_guard lock(impl_->mutex);
  return {impl_->times.begin(), impl_->times.end()};
}

std::size_t RobotinoServer::commandCount() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->applied;
}

std::size_t RobotinoServer::rejectedCount() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->rejected;
}

std::size_t RobotinoServer::requestCount() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->requests;
}

long RobotinoServer::watchdogStops() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->watchdog_stops;
}

void RobotinoServer::clearRecord() {
  std::lock_guard lock(impl_->mutex);
  impl_->last.reset();
  impl_->times.clear();
  impl_->applied = impl_->rejected = impl_->requests = 0;
  impl_->watchdog_stops = 0;
}

}  // namespace cp::sim
