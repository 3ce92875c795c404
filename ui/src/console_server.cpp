#include "ui/console_server.hpp"

#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <cctype>
#include <cmath>
#include <thread>
#include <variant>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "access_rules.hpp"
#include "console_state.hpp"
#include "core/errors.hpp"
#include "frame_encoder.hpp"
#include "web_assets.hpp"

namespace cp::ui {

using nlohmann::json;

namespace {

constexpr const char* kBoundary = "cpconsoleframe";

void replyJson(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void replyError(httplib::Response& res, int status, const std::string& message) {
  replyJson(res, status, {{"error", message}});
}

/// The goal of a POST /api/goal body, or a message naming what is wrong.
std::variant<Vec2, std::string> parseGoal(const std::string& body) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::parse_error& e) {
    return std::string("goal: body is not JSON (") + e.what() + "); expected {\"x\": X, \"y\": Y}";
  }
  if (!j.is_object()) return std::string("goal: body must be an object {\"x\": X, \"y\": Y}");
  double xy[2] = {0.0, 0.0};
  const char* names[2] = {"x", "y"};
  for (int i = 0; i < 2; ++i) {
    const auto it = j.find(names[i]);
    if (it == j.end()) return std::string("goal: field '") + names[i] + "' is missing";
    if (!it->is_number())
      return std::string("goal: field '") + names[i] + "' must be a number, got " + it->dump();
    xy[i] = it->get<double>();
    if (!std::isfinite(xy[i]))
      return std::string("goal: field '") + names[i] + "' must be finite";
  }
  return Vec2(xy[0], xy[1]);
}

/// Holds one of the bounded MJPEG stream slots for as long as it lives.
class StreamSlot {
 public:
  explicit StreamSlot(std::atomic<int>& count) : count_(count) {}
  ~StreamSlot() { --count_; }
  StreamSlot(const StreamSlot&) = delete;
  StreamSlot& operator=(const StreamSlot&) = delete;

 private:
  std::atomic<int>& count_;
};

}  // namespace

struct ConsoleServer::Impl {
  ConsoleOptions options;
  ConsoleState state;
  FrameEncoder encoder;
  GoalHandler on_goal;
  std::function<void()> on_start, on_stop;
  std::atomic<int> streams{0};
  std::atomic<bool> stopping{false};
  std::unique_ptr<httplib::Server> http;
  std::thread listener;
  int bound_port = 0;

  explicit Impl(ConsoleOptions o)
      : options(std::move(o)), state(options.history_capacity), encoder(options.jpeg_quality) {}

  bool authorised(const httplib::Request& req) const {
    if (options.token.empty()) return true;
    if (const auto t = bearerToken(req.get_header_value("Authorization")))
      if (tokensEqual(*t, options.token)) return true;
    if (req.has_param("token") && tokensEqual(req.get_param_value("token"), options.token))
      return true;
    if (const auto t = cookieValue(req.get_header_value("Cookie"), kTokenCookie))
      if (tokensEqual(*t, options.token)) return true;
    return false;
  }

  void serveAsset(const httplib::Request& req, httplib::Response& res) const {
    const WebAsset* asset = findWebAsset(req.path);
    if (!asset) {
      replyError(res, 404, "no such page: " + req.path);
      return;
    }
    res.set_content(reinterpret_cast<const char*>(asset->data), asset->size,
                    std::string(asset->mime));
    res.set_header("Cache-Control", "no-cache");
    // Opened with ?token=T: the page's own requests (scripts, styles, the
    // video) then carry the token as a cookie.
    if (!options.token.empty() && req.has_param("token"))
      res.set_header("Set-Cookie", std::string(kTokenCookie) + "=" + options.token +
                                       "; Path=/; HttpOnly; SameSite=Strict");
  }

  void onGoalRequest(const httplib::Request& req, httplib::Response& res) {
    const auto parsed = parseGoal(req.body);
    if (const auto* message = std::get_if<std::string>(&parsed)) {
      replyError(res, 400, *message);
      return;
    }
    const Vec2 goal = std::get<Vec2>(parsed);
    if (!on_goal) {
      replyError(res, 409, "goal: this session does not take goals from the console");
      return;
    }
    if (const auto refusal = on_goal(goal.x(), goal.y())) {
      replyError(res, 400, *refusal);
      return;
    }
    state.setGoal(goal);
    replyJson(res, 200, {{"goal", {{"x", goal.x()}, {"y", goal.y()}}}});
  }

