#include "robot_io/robotino_client.hpp"

// httplib.h: the cp_httplib target carries the CPPHTTPLIB_* macros Debian's
// libcpp-httplib.so was built with (top-level CMakeLists.txt).
#include <httplib.h>

#include <cctype>
#include <cmath>

#include "core/clock.hpp"
#include "core/errors.hpp"

namespace cp::robot_io {

struct RobotinoClient::Impl {
  httplib::Client http;
  std::string body;  // reused for POST bodies
  Impl(const std::string& host, int port) : http(host, port) {}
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
  impl_ = std::make_unique<Impl>(url_.host, url_.port);
  auto& h = impl_->http;
  h.set_keep_alive(true);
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

std::string describe(const std::string& what, const httplib::Result& r) {
  if (!r) return what + ": " + transportError(r.error());
  std::string msg = what + ": HTTP " + std::to_string(r->status);
  if (r->status >= 300 && r->status < 400) msg += " (redirects are not followed)";
  return msg;
}

}  // namespace

bool RobotinoClient::postOmnidrive(const cp::Twist2& v, std::string& error) {
  impl_->body = formatOmnidrive(v);
  const std::string path = target("/data/omnidrive");
  auto r = impl_->http.Post(path.c_str(), impl_->body, "application/json");
  if (r && r->status >= 200 && r->status < 300) return true;
  error = describe("POST " + url_.str() + "/data/omnidrive", r);
  return false;
}

std::optional<std::string> RobotinoClient::get(const char* path, std::string& error) {
  const std::string t = target(path);
  auto r = impl_->http.Get(t.c_str());
  if (r && r->status >= 200 && r->status < 300) return std::move(r->body);
  error = describe("GET " + url_.str() + path, r);
  return std::nullopt;
}

std::optional<Odometry> RobotinoClient::getOdometry(std::string& error) {
  auto body = get("/data/odometry", error);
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
  auto body = get("/data/bumper", error);
  if (!body) return std::nullopt;
  auto b = parseBumper(*body, error);
  if (!b) error = "GET " + url_.str() + "/data/bumper: " + error;
  return b;
}

std::optional<std::vector<double>> RobotinoClient::getDistances(std::string& error) {
  auto body = get("/data/distancesensorarray", error);
  if (!body) return std::nullopt;
  auto d = parseDistances(*body, error);
  if (!d) error = "GET " + url_.str() + "/data/distancesensorarray: " + error;
  return d;
}

std::optional<PowerState> RobotinoClient::getPower(std::string& error) {
  auto body = get("/data/powermanagement", error);
  if (!body) return std::nullopt;
  auto p = parsePower(*body, error);
  if (!p) error = "GET " + url_.str() + "/data/powermanagement: " + error;
  return p;
}

std::optional<std::string> RobotinoClient::getJpeg(const std::string& path, std::string& error) {
  auto body = get(path.c_str(), error);
  if (!body) return std::nullopt;
  if (body->size() < 4 || static_cast<unsigned char>((*body)[0]) != 0xFF ||
      static_cast<unsigned char>((*body)[1]) != 0xD8) {
    error = "GET " + url_.str() + path + ": not a JPEG";
    return std::nullopt;
  }
  return body;
}

}  // namespace cp::robot_io
