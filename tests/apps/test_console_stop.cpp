// The operator's Stop on the console of a real `run` gets through while a
// hundred loopback clients trickle request bodies (or, with --ui-token,
// unauthenticated headers) at it: `corridor_push sim-server` and `run
// --ui 127.0.0.1:0` against it, mid-push the clients connect, then a
// `curl -X POST .../api/stop` (no body, no Content-Length). sim-server logs
// every command it applies with its arrival on the simulated clock
// (--log-level debug); the delay from just before the POST (GET /sim/time)
// to the first zero at the server is measured there, in simulated seconds.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <regex>

#include "process.hpp"
#include "raw_http.hpp"

using namespace cp::test;

namespace {

struct SimCommand {
  double t = 0.0;    ///< arrival, s on the monotonic clock
  double sim = 0.0;  ///< arrival, s on the simulated clock
  bool zero = false;
};

std::vector<SimCommand> simCommands(const std::string& log_file) {
  static const std::regex re(
      R"(omnidrive \[([-0-9.e+]+), ([-0-9.e+]+), ([-0-9.e+]+)\] at ([0-9.]+) sim ([-0-9.]+))");
  std::vector<SimCommand> out;
  const std::string text = readFile(log_file);
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
    const auto& m = *it;
    out.push_back({std::stod(m[4]), std::stod(m[5]),
                   std::stod(m[1]) == 0.0 && std::stod(m[2]) == 0.0 && std::stod(m[3]) == 0.0});
  }
  return out;
}

int portOf(const std::string& url) { return std::stoi(url.substr(url.rfind(':') + 1)); }

/// Exit code of `pid`, or nullopt when it is still running after `seconds`.
std::optional<int> waitWithin(pid_t pid, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return std::nullopt;
}

/// The simulated time sim-server reports (GET /sim/time), or NaN.
double simTime(int server_port) {
  const std::string reply = roundTrip(
      server_port, "GET /sim/time HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(server_port) + "\r\n\r\n");
  const std::string body = bodyOf(reply);
  if (statusOf(reply) != 200) return std::nan("");
  return nlohmann::json::parse(body).at("time").get<double>();
}

/// `token` empty: the tricklers send goal bodies; otherwise `run` has
/// --ui-token and they send headers without it.
void stopWhileAHundredTrickle(const std::string& name, const std::string& token) {
  const std::string dir = tempDir(name);
  std::string url;
  const pid_t server = startServer(dir, url, {"--log-level", "debug"});
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const std::string server_log = dir + "/server.log";
  std::vector<std::string> args{"run",      "--config", scene("short_scene.yaml"), "--robot-url", url,
                                "--camera", url + "/overhead.mjpg", "--headless", "--out", dir + "/run",
                                "--ui",     "127.0.0.1:0"};
  if (!token.empty()) args.insert(args.end(), {"--ui-token", token});
  const pid_t app = spawn(args, dir + "/run.log");
  const auto give_up = [&](const std::string& why) {
    kill(app, SIGINT);
    waitFor(app);
    kill(server, SIGINT);
    waitFor(server);
    FAIL() << why << "\n" << readFile(dir + "/run.log");
  };
  // The console's port from `run`'s "ui: URL" line (bounded: 60 s).
  const std::regex ui_re("ui: http://127\\.0\\.0\\.1:([0-9]+)/");
  int ui_port = 0;
  for (int i = 0; i < 600 && ui_port == 0; ++i) {
    std::smatch m;
    const std::string text = readFile(dir + "/run.log");
    if (std::regex_search(text, m, ui_re)) ui_port = std::stoi(m[1]);
    else std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (ui_port == 0) return give_up("no 'ui: URL' line");
  const bool moving = waitUntilMidPush([&] { return simCommands(server_log); });
  if (!moving) return give_up("run never drove the robot");

  const std::string host = "Host: 127.0.0.1:" + std::to_string(ui_port) + "\r\n";
  Tricklers tricklers(ui_port, 100,
                      token.empty() ? "POST /api/goal HTTP/1.1\r\n" + host +
                                          "Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n"
                                    : "GET /api/state HTTP/1.1\r\n" + host + "X-Slow: ",
                      token.empty() ? " " : "a");
  std::atomic<bool> done{false};
  std::thread trickle([&] {
    while (!done) {
      tricklers.step();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  // All of them connected and mid-request, well before the push would end
  // on its own (12 s of the short scene).
  for (int i = 0; i < 60 && tricklers.opened() < 100; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));

  // What `curl -X POST http://127.0.0.1:PORT/api/stop` sends (with the token when there is one).
  const double sim_before = simTime(portOf(url));
  const double t_before = monotonicSeconds();
  const std::string auth = token.empty() ? "" : "Authorization: Bearer " + token + "\r\n";
  const std::string reply = roundTrip(ui_port, "POST /api/stop HTTP/1.1\r\n" + host + auth + "\r\n", 10.0);
  const double t_reply = monotonicSeconds();
  const std::optional<int> code = waitWithin(app, 60.0);
  done = true;
  trickle.join();
  if (!code) return give_up("run did not end after the Stop");
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // the driver's trailing zeros
  kill(server, SIGINT);
  waitFor(server);

  std::optional<SimCommand> first_zero;
  std::optional<SimCommand> last;
  for (const auto& c : simCommands(server_log)) {
    if (!first_zero && c.t >= t_before && c.zero) first_zero = c;
    last = c;
  }
  const std::string run_log = readFile(dir + "/run.log");
  std::printf("[measured] console Stop with 100 %s tricklers: HTTP %d after %.1f ms wall; first zero at sim-server "
              "%.1f ms simulated (%.1f ms monotonic) after the POST; %ld trickler connections opened, %ld closed by "
              "the console; run exit %d\n",
              token.empty() ? "body" : "header", statusOf(reply), (t_reply - t_before) * 1e3,
              first_zero ? (first_zero->sim - sim_before) * 1e3 : -1.0,
              first_zero ? (first_zero->t - t_before) * 1e3 : -1.0, tricklers.opened(), tricklers.closedByServer(),
              *code);
  EXPECT_EQ(statusOf(reply), 200) << reply;
  ASSERT_TRUE(first_zero) << "no zero reached the server after the Stop\n" << run_log;
  ASSERT_TRUE(std::isfinite(sim_before));
  EXPECT_LT(first_zero->sim - sim_before, 0.2);
  EXPECT_TRUE(last->zero) << "the robot was left moving";
  EXPECT_EQ(*code, 1) << run_log;
  const auto summary = readJson(dir + "/run/summary.json");
  EXPECT_TRUE(summary["stopped_by_operator"].get<bool>()) << summary.dump();
}

}  // namespace

TEST(ConsoleStop, StopsTheRobotWhileAHundredClientsTrickleBodies) {
  stopWhileAHundredTrickle("console_stop_bodies", "");
}

TEST(ConsoleStop, StopsTheRobotWhileAHundredUnauthenticatedClientsTrickleHeaders) {
  stopWhileAHundredTrickle("console_stop_headers", "stop-test-token");
}
