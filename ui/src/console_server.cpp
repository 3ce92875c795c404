#include "ui/console_server.hpp"

#include <arpa/inet.h>
#include <microhttpd.h>
#include <netdb.h>
#include <netinet/in.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>
#include <variant>

#include <nlohmann/json.hpp>

#include "access_rules.hpp"
#include "connection_guard.hpp"
#include "console_state.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "deferred_replies.hpp"
#include "frame_encoder.hpp"
#include "mjpeg_streams.hpp"
#include "serial_worker.hpp"
#include "web_assets.hpp"

namespace cp::ui {

using nlohmann::json;

namespace {

/// s between two rounds of the housekeeping thread: request deadlines and
/// waiting video streams (a 15 fps stream needs a part every 67 ms).
constexpr double kHousekeepingPeriod = 0.01;

/// Requests for the reply worker (history, scene, map) waiting at once at
/// most: a page has one of each out at most, so six pages ask for 18; on a
/// loaded machine they wait in line, which must not turn into 503s.
constexpr int kMaxPendingReplies = 48;

HttpReply jsonReply(int status, const json& body) { return {status, body.dump(), "application/json"}; }
HttpReply errorReply(int status, const std::string& message) { return jsonReply(status, {{"error", message}}); }

HttpReply busyReply() { return errorReply(503, "console: too many requests waiting; ask again"); }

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

std::string header(MHD_Connection* c, const char* name) {
  const char* v = MHD_lookup_connection_value(c, MHD_HEADER_KIND, name);
  return v ? v : "";
}

std::optional<std::string> queryValue(MHD_Connection* c, const char* name) {
  const char* v = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, name);
  return v ? std::optional<std::string>(v) : std::nullopt;
}

/// The client's address without its port, for the per-client cap.
std::string clientAddress(const sockaddr* addr) {
  char text[INET6_ADDRSTRLEN] = {};
  if (addr && addr->sa_family == AF_INET)
    inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(addr)->sin_addr, text, sizeof text);
  else if (addr && addr->sa_family == AF_INET6)
    inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6*>(addr)->sin6_addr, text, sizeof text);
  return text;
}

enum class Route { Asset, State, Scene, MapPng, History, FrameJpg, Video, Goal, Start, Stop, Unknown };

Route routeOf(const std::string& method, const std::string& path) {
  const bool get = method == "GET" || method == "HEAD";
  if (method == "POST") {
    if (path == "/api/goal") return Route::Goal;
    if (path == "/api/start") return Route::Start;
    if (path == "/api/stop") return Route::Stop;
    return Route::Unknown;
  }
  if (!get) return Route::Unknown;
  if (path == "/api/state") return Route::State;
  if (path == "/api/scene") return Route::Scene;
  if (path == "/api/map.png") return Route::MapPng;
  if (path == "/api/history") return Route::History;
  if (path == "/api/frame.jpg") return Route::FrameJpg;
  if (path == "/video.mjpg") return Route::Video;
  return Route::Asset;
}

bool changesState(Route r) { return r == Route::Goal || r == Route::Start || r == Route::Stop; }

/// One request's state between the server's calls of the handler.
struct Request {
  Route route = Route::Unknown;
  std::string method, path;
  std::string body;
  std::optional<std::string> history_since;  ///< ?since= of /api/history
  bool set_cookie = false;  ///< opened with ?token=: the reply sets the token cookie
  std::shared_ptr<DeferredReplies::Ticket> ticket;
};

}  // namespace

struct ConsoleServer::Impl {
  ConsoleOptions options;
  ConsoleState state;
  FrameEncoder encoder;
  MjpegStreams streams;
  ConnectionGuard guard;
  DeferredReplies deferred;
  std::optional<ServedAddress> served;
  GoalHandler on_goal;
  std::function<void()> on_start, on_stop;
  std::atomic<bool> stop_requested{false};
  std::atomic<bool> start_claimed{false};
  std::atomic<bool> closing{false};  ///< stop() began: queued app callbacks are not run
  std::atomic<int> goals_pending{0}, replies_pending{0};
  std::atomic<double> last_state_served{-1.0};  ///< s, monotonic (lingerForPages)
  // Stop has a worker of its own: nothing else ever queues in front of it.
  std::unique_ptr<SerialWorker> stop_worker, app_worker, reply_worker;
  MHD_Daemon* daemon = nullptr;
  int bound_port = 0;
  std::thread housekeeper;
  std::mutex housekeeper_mutex;
  std::condition_variable housekeeper_cv;
  bool housekeeper_quit = false;

