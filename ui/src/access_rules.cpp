#include "access_rules.hpp"

#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>

namespace cp::ui {

bool isLoopbackHost(std::string_view host) {
  if (host == "localhost" || host == "::1" || host == "[::1]") return true;
  in_addr addr{};
  const std::string text(host);
  if (inet_pton(AF_INET, text.c_str(), &addr) != 1) return false;
  return (ntohl(addr.s_addr) >> 24) == 127;
}

std::optional<std::string> bearerToken(std::string_view authorization) {
  constexpr std::string_view kScheme = "Bearer ";
  if (authorization.size() <= kScheme.size()) return std::nullopt;
  for (std::size_t i = 0; i < kScheme.size(); ++i) {
    // The scheme is case-insensitive (RFC 7235).
    const char a = authorization[i], b = kScheme[i];
    if ((a | 0x20) != (b | 0x20)) return std::nullopt;
  }
  return std::string(authorization.substr(kScheme.size()));
}

std::optional<std::string> cookieValue(std::string_view header, std::string_view name) {
  std::size_t pos = 0;
  while (pos < header.size()) {
    std::size_t end = header.find(';', pos);
    if (end == std::string_view::npos) end = header.size();
    std::string_view item = header.substr(pos, end - pos);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    const std::size_t eq = item.find('=');
    if (eq != std::string_view::npos && item.substr(0, eq) == name)
      return std::string(item.substr(eq + 1));
    pos = end + 1;
  }
  return std::nullopt;
}

bool tokensEqual(std::string_view a, std::string_view b) {
  if (b.empty()) return a.empty();
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned>(static_cast<unsigned char>(a[i]) ^
                                  static_cast<unsigned char>(b[i % b.size()]));
  return diff == 0;
}

namespace {

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool isIpLiteral(const std::string& name) {
  in_addr v4{};
  in6_addr v6{};
  return inet_pton(AF_INET, name.c_str(), &v4) == 1 || inet_pton(AF_INET6, name.c_str(), &v6) == 1;
}

/// Splits "name:port", "[v6]:port", "name" or "[v6]" into a lowercase name
/// (no brackets, no trailing dot) and a port (80 when absent); false when
/// the value is malformed.
bool splitHostPort(std::string_view value, std::string& name, int& port) {
  port = 80;
  std::string_view port_text;
  bool has_port = false;
  if (!value.empty() && value.front() == '[') {
    const auto close = value.find(']');
    if (close == std::string_view::npos) return false;
    name = lowercase(value.substr(1, close - 1));
    const std::string_view rest = value.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return false;
      port_text = rest.substr(1);
      has_port = true;
    }
  } else {
    const auto colon = value.rfind(':');
    if (colon != std::string_view::npos && value.find(':') != colon) return false;  // bare IPv6: needs brackets
    name = lowercase(value.substr(0, colon));
    if (colon != std::string_view::npos) {
      port_text = value.substr(colon + 1);
      has_port = true;
    }
  }
  if (!name.empty() && name.back() == '.') name.pop_back();
  if (name.empty()) return false;
  if (has_port) {
    if (port_text.empty() || port_text.size() > 5) return false;
    port = 0;
    for (const char c : port_text) {
      if (c < '0' || c > '9') return false;
      port = port * 10 + (c - '0');
    }
  }
  return true;
}

}  // namespace

ServedAddress::ServedAddress(std::string_view bound_host, int port, std::string_view bound_ip)
    : ip_(lowercase(bound_ip)), port_(port), loopback_(isLoopbackHost(bound_host)) {
  host_ = lowercase(bound_host);
  if (host_.size() > 2 && host_.front() == '[' && host_.back() == ']') host_ = host_.substr(1, host_.size() - 2);
  wildcard_ = host_ == "0.0.0.0" || host_ == "::" || host_.empty();
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) == 0) machine_name_ = lowercase(name);
}

bool ServedAddress::isOwnName(const std::string& name) const {
  if (name == host_ || (!ip_.empty() && name == ip_)) return true;
  if (loopback_ || wildcard_)
    if (name == "localhost" || name == "127.0.0.1" || name == "::1") return true;
  if (wildcard_) {
    if (isIpLiteral(name)) return true;
    // The machine's name, bare or qualified (HOSTNAME.local, HOSTNAME.lab.example).
    return !machine_name_.empty() &&
           (name == machine_name_ || name.rfind(machine_name_ + ".", 0) == 0);
  }
  return false;
}

bool ServedAddress::isOwnHost(std::string_view host_header) const {
  std::string name;
  int port = 0;
  return splitHostPort(host_header, name, port) && port == port_ && isOwnName(name);
}

bool ServedAddress::isOwnOrigin(std::string_view origin) const {
  constexpr std::string_view kScheme = "http://";
  if (origin.size() <= kScheme.size() || lowercase(origin.substr(0, kScheme.size())) != kScheme) return false;
  const std::string_view rest = origin.substr(kScheme.size());
  if (rest.find('/') != std::string_view::npos) return false;  // an origin has no path
  return isOwnHost(rest);
}

bool isJsonContentType(std::string_view content_type) {
  std::string_view media = content_type.substr(0, content_type.find(';'));
  while (!media.empty() && (media.back() == ' ' || media.back() == '\t')) media.remove_suffix(1);
  while (!media.empty() && (media.front() == ' ' || media.front() == '\t')) media.remove_prefix(1);
  return lowercase(media) == "application/json";
}

}  // namespace cp::ui
