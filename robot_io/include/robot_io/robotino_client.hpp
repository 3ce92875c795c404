#pragma once
// A blocking Robotino REST client: one keep-alive HTTP connection to the one
// configured host, short timeouts, no redirects. Not thread-safe: each thread
// owns its own client (the REST driver has one for commands, one for
// polling). Every call returns within about connect_timeout + read_timeout.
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
  std::string sid = "corridor_push";  ///< Robotino client id, sent as ?sid=; [A-Za-z0-9_-]+
};

class RobotinoClient {
 public:
  /// Throws cp::InputError when `sid` has characters that need URL escaping
  /// or a timeout is not positive.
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
  std::optional<std::string> get(const char* path, std::string& error);
  std::string target(const char* path) const;

  RobotinoUrl url_;
  ClientParams params_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::robot_io