  explicit Impl(ConsoleOptions o)
      : options(std::move(o)),
        state(options.history_capacity),
        encoder(options.jpeg_quality),
        streams(encoder, options.max_streams, options.max_video_fps),
        guard(ConnectionLimits{options.max_connections, options.max_connections_per_client, options.request_timeout,
                               options.reply_timeout}) {}

  // ---- replies ----

  /// Queues `r`; `close`: the connection ends after it (a refused request).
  void send(MHD_Connection* c, const HttpReply& r, bool close = false) {
    MHD_Response* res = MHD_create_response_from_buffer(r.body.size(), const_cast<char*>(r.body.data()),
                                                        MHD_RESPMEM_MUST_COPY);
    MHD_add_response_header(res, "Content-Type", r.content_type.c_str());
    MHD_add_response_header(res, "Cache-Control", "no-cache");
    if (r.status == 401) MHD_add_response_header(res, "WWW-Authenticate", "Bearer");
    if (close) MHD_add_response_header(res, "Connection", "close");
    guard.sending(entryOf(c), monotonicNow());  // before: the reply may be out before queueing returns
    MHD_queue_response(c, static_cast<unsigned>(r.status), res);
    MHD_destroy_response(res);
  }

  void sendAsset(MHD_Connection* c, const Request& req) {
    const WebAsset* asset = findWebAsset(req.path);
    if (!asset) return send(c, errorReply(404, "no such page: " + req.path));
    MHD_Response* res = MHD_create_response_from_buffer(asset->size, const_cast<unsigned char*>(asset->data),
                                                        MHD_RESPMEM_PERSISTENT);
    MHD_add_response_header(res, "Content-Type", std::string(asset->mime).c_str());
    MHD_add_response_header(res, "Cache-Control", "no-cache");
    if (req.set_cookie)
      MHD_add_response_header(
          res, "Set-Cookie",
          (std::string(kTokenCookie) + "=" + options.token + "; Path=/; HttpOnly; SameSite=Strict").c_str());
    guard.sending(entryOf(c), monotonicNow());
    MHD_queue_response(c, 200, res);
    MHD_destroy_response(res);
  }

  /// Suspends the request and runs `make` on `worker`; its reply is sent
  /// when the connection resumes.
  void defer(MHD_Connection* c, Request& req, SerialWorker& worker, std::function<HttpReply()> make) {
    req.ticket = deferred.suspend(c);
    if (!req.ticket) return send(c, errorReply(503, "console: shutting down"), true);
    auto ticket = req.ticket;
    if (!worker.post([this, ticket, make = std::move(make)] { deferred.complete(ticket, make()); }))
      deferred.complete(ticket, errorReply(503, "console: shutting down"));
  }

  /// defer() with at most `limit` of these requests waiting at once (counted
  /// in `pending`); past it `busy` at once. A request that waits is busy and
  /// never closed to make room, so unbounded waiting requests could fill
  /// the connection caps.
  void deferBounded(MHD_Connection* c, Request& req, SerialWorker& worker, std::atomic<int>& pending, int limit,
                    const HttpReply& busy, std::function<HttpReply()> make) {
    if (pending.fetch_add(1) >= limit) {
      --pending;
      return send(c, busy);
    }
    defer(c, req, worker, [&pending, make = std::move(make)] {
      HttpReply r = make();
      --pending;
      return r;
    });
  }

  // ---- who may ask ----

