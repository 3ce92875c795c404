#include "robot_io/dead_man_switch.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "dead_man_protocol.hpp"
#include "robot_io/robotino_url.hpp"

extern char** environ;

namespace cp::robot_io {

namespace {

void requireWithin(double v, const char* name, double lo, double hi) {
  if (!(v > lo && v <= hi))
    throw InputError(std::string("dead-man switch: ") + name + " must be within (" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                     std::to_string(v) + ")");
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Waits up to timeout_s for `fd` to be readable (or closed). False on timeout.
bool waitReadable(int fd, double timeout_s) {
  const double deadline = monotonicNow() + timeout_s;
  for (;;) {
    const double left = deadline - monotonicNow();
    if (left <= 0.0) return false;
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::ceil(left * 1e3)));
    if (r > 0) return true;
    if (r < 0 && errno != EINTR) return true;  // let the read report it
  }
}

}  // namespace

std::filesystem::path DeadManSwitch::defaultSupervisorPath() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw RuntimeFault("dead-man switch: cannot find this executable (/proc/self/exe: " +
                       ec.message() + ")");
  return exe.parent_path() / kSupervisorName;
}

DeadManSwitch::DeadManSwitch(const DeadManParams& params) : params_(params) {
  const RobotinoUrl url = parseRobotinoUrl(params_.url);  // InputError naming the value
  if (params_.sid.empty() ||
      params_.sid.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                    "0123456789_-") != std::string::npos)
    throw InputError("dead-man switch: sid '" + params_.sid + "' may only use [A-Za-z0-9_-]");
  requireWithin(params_.zero_duration, "zero_duration", 0.0, 10.0);
  requireWithin(params_.zero_hz, "zero_hz", 0.0, 200.0);
  requireWithin(params_.request_timeout, "request_timeout", 0.0, 5.0);
  requireWithin(params_.ready_timeout, "ready_timeout", 0.0, 60.0);
  requireWithin(params_.heartbeat_period, "heartbeat_period", 0.004, 1.0);
  requireWithin(params_.heartbeat_timeout, "heartbeat_timeout", 2.0 * params_.heartbeat_period, 10.0);
  if (params_.supervisor.empty()) params_.supervisor = defaultSupervisorPath();
  const std::string exe = params_.supervisor.string();
  if (::access(exe.c_str(), X_OK) != 0)
    throw RuntimeFault("dead-man switch: supervisor " + exe +
                       " is missing or not executable (build the target " + kSupervisorName +
                       "; it must sit next to the program that drives the robot)");

  // Close-on-exec on both ends: no other child of this (threaded) process may
  // inherit them, or our death would not close the supervisor's end.
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw RuntimeFault(std::string("dead-man switch: socketpair: ") + std::strerror(errno));
  // The child's end must not already be fd 3: dup2(3, 3) would keep close-on-exec.
  const int child_end = ::fcntl(sv[1], F_DUPFD_CLOEXEC, 10);
  ::close(sv[1]);
  if (child_end < 0) {
    ::close(sv[0]);
    throw RuntimeFault(std::string("dead-man switch: fcntl: ") + std::strerror(errno));
  }

  std::vector<std::string> args{exe,
                                "--fd", std::to_string(deadman::kChildFd),
                                "--url", url.str(),
                                "--sid", params_.sid,
                                "--duration", number(params_.zero_duration),
                                "--hz", number(params_.zero_hz),
                                "--request-timeout", number(params_.request_timeout),
                                "--heartbeat", number(params_.heartbeat_period)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, child_end, deadman::kChildFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Own process group: a Ctrl-C at the terminal (SIGINT to the foreground
  // group) must not take the supervisor down with us. Default signal
  // handling and an empty mask, whatever this process had set.
  sigset_t all, none;
  sigfillset(&all);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, exe.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(child_end);
  if (rc != 0) {
    ::close(sv[0]);
    throw RuntimeFault("dead-man switch: cannot start " + exe + ": " + std::strerror(rc));
  }
  fd_ = sv[0];
  pid_ = pid;
  spawned_pid_ = pid;

  // Armed only once the supervisor says so (it has parsed the URL and is
  // watching the socket).
  std::string got;
  const double deadline = monotonicNow() + params_.ready_timeout;
  while (got.find(deadman::kReady) == std::string::npos) {
    if (!waitReadable(fd_, deadline - monotonicNow())) break;
    char buf[64];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n <= 0 && !(n < 0 && errno == EINTR)) break;
    if (n > 0) got.append(buf, static_cast<std::size_t>(n));
  }
  if (got.find(deadman::kReady) == std::string::npos) {
    ::close(fd_);
    fd_ = -1;
    reap(0.5);
    throw RuntimeFault("dead-man switch: supervisor " + exe + " did not report ready within " +
                       number(params_.ready_timeout) + " s");
  }
  last_beat_ = monotonicNow();
  inbox_ = got.substr(got.find(deadman::kReady) + std::char_traits<char>::length(deadman::kReady));
  readBeats();
  spdlog::debug("dead-man switch armed: supervisor pid {} watches {}", pid_, url.str());
}

