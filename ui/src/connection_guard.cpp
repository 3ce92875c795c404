#include "connection_guard.hpp"

#include <sys/socket.h>

#include <algorithm>

namespace cp::ui {

struct ConnectionGuard::Entry {
  int fd = -1;
  std::string client;
  bool waiting = true;
  double since = 0.0;   ///< s, when it began waiting
  bool shut = false;    ///< shut down by the guard; the server has not closed it yet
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

ConnectionGuard::Entry* ConnectionGuard::oldestWaiting(const std::string& client, const Entry* except) const {
  Entry* best = nullptr;
  for (const auto& e : entries_) {
    if (e.get() == except || e->shut || !e->waiting) continue;
    if (!client.empty() && e->client != client) continue;
    if (!best || e->since < best->since) best = e.get();
  }
  return best;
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
    if (Entry* victim = oldestWaiting(cap.scope, e)) {
      close(*victim);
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
  e->waiting = false;
}

void ConnectionGuard::waiting(Entry* e, double now) {
  if (!e) return;
  std::lock_guard lock(mutex_);
  e->waiting = true;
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
  for (const auto& e : entries_)
    if (e->waiting && now - e->since > limits_.request_timeout_s && close(*e)) ++n;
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
