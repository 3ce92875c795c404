#pragma once
// `tidy --ui 0` on a room scene for the tests of the room's console: the
// pushes paced at 5 simulated seconds per wall second (each stands on the
// page for seconds while a test polls it), the console kept up 300 s after
// the run (the test ends it with SIGINT), and its port read from the log.
#include <csignal>
#include <string>

#include "process.hpp"

namespace cp::test {

struct TidyConsoleApp {
  pid_t pid = -1;
  int port = -1;    ///< -1 when the log never named the console's URL (the app is then killed)
  std::string log;  ///< <dir>/tidy.log
};

inline TidyConsoleApp startTidyConsole(const std::string& dir, const std::string& scene_file) {
  TidyConsoleApp a;
  a.log = dir + "/tidy.log";
  a.pid = spawn({"tidy", "--config", scene_file, "--ui", "0", "--speed", "5", "--ui-linger", "300",
                 "--no-push-outputs", "--out", dir + "/out"},
                a.log);
  const std::string url = waitForConsoleUrl(a.log);
  if (url.empty()) {
    kill(a.pid, SIGKILL);
    waitFor(a.pid);
    a.pid = -1;
    return a;
  }
  a.port = std::stoi(url.substr(url.rfind(':') + 1));
  return a;
}

}  // namespace cp::test
