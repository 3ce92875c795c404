#pragma once
// A blocking Robotino REST client: one keep-alive HTTP connection to the one
// configured host, short timeouts, no redirects. Not thread-safe: each thread
// owns its own client (the REST driver has one for commands, one for
// polling, one for stops). Every call returns within request_timeout
// (connect + request + the whole reply, however slowly the server trickles
// it), and no reply larger than max_reply_bytes (plus max_header_bytes of
// headers) is kept in memory.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "robot_io/driver.hpp"
#include "robot_io/robotino_protocol.hpp"
#include "robot_io/robotino_url.hpp"

namespace cp::robot_io {

struct ClientParams {
  double connect_timeout = 0.2;  ///< s, TCP connect limit per attempt
  double read_timeout = 0.2;     ///< s, limit on waiting for an answer
  double write_timeout = 0.2;    ///< s, limit on sending a request
  /// s, overall limit per request: connect, send and the whole reply. A
  /// server that trickles its answer cannot hold a request beyond it.
  double request_timeout = 0.4;
  /// Largest reply body kept (data paths); a longer (or endless) reply is
  /// cut and the request fails.
  std::size_t max_reply_bytes = 64 * 1024;
  /// Most bytes of status line and headers (with chunk framing) a reply may
  /// add to its body limit; an endless header stream is cut at this size
  /// (and, trickled, at request_timeout).
  std::size_t max_header_bytes = 64 * 1024;
  /// Largest JPEG accepted by getJpeg().
  std::size_t max_image_bytes = 8 * 1024 * 1024;
  /// false: a new TCP connection per request (the stop channel: a stuck
  /// connection never delays a stop).
  bool keep_alive = true;
  std::string sid = "corridor_push";  ///< Robotino client id, sent as ?sid=; [A-Za-z0-9_-]+
};

class RobotinoClient {
 public:
  /// Throws cp::InputError when `sid` has characters that need URL escaping,
  /// a timeout is not positive or a size limit is 0.
  RobotinoClient(RobotinoUrl url, ClientParams params);
  ~RobotinoClient();
  RobotinoClient(const RobotinoClient&) = delete;
  RobotinoClient& operator=(const RobotinoClient&) = delete;

  /// POST /data/omnidrive [vx,vy,omega]. False (and `error`) unless answered 2xx.
  bool postOmnidrive(const cp::Twist2& robot_frame, std::string& error);
  std::optional<Odometry> getOdometry(std::string& error);   ///< stamp = receipt time
  std::optional<bool> getBumper(std::string& error);
  std::optional<std::vector<double>> getDistances(std::string& error);
  std::optional<PowerState> getPower(std::string& error);
  /// GET of a JPEG (e.g. "/cam0"); checks the JPEG start marker.
  std::optional<std::string> getJpeg(const std::string& path, std::string& error);

  const RobotinoUrl& url() const { return url_; }

 private:
  /// GET base_path + path + ?sid=; the body on 2xx, else nullopt + error.
  std::optional<std::string> get(const char* path, std::size_t max_bytes, std::string& error);
  /// One request within request_timeout and max_bytes; the body on 2xx.
  std::optional<std::string> request(const char* method, const char* path,
                                     const std::string* body, std::size_t max_bytes,
                                     std::string& error);
  std::string target(const char* path) const;

  RobotinoUrl url_;
  ClientParams params_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::robot_io