  bool authorised(MHD_Connection* c) const {
    if (options.token.empty()) return true;
    if (const auto t = bearerToken(header(c, "Authorization")))
      if (tokensEqual(*t, options.token)) return true;
    if (const auto t = queryValue(c, "token"))
      if (tokensEqual(*t, options.token)) return true;
    if (const char* t = MHD_lookup_connection_value(c, MHD_COOKIE_KIND, std::string(kTokenCookie).c_str()))
      if (tokensEqual(t, options.token)) return true;
    return false;
  }

  /// The refusal of a request whose head is in, or nullopt to go on.
  std::optional<HttpReply> refusal(MHD_Connection* c, const Request& req) const {
    const std::string host = header(c, "Host");
    if (!served->isOwnHost(host))
      return errorReply(403, "Host '" + host + "' is not this console's address (" + url() +
                                 "): refused, as a page reached through another name could otherwise use it");
    if (!authorised(c))
      return errorReply(401, "this console needs its token: open " + req.path +
                                 "?token=... or send 'Authorization: Bearer ...' (see --ui-token)");
    if (req.route == Route::Unknown)
      return errorReply(req.method == "POST" ? 404 : 405, req.method + " " + req.path + ": no such endpoint");
    if (changesState(req.route)) {
      const char* origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin");
      if (origin && !served->isOwnOrigin(origin))
        return errorReply(403, std::string("Origin '") + origin + "' is not this console's page (" + url() +
                                   "): a page of another site may change nothing");
      // Stop is exempt: stopping is always safe, and `curl -X POST .../api/stop` must work.
      if (req.route != Route::Stop && options.token.empty() && !isJsonContentType(header(c, "Content-Type")))
        return errorReply(415, req.path + ": send the body as Content-Type: application/json (what a "
                                          "page of another site cannot send unasked)");
    }
    const char* length = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Length");
    if (length && std::strtoull(length, nullptr, 10) > options.max_body_bytes)
      return errorReply(413, req.path + ": body of " + length + " bytes; at most " +
                                 std::to_string(options.max_body_bytes));
    return std::nullopt;
  }

  // ---- the handler ----

  MHD_Result onHead(MHD_Connection* c, Request& req, const char* url, const char* method) {
    req.method = method;
    req.path = url;
    req.route = routeOf(req.method, req.path);
    if (const auto no = refusal(c, req)) {
      // Queued before the body is read: the server reads none of it and
      // closes the connection after this reply.
      send(c, *no, true);
      return MHD_YES;
    }
    req.set_cookie = !options.token.empty() && queryValue(c, "token").has_value();
    if (req.route == Route::History) req.history_since = queryValue(c, "since");
    if (req.route == Route::Stop) {
      // At once, before the body: the flag the app's control loop reads, and
      // the app's stop on the stop worker. The reply follows on that worker
      // (onComplete), so it comes after the app's onStop has returned.
      stop_requested = true;
      state.markStopped();
      stop_worker->post([this] {
        if (on_stop) on_stop();
      });
    }
    return MHD_YES;
  }

  MHD_Result onBody(Request& req, const char* data, std::size_t* size) {
    if (req.body.size() + *size > options.max_body_bytes) return MHD_NO;  // a chunked body past the bound: close
    req.body.append(data, *size);
    *size = 0;
    return MHD_YES;
  }