  void onStartRequest(httplib::Response& res) {
    if (!on_start) {
      replyError(res, 409, "start: this session starts on its own");
      return;
    }
    if (state.started()) {
      replyError(res, 409, "start: already started");
      return;
    }
    on_start();
    state.markStarted();
    replyJson(res, 200, {{"started", true}});
  }

  void onStopRequest(httplib::Response& res) {
    // Synchronously, before the reply: the app zeros the robot in there.
    if (on_stop) on_stop();
    state.markStopped();
    replyJson(res, 200, {{"stopped", true}});
  }

  void onVideo(httplib::Response& res) {
    if (++streams > options.max_streams) {
      --streams;
      replyError(res, 503, "video: " + std::to_string(options.max_streams) +
                               " viewers already; close one and reload");
      return;
    }
    auto slot = std::make_shared<StreamSlot>(streams);
    auto last = std::make_shared<std::uint64_t>(0);
    auto next_due = std::make_shared<std::chrono::steady_clock::time_point>();
    const auto min_period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.max_video_fps > 0 ? 1.0 / options.max_video_fps : 0.0));
    res.set_header("Cache-Control", "no-cache, no-store");
    res.set_content_provider(
        std::string("multipart/x-mixed-replace; boundary=") + kBoundary,
        [this, slot, last, next_due, min_period](std::size_t, httplib::DataSink& sink) {
          // Pace the stream (this is the viewer's own worker thread), in
          // short sleeps so that stop() ends it promptly.
          while (std::chrono::steady_clock::now() < *next_due && !stopping)
            std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
                *next_due - std::chrono::steady_clock::now(), std::chrono::milliseconds(50)));
          const EncodedFrame frame = encoder.waitNewer(*last, 0.25);
          if (stopping || encoder.isShutdown()) return false;
          if (frame.seq == *last || !frame.jpeg) return sink.is_writable();
          *last = frame.seq;
          *next_due = std::chrono::steady_clock::now() + min_period;
          std::string part = std::string("--") + kBoundary +
                             "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                             std::to_string(frame.jpeg->size()) + "\r\n\r\n";
          part += *frame.jpeg;
          part += "\r\n";
          return sink.is_writable() && sink.write(part.data(), part.size());
        });
  }

  std::unique_ptr<httplib::Server> build() {
    auto s = std::make_unique<httplib::Server>();
    const auto workers = static_cast<std::size_t>(std::max(4, options.worker_threads));
    s->new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
    // Idle keep-alive connections hold a worker: let them go soon (the page
    // polls every 100-250 ms, so its connections are rarely idle that long).
    s->set_keep_alive_timeout(2);
    s->set_read_timeout(2, 0);
    s->set_write_timeout(2, 0);
    s->set_tcp_nodelay(true);
    // SO_REUSEADDR only: SO_REUSEPORT (httplib's default) would let a second
    // server silently share a port already in use.
    s->set_socket_options([](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
    });
    s->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (authorised(req)) return httplib::Server::HandlerResponse::Unhandled;
      res.set_header("WWW-Authenticate", "Bearer");
      replyError(res, 401,
                 "this console needs its token: open " + req.path +
                     "?token=... or send 'Authorization: Bearer ...' (see --ui-token)");
      return httplib::Server::HandlerResponse::Handled;
    });
    s->Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
      replyJson(res, 200, state.stateJson(encoder.latest().seq));
    });
    s->Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
      replyJson(res, 200, state.sceneJson());
    });
    s->Get("/api/map.png", [this](const httplib::Request&, httplib::Response& res) {
      const std::string png = state.mapPng();
      if (png.empty()) return replyError(res, 404, "map: no map yet");
      res.set_content(png, "image/png");
    });
    s->Get("/api/history", [this](const httplib::Request& req, httplib::Response& res) {
      std::uint64_t since = 0;
      if (req.has_param("since")) {
        try {
          since = std::stoull(req.get_param_value("since"));
        } catch (const std::exception&) {
          return replyError(res, 400, "history: 'since' must be a tick number, got '" +
                                          req.get_param_value("since") + "'");
        }
      }
      replyJson(res, 200, state.historyJson(since));
    });
    s->Get("/api/frame.jpg", [this](const httplib::Request&, httplib::Response& res) {
      const EncodedFrame frame = encoder.latest();
      if (!frame.jpeg) return replyError(res, 404, "video: no frame yet");
      res.set_content(*frame.jpeg, "image/jpeg");
    });
    s->Post("/api/goal", [this](const httplib::Request& req, httplib::Response& res) {
      onGoalRequest(req, res);
    });
    s->Post("/api/start",
            [this](const httplib::Request&, httplib::Response& res) { onStartRequest(res); });
    s->Post("/api/stop",
            [this](const httplib::Request&, httplib::Response& res) { onStopRequest(res); });
    s->Get("/video.mjpg", [this](const httplib::Request&, httplib::Response& res) { onVideo(res); });
    s->Get(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) {
      serveAsset(req, res);
    });
    return s;
  }
};

