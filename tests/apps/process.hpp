#pragma once
// Runs corridor_push as a child process: to completion (exit code and
// output), or in the background (a server) with its first output line.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace cp::test {

struct RunResult {
  int code = -1;
  std::string output;  ///< stdout and stderr together
};

inline std::vector<char*> argvOf(std::vector<std::string>& args) {
  std::vector<char*> v;
  for (auto& a : args) v.push_back(a.data());
  v.push_back(nullptr);
  return v;
}

/// `file_size_limit` > 0: no file the child (or its children) writes may grow
/// beyond this many bytes (RLIMIT_FSIZE, SIGXFSZ ignored): writes past it fail
/// with EFBIG, as on a full disk, with no root or tmpfs needed.
inline pid_t spawn(std::vector<std::string> args, const std::string& log_file, rlim_t file_size_limit = 0) {
  args.insert(args.begin(), CP_APP);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    if (file_size_limit > 0) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{file_size_limit, file_size_limit};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    auto argv = argvOf(args);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

inline int waitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline std::string readFile(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline RunResult run(const std::vector<std::string>& args, const std::string& log_file) {
  RunResult r;
  r.code = waitFor(spawn(args, log_file));
  r.output = readFile(log_file);
  return r;
}

/// The cells of one CSV line (telemetry.csv has no quoted cells).
inline std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

inline nlohmann::json readJson(const std::string& file) { return nlohmann::json::parse(readFile(file)); }

inline std::string tempDir(const std::string& name) {
  const std::string dir = std::string(CP_BINARY_DIR) + "/test_out/" + name;
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

inline std::string scene(const std::string& name) { return std::string(CP_SOURCE_DIR) + "/tests/apps/data/" + name; }
/// The product's own embedded scene (what `demo` runs).
inline std::string embeddedScene() { return std::string(CP_SOURCE_DIR) + "/data/scene.yaml"; }

/// Starts `corridor_push sim-server` on a free loopback port, its output to
/// dir/server.log; returns its pid and URL (-1 when it did not come up within
/// 30 s). `scene_file` empty: the short test scene at 15 fps; otherwise that
/// scene with the server's default options.
inline pid_t startServer(const std::string& dir, std::string& url, std::vector<std::string> extra = {},
                         const std::string& scene_file = "") {
  const std::string log = dir + "/server.log";
  std::vector<std::string> args{"sim-server", "--config", scene_file.empty() ? scene("short_scene.yaml") : scene_file,
                                "--port", "0"};
  if (scene_file.empty()) args.insert(args.end(), {"--fps", "15"});
  args.insert(args.end(), extra.begin(), extra.end());
  const pid_t pid = spawn(args, log);
  const std::regex re("sim-server: (http://127\\.0\\.0\\.1:[0-9]+)");
  for (int i = 0; i < 300; ++i) {
    std::smatch m;
    const std::string text = readFile(log);
    if (std::regex_search(text, m, re)) {
      url = m[1];
      return pid;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitFor(pid);
  return -1;
}

/// The operator's console URL from the app's "ui: URL" line in `log_file`;
/// empty when the line did not appear within 60 s.
inline std::string waitForConsoleUrl(const std::string& log_file) {
  const std::regex re("ui: (http://127\\.0\\.0\\.1:[0-9]+/)");
  for (int i = 0; i < 600; ++i) {
    std::smatch m;
    const std::string text = readFile(log_file);
    if (std::regex_search(text, m, re)) return m[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return "";
}

struct ServerCommand {
  double t = 0.0;  ///< arrival at the server, s on the monotonic clock
  bool zero = false;
};

/// The commands a sim-server started with --log-level debug applied, in
/// order, from its log (one line per command, robotino_server.cpp).
inline std::vector<ServerCommand> serverCommands(const std::string& log_file) {
  static const std::regex re(R"(omnidrive \[([-0-9.e+]+), ([-0-9.e+]+), ([-0-9.e+]+)\] at ([0-9.]+))");
  std::vector<ServerCommand> out;
  const std::string text = readFile(log_file);
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
    const auto& m = *it;
    ServerCommand c;
    c.t = std::stod(m[4]);
    c.zero = std::stod(m[1]) == 0.0 && std::stod(m[2]) == 0.0 && std::stod(m[3]) == 0.0;
    out.push_back(c);
  }
  return out;
}

/// Waits until the push is under way, as the commands `read()` returns (each
/// with `.zero`) show it: five motion commands in, and the last one motion.
/// Polls every 100 ms for at most 60 s; false when the robot never drove.
template <class ReadCommands>
bool waitUntilMidPush(ReadCommands read) {
  for (int i = 0; i < 600; ++i) {
    const auto cmds = read();
    int motion = 0;
    for (const auto& c : cmds) motion += c.zero ? 0 : 1;
    if (!cmds.empty() && motion >= 5 && !cmds.back().zero) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

/// The clock sim-server stamps commands with (core/clock.hpp).
inline double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace cp::test
