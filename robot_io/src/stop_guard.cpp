#include "robot_io/stop_guard.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cp::robot_io {

namespace {

struct Registry {
  std::mutex mutex;             // guards drivers, guards, the handlers
  std::recursive_mutex stopping;  // serialises stopAll (terminate may nest)
  std::condition_variable all_gone;
  std::vector<Driver*> drivers;
  int guards = 0;
  StopGuardParams params;
  bool signals_installed = false;
  struct sigaction old_int {}, old_term {};
  std::terminate_handler old_terminate = nullptr;
  std::thread watcher;
};

// Leaked on purpose: usable from signal watcher and terminate at any time,
// even during static destruction.
Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

std::atomic<int> g_signal{0};
std::atomic<bool> g_stop_requested{false};
std::atomic<bool> g_zeros_done{false};
int g_pipe[2] = {-1, -1};

extern "C" void onStopSignal(int signo) {
  // Only async-signal-safe calls here.
  if (g_stop_requested.load() && g_zeros_done.load()) _exit(128 + signo);  // second ^C
  int expected = 0;
  g_signal.compare_exchange_strong(expected, signo);
  const unsigned char byte = static_cast<unsigned char>(signo);
  if (g_pipe[1] >= 0) {
    const ssize_t n = write(g_pipe[1], &byte, 1);
    (void)n;
  }
}

void stopDrivers(const std::vector<Driver*>& drivers, double timeout) {
  // Zeros to every driver first, then wait for each: one slow robot must
  // not delay the others' stop.
  for (Driver* d : drivers) d->stop();
  for (Driver* d : drivers)
    if (!d->stopAndWait(timeout))
      spdlog::error("stop: zero command not confirmed within {:.2f} s ({})", timeout,
                    d->lastError());
}

void watcherLoop() {
  for (;;) {
    unsigned char byte = 0;
    const ssize_t n = read(g_pipe[0], &byte, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || byte == 0) return;  // shutdown marker
    if (g_stop_requested.load()) continue;
    const int signo = byte;
    spdlog::warn("signal {}: stopping the robot", signo);
    g_stop_requested = true;  // first, so control loops stop commanding at once
    StopGuard::stopAll();
    g_zeros_done = true;
    auto& r = registry();
    std::unique_lock lock(r.mutex);
    const bool exited = r.all_gone.wait_for(
        lock, std::chrono::duration<double>(r.params.exit_grace), [&] { return r.guards == 0; });
    if (!exited) {
      spdlog::error("signal {}: program did not exit within {:.1f} s, ending it", signo,
                    r.params.exit_grace);
      std::_Exit(128 + signo);
    }
  }
}

[[noreturn]] void onTerminate() {
  // A fatal error: stop the robot before the process dies.
  StopGuard::stopAll();
  auto& r = registry();
  if (r.old_terminate) r.old_terminate();
  std::abort();
}

void installHandlers(Registry& r) {
  r.old_terminate = std::set_terminate(onTerminate);
  if (!r.params.handle_signals) return;
  if (pipe2(g_pipe, O_CLOEXEC) != 0) {
    spdlog::error("stop guard: pipe2 failed; SIGINT/SIGTERM will not stop the robot gracefully");
    return;
  }
  fcntl(g_pipe[1], F_SETFL, O_NONBLOCK);
  g_signal = 0;
  g_stop_requested = false;
  g_zeros_done = false;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, &r.old_int);
  sigaction(SIGTERM, &sa, &r.old_term);
  r.signals_installed = true;
  r.watcher = std::thread(watcherLoop);
}

void uninstallHandlers(Registry& r, std::unique_lock<std::mutex>& lock) {
  std::set_terminate(r.old_terminate);
  if (!r.signals_installed) return;
  sigaction(SIGINT, &r.old_int, nullptr);
  sigaction(SIGTERM, &r.old_term, nullptr);
  r.signals_installed = false;
  const unsigned char zero = 0;
  const ssize_t n = write(g_pipe[1], &zero, 1);
  (void)n;
  std::thread watcher = std::move(r.watcher);
  lock.unlock();  // the watcher may be waiting for the registry
  r.all_gone.notify_all();
  if (watcher.joinable()) watcher.join();
  lock.lock();
  close(g_pipe[0]);
  close(g_pipe[1]);
  g_pipe[0] = g_pipe[1] = -1;
}

}  // namespace

StopGuard::StopGuard(StopGuardParams params) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  if (r.guards++ == 0) {
    r.params = params;
    installHandlers(r);
  }
}

StopGuard::StopGuard(std::initializer_list<Driver*> drivers, StopGuardParams params)
    : StopGuard(params) {
  for (Driver* d : drivers)
    if (d) add(*d);
}

StopGuard::~StopGuard() {
  auto& r = registry();
  {
    // Under `stopping`, so a concurrent stopAll never holds a driver that
    // is about to be unregistered (and destroyed by its owner).
    std::lock_guard stop_lock(r.stopping);
    std::vector<Driver*> mine;
    {
      std::lock_guard lock(r.mutex);
      mine.swap(owned_);
    }
    stopDrivers(mine, r.params.stop_timeout);
    std::lock_guard lock(r.mutex);
    for (Driver* d : mine)
      r.drivers.erase(std::remove(r.drivers.begin(), r.drivers.end(), d), r.drivers.end());
  }
  std::unique_lock lock(r.mutex);
  if (--r.guards == 0) uninstallHandlers(r, lock);
  r.all_gone.notify_all();
}

void StopGuard::add(Driver& driver) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  r.drivers.push_back(&driver);
  owned_.push_back(&driver);
}

void StopGuard::remove(Driver& driver) {
  auto& r = registry();
  std::lock_guard stop_lock(r.stopping);  // not while a stop uses it
  std::lock_guard lock(r.mutex);
  r.drivers.erase(std::remove(r.drivers.begin(), r.drivers.end(), &driver), r.drivers.end());
  owned_.erase(std::remove(owned_.begin(), owned_.end(), &driver), owned_.end());
}

bool StopGuard::stopRequested() { return g_stop_requested.load(); }

int StopGuard::signalNumber() { return g_signal.load(); }

void StopGuard::stopAll() {
  auto& r = registry();
  std::lock_guard stop_lock(r.stopping);
  std::vector<Driver*> drivers;
  double timeout;
  {
    std::lock_guard lock(r.mutex);
    drivers = r.drivers;
    timeout = r.params.stop_timeout;
  }
  stopDrivers(drivers, timeout);
}

}  // namespace cp::robot_io