  MHD_Result onComplete(MHD_Connection* c, Request& req) {
    if (req.ticket) {  // resumed: the worker's reply is in
      const auto reply = deferred.reply(req.ticket);
      send(c, reply ? *reply : errorReply(503, "console: shutting down"));
      return MHD_YES;
    }
    guard.busy(entryOf(c));
    switch (req.route) {
      case Route::Asset: sendAsset(c, req); break;
      case Route::State:
        last_state_served = monotonicNow();
        send(c, jsonReply(200, state.stateJson(encoder.latest().seq)));
        break;
      case Route::Scene:
        deferBounded(c, req, *reply_worker, replies_pending, kMaxPendingReplies, busyReply(),
                     [this] { return jsonReply(200, state.sceneJson()); });
        break;
      case Route::MapPng:
        deferBounded(c, req, *reply_worker, replies_pending, kMaxPendingReplies, busyReply(), [this] {
          std::string png = state.mapPng();
          if (png.empty()) return errorReply(404, "map: no map yet");
          return HttpReply{200, std::move(png), "image/png"};
        });
        break;
      case Route::History: onHistory(c, req); break;
      case Route::FrameJpg: {
        const EncodedFrame frame = encoder.latest();
        if (!frame.jpeg) {
          send(c, errorReply(404, "video: no frame yet"));
        } else {
          send(c, HttpReply{200, *frame.jpeg, "image/jpeg"});
        }
        break;
      }
      case Route::Video: onVideo(c); break;
      case Route::Goal: onGoal(c, req); break;
      case Route::Start: onStart(c, req); break;
      case Route::Stop:
        defer(c, req, *stop_worker, [] { return jsonReply(200, {{"stopped", true}}); });
        break;
      case Route::Unknown: send(c, errorReply(404, "no such endpoint")); break;
    }
    return MHD_YES;
  }

  void onHistory(MHD_Connection* c, Request& req) {
    std::uint64_t since = 0;
    if (req.history_since) {
      try {
        std::size_t used = 0;
        since = std::stoull(*req.history_since, &used);
        if (used != req.history_since->size()) throw std::invalid_argument(*req.history_since);
      } catch (const std::exception&) {
        return send(c, errorReply(400, "history: 'since' must be a tick number, got '" + *req.history_since + "'"));
      }
    }
    // Up to the whole ring (6000 ticks): built off the server's thread.
    deferBounded(c, req, *reply_worker, replies_pending, kMaxPendingReplies, busyReply(),
                 [this, since] { return jsonReply(200, state.historyJson(since)); });
  }

  void onVideo(MHD_Connection* c) {
    const auto* fd = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
    MHD_Response* res = streams.open(c, fd ? fd->connect_fd : -1);
    if (!res)
      return send(c, errorReply(503, "video: " + std::to_string(options.max_streams) +
                                         " viewers already; close one and reload"));
    MHD_add_response_header(res, "Content-Type",
                            (std::string("multipart/x-mixed-replace; boundary=") + kMjpegBoundary).c_str());
    MHD_add_response_header(res, "Cache-Control", "no-cache, no-store");
    MHD_queue_response(c, 200, res);
    MHD_destroy_response(res);
  }

  void onGoal(MHD_Connection* c, Request& req) {
    const auto parsed = parseGoal(req.body);
    if (const auto* message = std::get_if<std::string>(&parsed))
      return send(c, errorReply(400, *message));
    if (!on_goal)
      return send(c, errorReply(409, "goal: this session does not take goals from the console"));
    const Vec2 goal = std::get<Vec2>(parsed);
    // The app may plan to check it: on the app worker, never on this thread.
    const HttpReply busy =
        errorReply(409, "goal: the previous goal is still being checked; send this one when it was answered");
    deferBounded(c, req, *app_worker, goals_pending, 1, busy, [this, goal] {
      if (closing) return errorReply(503, "console: shutting down");
      if (const auto refused = on_goal(goal.x(), goal.y())) return errorReply(400, *refused);
      state.setGoal(goal);
      return jsonReply(200, {{"goal", {{"x", goal.x()}, {"y", goal.y()}}}});
    });
  }

  HttpReply stoppedRefusal() const {
    return errorReply(409, "start: the operator pressed Stop; this session will not start (restart the app)");
  }

  void onStart(MHD_Connection* c, Request& req) {
    if (!on_start) return send(c, errorReply(409, "start: this session starts on its own"));
    if (stop_requested) return send(c, stoppedRefusal());
    if (state.started() || start_claimed.exchange(true))
      return send(c, errorReply(409, "start: already started"));
    defer(c, req, *app_worker, [this] {
      // A Stop that came in while this waited wins.
      if (stop_requested) return stoppedRefusal();
      if (closing) return errorReply(503, "console: shutting down");
      on_start();
      state.markStarted();
      return jsonReply(200, {{"started", true}});
    });
  }

