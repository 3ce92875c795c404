#pragma once
// The console options every ui test starts from: bound to 127.0.0.1 on any
// free port (ConsoleServer::port() tells which), with an optional token.
#include <string>
#include <utility>

#include "ui/console_server.hpp"

namespace cp::test {

inline ui::ConsoleOptions loopbackConsole(std::string token = "") {
  ui::ConsoleOptions o;
  o.host = "127.0.0.1";
  o.port = 0;
  o.token = std::move(token);
  return o;
}

}  // namespace cp::test
