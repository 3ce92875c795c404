#pragma once
// The Robotino base URL, parsed once and strictly: the driver only ever
// contacts this host and port (no redirects, no other scheme).
#include <string>

namespace cp::robot_io {

struct RobotinoUrl {
  std::string host;         ///< host name or IPv4 address, e.g. "192.168.0.1"
  int port = 80;            ///< TCP port (default 80)
  std::string base_path;    ///< path prefix without trailing '/', usually empty

  /// "http://host:port" + base_path, for messages.
  std::string str() const;
};

/// Parses "http://host[:port][/prefix]". Throws cp::InputError naming the
/// value for anything else: another scheme (https is not spoken by the
/// Robotino), an empty host, user info, a port outside 1..65535, a query or
/// a fragment, whitespace.
RobotinoUrl parseRobotinoUrl(const std::string& url);

}  // namespace cp::robot_io