  ConnectionGuard::Entry* entryOf(MHD_Connection* c) const {
    const auto* info = MHD_get_connection_info(c, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
    return info ? static_cast<ConnectionGuard::Entry*>(info->socket_context) : nullptr;
  }

  // ---- the server's callbacks ----

  static MHD_Result handle(void* cls, MHD_Connection* c, const char* url, const char* method, const char*,
                           const char* upload, std::size_t* upload_size, void** request_slot) {
    Impl& self = *static_cast<Impl*>(cls);
    auto* req = static_cast<Request*>(*request_slot);
    if (!req) {
      req = new Request;
      *request_slot = req;
      return self.onHead(c, *req, url, method);
    }
    if (*upload_size > 0) return self.onBody(*req, upload, upload_size);
    return self.onComplete(c, *req);
  }

  static void completed(void* cls, MHD_Connection* c, void** request_slot, MHD_RequestTerminationCode) {
    Impl& self = *static_cast<Impl*>(cls);
    delete static_cast<Request*>(*request_slot);
    *request_slot = nullptr;
    self.guard.waiting(self.entryOf(c), monotonicNow());
  }

  static void connection(void* cls, MHD_Connection* c, void** socket_slot, MHD_ConnectionNotificationCode code) {
    Impl& self = *static_cast<Impl*>(cls);
    if (code == MHD_CONNECTION_NOTIFY_STARTED) {
      const auto* fd = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
      const auto* addr = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
      *socket_slot = self.guard.opened(fd ? fd->connect_fd : -1, clientAddress(addr ? addr->client_addr : nullptr),
                                       monotonicNow());
    } else {
      self.guard.closed(static_cast<ConnectionGuard::Entry*>(*socket_slot));
      *socket_slot = nullptr;
    }
  }

  void housekeeping() {
    std::unique_lock lock(housekeeper_mutex);
    while (!housekeeper_quit) {
      lock.unlock();
      const double now = monotonicNow();
      guard.reap(now);
      streams.wake(now);
      lock.lock();
      housekeeper_cv.wait_for(lock, std::chrono::duration<double>(kHousekeepingPeriod),
                              [this] { return housekeeper_quit; });
    }
  }

  std::string url() const {
    std::string host = options.host;
    if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    const bool v6 = host.find(':') != std::string::npos;
    return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(bound_port) + "/";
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

namespace {

/// The address to bind: an IP literal, or a name resolved (first answer).
sockaddr_storage bindAddress(const std::string& host, int port, bool& v6) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  const std::string name = host.size() > 2 && host.front() == '[' ? host.substr(1, host.size() - 2) : host;
  if (getaddrinfo(name.c_str(), nullptr, &hints, &found) != 0 || !found)
    throw RuntimeFault("ui: cannot bind " + host + ": not an address of this machine");
  sockaddr_storage out{};
  std::memcpy(&out, found->ai_addr, found->ai_addrlen);
  freeaddrinfo(found);
  v6 = out.ss_family == AF_INET6;
  if (v6)
    reinterpret_cast<sockaddr_in6*>(&out)->sin6_port = htons(static_cast<std::uint16_t>(port));
  else
    reinterpret_cast<sockaddr_in*>(&out)->sin_port = htons(static_cast<std::uint16_t>(port));
  return out;
}

}  // namespace

void ConsoleServer::start() {
  Impl& d = *impl_;
  if (d.daemon) return;
  const ConsoleOptions& o = d.options;
  bool v6 = false;
  sockaddr_storage addr = bindAddress(o.host, o.port, v6);
  d.stop_worker = std::make_unique<SerialWorker>();
  d.app_worker = std::make_unique<SerialWorker>();
  d.reply_worker = std::make_unique<SerialWorker>();
  // One thread reads every connection (epoll) and never waits: callbacks
  // into the app and slow replies run on the workers, video streams suspend
  // while they have nothing to send. The connection limit is above the
  // guard's cap: connections the guard closed count until the server
  // notices, which must not refuse the new one that made room.
  unsigned flags = MHD_USE_EPOLL_INTERNAL_THREAD | MHD_ALLOW_SUSPEND_RESUME;
  if (v6) flags |= MHD_USE_IPv6;
  d.daemon = MHD_start_daemon(
      flags, static_cast<std::uint16_t>(o.port), nullptr, nullptr, &Impl::handle, &d,
      MHD_OPTION_SOCK_ADDR, reinterpret_cast<sockaddr*>(&addr),
      MHD_OPTION_CONNECTION_LIMIT, static_cast<unsigned>(2 * std::max(1, o.max_connections) + 16),
      MHD_OPTION_CONNECTION_TIMEOUT, static_cast<unsigned>(std::max(1.0, std::ceil(o.idle_timeout))),
      MHD_OPTION_CONNECTION_MEMORY_LIMIT, static_cast<std::size_t>(o.connection_memory),
      MHD_OPTION_NOTIFY_COMPLETED, &Impl::completed, &d,
      MHD_OPTION_NOTIFY_CONNECTION, &Impl::connection, &d,
      MHD_OPTION_END);
  if (!d.daemon) {
    d.stop_worker.reset();
    d.app_worker.reset();
    d.reply_worker.reset();
    throw RuntimeFault("ui: cannot bind " + o.host + ":" + std::to_string(o.port) +
                       " (in use, or not an address of this machine)");
  }
  const MHD_DaemonInfo* info = MHD_get_daemon_info(d.daemon, MHD_DAEMON_INFO_BIND_PORT);
  d.bound_port = info ? info->port : o.port;
  char ip[INET6_ADDRSTRLEN] = {};
  if (v6)
    inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6*>(&addr)->sin6_addr, ip, sizeof ip);
  else
    inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(&addr)->sin_addr, ip, sizeof ip);
  d.served.emplace(o.host, d.bound_port, ip);
  d.housekeeper_quit = false;
  d.housekeeper = std::thread([&d] { d.housekeeping(); });
}

