#pragma once
// Who may talk to the console: the loopback rule for binding without a token,
// where a request may carry the token (header, query, cookie), and which
// Host and Origin headers name the console itself (a page of another site,
// or one reached through a rebound DNS name, may change nothing).
#include <optional>
#include <string>
#include <string_view>

namespace cp::ui {

/// 127.0.0.0/8, ::1 and "localhost": only this machine can connect.
bool isLoopbackHost(std::string_view host);

/// The token of an `Authorization: Bearer T` header value, if it is one.
std::optional<std::string> bearerToken(std::string_view authorization);

/// The value of cookie `name` in a Cookie header value.
std::optional<std::string> cookieValue(std::string_view cookie_header, std::string_view name);

/// Comparison whose time does not depend on where the strings differ.
bool tokensEqual(std::string_view a, std::string_view b);

/// The cookie the page gets once it was opened with ?token=T, so that its
/// scripts, styles and images are authorised without repeating the token.
inline constexpr std::string_view kTokenCookie = "cp_ui_token";

/// The address the console serves, for the Host and Origin checks. A
/// request's Host must name it: the bound host (as given, and the address it
/// resolved to) with the bound port, plus "localhost", "127.0.0.1" and
/// "[::1]" when bound to a loopback address; bound to a wildcard (0.0.0.0,
/// ::), any IP literal, "localhost", this machine's hostname or a name
/// that begins with it and a dot (HOSTNAME.local, its fully qualified
/// name). Names compare without case; a port left out is 80.
class ServedAddress {
 public:
  ServedAddress(std::string_view bound_host, int port, std::string_view bound_ip = {});

  /// True when a Host header value names the console (DNS rebinding defence).
  bool isOwnHost(std::string_view host_header) const;
  /// True when an Origin header value is the console's own page:
  /// "http://" and an own host (see isOwnHost). "null" is never own.
  bool isOwnOrigin(std::string_view origin) const;

 private:
  bool isOwnName(const std::string& lowercase_name) const;

  std::string host_;  ///< lowercase, IPv6 without brackets
  std::string ip_;    ///< the address host_ resolved to, lowercase
  int port_;
  bool loopback_, wildcard_;
  std::string machine_name_;  ///< gethostname(), lowercase
};

/// True for "application/json" with any parameters ("; charset=utf-8"),
/// in any case. A browser sends that cross-site only after asking (CORS),
/// which the console never grants; forms and text/plain it sends unasked.
bool isJsonContentType(std::string_view content_type);

}  // namespace cp::ui
