// Serves the console with the fake session, for looking at the page by hand
// and for running browser/console_check.mjs against it:
//   ui_fake_console [PORT] [TOKEN] [SECONDS]
// prints "ui: URL" and serves for SECONDS (default 600) or until stdin closes.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "fake_session.hpp"

int main(int argc, char** argv) {
  cp::ui::ConsoleOptions options;
  options.port = argc > 1 ? std::atoi(argv[1]) : 0;
  options.token = argc > 2 ? argv[2] : "";
  const int seconds = argc > 3 ? std::atoi(argv[3]) : 600;
  cp::ui::ConsoleServer server(options);
  cp::ui::testing::FakeSession session(server);
  server.start();
  session.run();
  std::cout << "ui: " << server.url() << std::endl;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  session.join();
  server.stop();
  return 0;
}