ConsoleServer::ConsoleServer(ConsoleOptions options) {
  if (options.token.empty() && !isLoopbackHost(options.host))
    throw InputError("--ui: host '" + options.host +
                     "' is reachable from other machines; give --ui-token TOKEN (every request "
                     "must then carry it), or bind 127.0.0.1");
  for (const char c : options.token) {
    // The token travels in a header, a query and a cookie: keep it to
    // characters that need no escaping in any of them.
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                    c == '.' || c == '~';
    if (!ok)
      throw InputError("--ui-token: only letters, digits and - _ . ~ are allowed, got '" +
                       std::string(1, c) + "'");
  }
  if (options.port < 0 || options.port > 65535)
    throw InputError("--ui: port " + std::to_string(options.port) + " is not in 0..65535");
  impl_ = std::make_unique<Impl>(std::move(options));
}

ConsoleServer::~ConsoleServer() { stop(); }

void ConsoleServer::onGoal(GoalHandler handler) { impl_->on_goal = std::move(handler); }
void ConsoleServer::onStart(std::function<void()> handler) { impl_->on_start = std::move(handler); }
void ConsoleServer::onStop(std::function<void()> handler) { impl_->on_stop = std::move(handler); }

void ConsoleServer::start() {
  if (impl_->http) return;
  impl_->stopping = false;
  impl_->http = impl_->build();
  const auto& host = impl_->options.host;
  int port = impl_->options.port;
  if (port == 0) {
    port = impl_->http->bind_to_any_port(host);
    if (port <= 0) throw RuntimeFault("ui: cannot bind " + host + " (any port)");
  } else if (!impl_->http->bind_to_port(host, port)) {
    throw RuntimeFault("ui: cannot bind " + host + ":" + std::to_string(port) +
                       " (in use, or not an address of this machine)");
  }
  impl_->bound_port = port;
  impl_->listener = std::thread([this] { impl_->http->listen_after_bind(); });
  // httplib's stop() does nothing until the listener runs: wait for it, so a
  // stop() right after start() cannot leave the thread blocked in accept().
  for (int i = 0; i < 500 && !impl_->http->is_running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

void ConsoleServer::stop() {
  if (!impl_ || !impl_->http) return;
  impl_->stopping = true;
  impl_->encoder.shutdown();  // wakes every stream, which then ends
  impl_->http->stop();
  if (impl_->listener.joinable()) impl_->listener.join();
  impl_->http.reset();
}

std::string ConsoleServer::url() const {
  const auto& host = impl_->options.host;
  const bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(impl_->bound_port) +
         "/";
}

int ConsoleServer::port() const { return impl_->bound_port; }

void ConsoleServer::setScene(const SceneInfo& scene) { impl_->state.setScene(scene); }
void ConsoleServer::publishTick(const TickInfo& tick) { impl_->state.publishTick(tick); }
void ConsoleServer::publishFrame(const cv::Mat& overlay_bgr) { impl_->encoder.publish(overlay_bgr); }
void ConsoleServer::publishEnd(const nlohmann::json& summary) { impl_->state.publishEnd(summary); }
void ConsoleServer::markStarted() { impl_->state.markStarted(); }

}  // namespace cp::ui