void ConsoleServer::stop() {
  if (!impl_ || !impl_->daemon) return;
  Impl& d = *impl_;
  d.closing = true;
  // No connection may stay suspended when the daemon stops: end the
  // streams, answer the deferred requests, then stop.
  d.encoder.shutdown();
  d.streams.shutdown();
  d.deferred.shutdown(errorReply(503, "console: shutting down"));
  {
    std::lock_guard lock(d.housekeeper_mutex);
    d.housekeeper_quit = true;
  }
  d.housekeeper_cv.notify_all();
  if (d.housekeeper.joinable()) d.housekeeper.join();
  MHD_stop_daemon(d.daemon);
  d.daemon = nullptr;
  // The workers finish what they run (an app callback) and drop the rest.
  d.stop_worker.reset();
  d.app_worker.reset();
  d.reply_worker.reset();
}

std::string ConsoleServer::url() const { return impl_->url(); }

int ConsoleServer::port() const { return impl_->bound_port; }

void ConsoleServer::lingerForPages(double seconds) {
  Impl& d = *impl_;
  if (!d.daemon) return;
  const double last = d.last_state_served.load();
  if (last < 0.0 || monotonicNow() - last > 2.0) return;  // nobody is looking
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

bool ConsoleServer::stopRequested() const { return impl_->stop_requested.load(); }

void ConsoleServer::setScene(const SceneInfo& scene) { impl_->state.setScene(scene); }
void ConsoleServer::publishTick(const TickInfo& tick) { impl_->state.publishTick(tick); }
void ConsoleServer::publishFrame(const cv::Mat& overlay_bgr) { impl_->encoder.publish(overlay_bgr); }
void ConsoleServer::publishEnd(const nlohmann::json& summary) { impl_->state.publishEnd(summary); }
void ConsoleServer::publishLog(const LogLine& line) { impl_->state.publishLog(line, kLogLines); }
void ConsoleServer::markStarted() { impl_->state.markStarted(); }

}  // namespace cp::ui