DeadManSwitch::~DeadManSwitch() {
  if (armed()) {
    spdlog::warn("dead-man switch: released without disarm; the supervisor sends zeros");
    trip();
  }
  if (pid_ > 0) reap(params_.zero_duration + 1.0);
}

void DeadManSwitch::disarm() {
  if (!armed()) return;
  const std::string msg = std::string(deadman::kDisarm);
  // MSG_NOSIGNAL: a supervisor that died already must not SIGPIPE us.
  const ssize_t n = ::send(fd_, msg.data(), msg.size(), MSG_NOSIGNAL);
  if (n != static_cast<ssize_t>(msg.size()))
    spdlog::warn("dead-man switch: could not disarm the supervisor ({})", std::strerror(errno));
  ::close(fd_);
  fd_ = -1;
  reap(1.0);
}

void DeadManSwitch::trip() {
  if (!armed()) return;
  ::close(fd_);
  fd_ = -1;
}

std::optional<std::string> DeadManSwitch::check() { return check(monotonicNow()); }

std::optional<std::string> DeadManSwitch::check(double now) {
  if (lost_ || !armed()) return lost_;
  // Everything the supervisor wrote since the last tick, without waiting.
  for (;;) {
    char buf[512];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) {
      inbox_.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    readBeats();
    // Closed (0) or broken: the supervisor is gone, however it went.
    int status = 0;
    std::string how = n == 0 ? "closed its end of the socket" : std::string("socket error: ") + std::strerror(errno);
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      how += WIFSIGNALED(status) ? " (killed by signal " + std::to_string(WTERMSIG(status)) + ")"
                                 : " (exited with " + std::to_string(WEXITSTATUS(status)) + ")";
      pid_ = -1;  // reaped
    } else {
      how += " (killed or crashed)";
    }
    lose(how);
    return lost_;
  }
  readBeats();
  const double age = now - last_beat_;
  if (age > params_.heartbeat_timeout) {
    char silent[32];
    std::snprintf(silent, sizeof silent, "%.2f", age);
    lose(std::string("sent no heartbeat for ") + silent + " s (heartbeat_timeout " +
         number(params_.heartbeat_timeout) + " s; stopped or hung)");
    return lost_;
  }
  return std::nullopt;
}

void DeadManSwitch::readBeats() {
  const std::size_t prefix = std::char_traits<char>::length(deadman::kBeat);
  std::size_t start = 0;
  for (std::size_t end; (end = inbox_.find('\n', start)) != std::string::npos; start = end + 1) {
    if (inbox_.compare(start, prefix, deadman::kBeat) != 0) continue;  // not a beat (a torn line): skipped
    const std::string text = inbox_.substr(start + prefix, end - start - prefix);
    char* stop = nullptr;
    const double t = std::strtod(text.c_str(), &stop);
    if (stop != text.c_str() && *stop == '\0' && std::isfinite(t)) last_beat_ = std::max(last_beat_, t);
  }
  inbox_.erase(0, start);
  if (inbox_.size() > 4096) inbox_.clear();  // no line ends: nothing of it is a beat
}

void DeadManSwitch::lose(const std::string& how) {
  lost_ = std::string("dead-man supervisor ") + kSupervisorName + " (pid " + std::to_string(spawned_pid_) +
          ") lost: " + how +
          "; nothing would zero the robot should this process die";
  ::close(fd_);
  fd_ = -1;
  // A stopped supervisor must not wake later and zero a robot someone else
  // drives by then; SIGKILL ends a stopped process too. Reaped on destruction.
  if (pid_ > 0) ::kill(pid_, SIGKILL);
}

void DeadManSwitch::reap(double timeout_s) {
  if (pid_ <= 0) return;
  const double deadline = monotonicNow() + timeout_s;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || (r < 0 && errno == ECHILD)) break;
    if (monotonicNow() >= deadline) {
      spdlog::warn("dead-man switch: supervisor pid {} did not exit; killing it", pid_);
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  pid_ = -1;
}

std::unique_ptr<DeadManSwitch> armDeadManSwitch(const RestParams& rest) {
  DeadManParams p;
  p.url = rest.url;
  p.sid = rest.sid;
  // A silent supervisor stops the push as soon as a dead link would.
  p.heartbeat_timeout = std::max(rest.link_timeout, 4.0 * p.heartbeat_period);
  return std::make_unique<DeadManSwitch>(p);
}

}  // namespace cp::robot_io
