#pragma once
// Who may talk to the console: the loopback rule for binding without a token,
// and where a request may carry the token (header, query, cookie).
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

}  // namespace cp::ui
