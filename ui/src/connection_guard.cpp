#include "connection_guard.hpp"

#include <sys/socket.h>

#include <algorithm>

namespace cp::ui {

namespace {

/// s a reply may sit unsent before its connection may be closed to make room.
constexpr double kStuckReply = 1.0;

}  // namespace

struct ConnectionGuard::Entry {
  enum class State { Waiting, Working, Sending };
  int fd = -1;
  std::string client;
  State state = State::Waiting;
  double since = 0.0;  ///< s, when it entered its state
  bool shut = false;   ///< shut down by the guard; the server has not closed it yet
};

ConnectionGuard::ConnectionGuard(const ConnectionLimits& limits) : limits_(limits) {
  limits_.max_connections = std::max(1, limits_.max_connections);
  limits_.max_per_client = std::max(1, limits_.max_per_client);
}

ConnectionGuard::~ConnectionGuard() = default;

bool ConnectionGuard::close(Entry& e) {
  if (e.shut) return false;
  e.shut = true;
  shutdown(e.fd, SHUT_RDWR);
  return true;
}

ConnectionGuard::Entry* ConnectionGuard::victim(const std::string& client, const Entry* except, double now) const {
  Entry* waiting = nullptr;
  Entry* stuck = nullptr;
  for (const auto& e : entries_) {
    if (e.get() == except || e->shut) continue;
    if (!client.empty() && e->client != client) continue;
    if (e->state == Entry::State::Waiting && (!waiting || e->since < waiting->since)) waiting = e.get();
    if (e->state == Entry::State::Sending && now - e->since > kStuckReply && (!stuck || e->since < stuck->since))
      stuck = e.get();
  }
  return waiting ? waiting : stuck;
}

int ConnectionGuard::liveCount(const std::string& client) const {
  int n = 0;
  for (const auto& e : entries_)
    if (!e->shut && (client.empty() || e->client == client)) ++n;
  return n;
}

ConnectionGuard::Entry* ConnectionGuard::opened(int fd, const std::string& client, double now) {
  std::lock_guard lock(mutex_);
  auto entry = std::make_unique<Entry>();
  entry->fd = fd;
  entry->client = client;
  entry->since = now;
  Entry* e = entry.get();
  entries_.push_back(std::move(entry));
  // The client's own cap first, then the total; each closes one connection
  // at most, as each new connection adds one.
  const struct {
    std::string scope;
    int cap;
  } caps[] = {{client, limits_.max_per_client}, {std::string(), limits_.max_connections}};
  for (const auto& cap : caps) {
    if (e->shut || liveCount(cap.scope) <= cap.cap) continue;
    if (Entry* v = victim(cap.scope, e, now)) {
      close(*v);
      ++counts_.evicted;
    } else {
      close(*e);
      ++counts_.refused;
    }
  }
  return e;
}

void ConnectionGuard::busy(Entry* e) {
  if (!e) return;
  std::lock_guard lock(mutex_);
  e->state = Entry::State::Working;
}

void ConnectionGuard::sending(Entry* e, double now) {
  if (!e) return;
  std::lock_guard lock(mutex_);
  e->state = Entry::State::Sending;
  e->since = now;
}

void ConnectionGuard::waiting(Entry* e, double now) {
  if (!e) return;
  std::lock_guard lock(mutex_);
  e->state = Entry::State::Waiting;
  e->since = now;
}

void ConnectionGuard::closed(Entry* e) {
  if (!e) return;
  std::lock_guard lock(mutex_);
  const auto it = std::find_if(entries_.begin(), entries_.end(), [e](const auto& p) { return p.get() == e; });
  if (it != entries_.end()) entries_.erase(it);
}

int ConnectionGuard::reap(double now) {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const auto& e : entries_) {
    const double age = now - e->since;
    const bool late = (e->state == Entry::State::Waiting && age > limits_.request_timeout_s) ||
                      (e->state == Entry::State::Sending && age > limits_.reply_timeout_s);
    if (late && close(*e)) ++n;
  }
  counts_.timed_out += n;
  return n;
}

ConnectionGuard::Counts ConnectionGuard::counts() const {
  std::lock_guard lock(mutex_);
  Counts c = counts_;
  c.open = static_cast<int>(entries_.size());
  return c;
}

}  // namespace cp::ui
