#include "robot_io/robotino_client.hpp"

// httplib.h: the cp_httplib target carries the CPPHTTPLIB_* macros Debian's
// libcpp-httplib.so was built with (top-level CMakeLists.txt).
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "request_deadline.hpp"
#include "socket_bytes.hpp"

namespace cp::robot_io {

struct RobotinoClient::Impl {
  httplib::Client http;
  std::string body;  // reused for POST bodies
  // The socket httplib uses (told by its socket-options hook, once per new
  // connection), so the watchdog can bound a reply by what the kernel
  // received: httplib keeps every header line of an endless header stream.
  std::atomic<int> sock{-1};
  std::atomic<unsigned> sock_gen{0};
  // Of the request in progress (set before arm()).
  unsigned gen_at_arm = 0;
  long long bytes_at_arm = 0;
  long long max_bytes = 0;
  // Declared after `http`, destroyed before it: the watchdog thread calls http.stop().
  RequestDeadline deadline;
  Impl(const std::string& host, int port)
      : http(host, port), deadline([this] { http.stop(); }, [this] { return overrun(); }) {
    http.set_socket_options([this](socket_t s) {
      sock = static_cast<int>(s);
      ++sock_gen;
    });
  }
  void beginRequest(long long cap) {
    gen_at_arm = sock_gen;
    bytes_at_arm = std::max(0LL, socketBytesReceived(sock));
    max_bytes = cap;
  }
  /// The reply so far is larger than the cap (a new connection counts from 0).
  bool overrun() const {
    const long long now = socketBytesReceived(sock);
    if (now < 0) return false;
    return now - (sock_gen == gen_at_arm ? bytes_at_arm : 0) > max_bytes;
  }
};

namespace {

void setTimeout(double seconds, const std::function<void(time_t, time_t)>& set) {
  const double whole = std::floor(seconds);
  set(static_cast<time_t>(whole), static_cast<time_t>((seconds - whole) * 1e6));
}

void checkPositive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string("robot client: ") + what + " must be > 0 (got " +
                     std::to_string(v) + ")");
}

}  // namespace

RobotinoClient::RobotinoClient(RobotinoUrl url, ClientParams params)
    : url_(std::move(url)), params_(std::move(params)) {
  if (params_.sid.empty()) throw InputError("robot client: sid must not be empty");
  for (char c : params_.sid)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      throw InputError("robot client: sid '" + params_.sid + "' may only use [A-Za-z0-9_-]");
  checkPositive(params_.connect_timeout, "connect_timeout");
  checkPositive(params_.read_timeout, "read_timeout");
  checkPositive(params_.write_timeout, "write_timeout");
  checkPositive(params_.request_timeout, "request_timeout");
  if (params_.max_reply_bytes == 0 || params_.max_image_bytes == 0 || params_.max_header_bytes == 0)
    throw InputError("robot client: max_reply_bytes, max_header_bytes and max_image_bytes must be > 0");
  impl_ = std::make_unique<Impl>(url_.host, url_.port);
  auto& h = impl_->http;
  h.set_keep_alive(params_.keep_alive);
  h.set_follow_location(false);  // only the configured host is ever contacted
  h.set_tcp_nodelay(true);       // small command packets must not wait for Nagle
  setTimeout(params_.connect_timeout, [&](time_t s, time_t us) { h.set_connection_timeout(s, us); });
  setTimeout(params_.read_timeout, [&](time_t s, time_t us) { h.set_read_timeout(s, us); });
  setTimeout(params_.write_timeout, [&](time_t s, time_t us) { h.set_write_timeout(s, us); });
}

RobotinoClient::~RobotinoClient() = default;

std::string RobotinoClient::target(const char* path) const {
  return url_.base_path + path + "?sid=" + params_.sid;
}

namespace {

std::string transportError(httplib::Error e) {
  switch (e) {
    case httplib::Error::Connection: return "cannot connect (refused, unreachable or timed out)";
    case httplib::Error::ConnectionTimeout: return "connect timed out";
    case httplib::Error::Read: return "no answer within read_timeout (or connection closed)";
    case httplib::Error::Write: return "sending the request failed";
    case httplib::Error::BindIPAddress: return "cannot bind a local address";
    case httplib::Error::Canceled: return "canceled";
    default: return "HTTP client error: " + httplib::to_string(e);
  }
}

}  // namespace

