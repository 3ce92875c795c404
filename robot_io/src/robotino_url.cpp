#include "robot_io/robotino_url.hpp"

#include <cctype>

#include "core/errors.hpp"

namespace cp::robot_io {

std::string RobotinoUrl::str() const {
  return "http://" + host + ":" + std::to_string(port) + base_path;
}

namespace {

[[noreturn]] void bad(const std::string& url, const std::string& why) {
  throw InputError("robot URL '" + url + "': " + why + " (expected http://host[:port])");
}

bool validHostChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
}

}  // namespace

RobotinoUrl parseRobotinoUrl(const std::string& url) {
  const std::string scheme = "http://";
  if (url.empty()) bad(url, "empty");
  for (char c : url)
    if (std::isspace(static_cast<unsigned char>(c)) || std::iscntrl(static_cast<unsigned char>(c)))
      bad(url, "contains whitespace or control characters");
  if (url.rfind(scheme, 0) != 0) {
    if (url.find("://") != std::string::npos) bad(url, "only the http scheme is supported");
    bad(url, "missing http:// scheme");
  }
  std::string rest = url.substr(scheme.size());
  if (rest.find_first_of("?#") != std::string::npos) bad(url, "query or fragment not allowed");
  const auto slash = rest.find('/');
  std::string authority = rest.substr(0, slash);
  std::string path = slash == std::string::npos ? "" : rest.substr(slash);
  if (authority.find('@') != std::string::npos) bad(url, "user info not allowed");
  if (authority.empty()) bad(url, "empty host");

  RobotinoUrl out;
  const auto colon = authority.find(':');
  out.host = authority.substr(0, colon);
  if (out.host.empty()) bad(url, "empty host");
  for (char c : out.host)
    if (!validHostChar(c)) bad(url, std::string("invalid character '") + c + "' in host");
  if (colon != std::string::npos) {
    const std::string port = authority.substr(colon + 1);
    if (port.empty() || port.size() > 5) bad(url, "invalid port '" + port + "'");
    for (char c : port)
      if (!std::isdigit(static_cast<unsigned char>(c))) bad(url, "invalid port '" + port + "'");
    out.port = std::stoi(port);
    if (out.port < 1 || out.port > 65535) bad(url, "port " + port + " outside 1..65535");
  }
  while (!path.empty() && path.back() == '/') path.pop_back();
  out.base_path = path;
  return out;
}

}  // namespace cp::robot_io