std::optional<std::string> RobotinoClient::request(const char* method, const char* path,
                                                   const std::string* body, std::size_t max_bytes,
                                                   std::string& error) {
  httplib::Request req;
  req.method = method;
  req.path = target(path);
  if (body) {
    req.body = *body;
    req.set_header("Content-Type", "application/json");
  }
  std::string reply;
  bool too_large = false;
  // The reply is collected here rather than by httplib, which would append
  // an endless body until memory runs out.
  req.content_receiver = [&](const char* data, size_t n, uint64_t, uint64_t) {
    if (reply.size() + n > max_bytes) {
      too_large = true;
      return false;
    }
    reply.append(data, n);
    return true;
  };
  httplib::Response res;
  httplib::Error err = httplib::Error::Success;
  impl_->beginRequest(static_cast<long long>(max_bytes + params_.max_header_bytes));
  impl_->deadline.arm(monotonicNow() + params_.request_timeout);
  const bool sent = impl_->http.send(req, res, err);
  const bool expired = impl_->deadline.disarm();
  const bool overran = expired && impl_->deadline.overran();
  const std::string what = std::string(method) + " " + url_.str() + path;
  if (sent && !expired && res.status >= 200 && res.status < 300) return reply;
  char limit[64];
  if (too_large) {
    std::snprintf(limit, sizeof limit, "%zu", max_bytes);
    error = what + ": reply larger than " + limit + " bytes (cut)";
  } else if (overran) {
    std::snprintf(limit, sizeof limit, "%zu", params_.max_header_bytes);
    error = what + ": reply headers larger than " + std::string(limit) + " bytes (cut)";
  } else if (expired) {
    std::snprintf(limit, sizeof limit, "%.3f", params_.request_timeout);
    error = what + ": no complete answer within request_timeout " + limit + " s";
  } else if (!sent) {
    error = what + ": " + transportError(err);
  } else {
    error = what + ": HTTP " + std::to_string(res.status);
    if (res.status >= 300 && res.status < 400) error += " (redirects are not followed)";
  }
  return std::nullopt;
}

bool RobotinoClient::postOmnidrive(const cp::Twist2& v, std::string& error) {
  impl_->body = formatOmnidrive(v);
  return request("POST", "/data/omnidrive", &impl_->body, params_.max_reply_bytes, error)
      .has_value();
}

std::optional<std::string> RobotinoClient::get(const char* path, std::size_t max_bytes,
                                               std::string& error) {
  return request("GET", path, nullptr, max_bytes, error);
}

std::optional<Odometry> RobotinoClient::getOdometry(std::string& error) {
  auto body = get("/data/odometry", params_.max_reply_bytes, error);
  if (!body) return std::nullopt;
  auto o = parseOdometry(*body, error);
  if (!o) {
    error = "GET " + url_.str() + "/data/odometry: " + error;
    return std::nullopt;
  }
  o->stamp = monotonicNow();
  return o;
}

std::optional<bool> RobotinoClient::getBumper(std::string& error) {
  auto body = get("/data/bumper", params_.max_reply_bytes, error);
  if (!body) return std::nullopt;
  auto b = parseBumper(*body, error);
  if (!b) error = "GET " + url_.str() + "/data/bumper: " + error;
  return b;
}

std::optional<std::vector<double>> RobotinoClient::getDistances(std::string& error) {
  auto body = get("/data/distancesensorarray", params_.max_reply_bytes, error);
  if (!body) return std::nullopt;
  auto d = parseDistances(*body, error);
  if (!d) error = "GET " + url_.str() + "/data/distancesensorarray: " + error;
  return d;
}

std::optional<PowerState> RobotinoClient::getPower(std::string& error) {
  auto body = get("/data/powermanagement", params_.max_reply_bytes, error);
  if (!body) return std::nullopt;
  auto p = parsePower(*body, error);
  if (!p) error = "GET " + url_.str() + "/data/powermanagement: " + error;
  return p;
}

std::optional<std::string> RobotinoClient::getJpeg(const std::string& path, std::string& error) {
  auto body = get(path.c_str(), params_.max_image_bytes, error);
  if (!body) return std::nullopt;
  if (body->size() < 4 || static_cast<unsigned char>((*body)[0]) != 0xFF ||
      static_cast<unsigned char>((*body)[1]) != 0xD8) {
    error = "GET " + url_.str() + path + ": not a JPEG";
    return std::nullopt;
  }
  return body;
}

}  // namespace cp::robot_io
