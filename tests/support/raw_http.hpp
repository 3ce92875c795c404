#pragma once
// HTTP over raw loopback sockets, for tests that must send what a normal
// client never would: a request trickled a byte at a time, a POST with no
// Content-Length, a 50 MB body, a foreign Host. Every wait is bounded.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace cp::test {

/// A blocking TCP connection to 127.0.0.1:port; fd() < 0 when connecting failed.
class RawConnection {
 public:
  /// `receive_buffer` > 0: SO_RCVBUF in bytes, for a client that takes a reply slowly.
  explicit RawConnection(int port, int receive_buffer = 0) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) return;
    if (receive_buffer > 0) setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) close();
  }
  ~RawConnection() { close(); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  int fd() const { return fd_; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  /// Sends all of `data`; false when the peer closed or reset.
  bool send(const std::string& data) {
    std::size_t done = 0;
    while (fd_ >= 0 && done < data.size()) {
      const ssize_t n = ::send(fd_, data.data() + done, data.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return fd_ >= 0;
  }

  /// Reads until the peer closes, `enough` says the reply is complete, or
  /// `timeout_s` passed; returns what arrived.
  template <class Enough>
  std::string read(double timeout_s, Enough enough) {
    std::string got;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    char buf[4096];
    while (fd_ >= 0 && !enough(got)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      got.append(buf, static_cast<std::size_t>(n));
    }
    return got;
  }

  /// One whole reply (head and a Content-Length body), or what came before the timeout.
  std::string readReply(double timeout_s) {
    return read(timeout_s, [](const std::string& s) {
      const auto head_end = s.find("\r\n\r\n");
      if (head_end == std::string::npos) return false;
      const auto cl = s.find("Content-Length: ");
      if (cl == std::string::npos || cl > head_end) return true;
      const std::size_t length = std::stoul(s.substr(cl + 16));
      return s.size() >= head_end + 4 + length;
    });
  }

  /// True when the peer closed (or reset) the connection within `timeout_s`.
  bool closedWithin(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    char buf[4096];
    while (fd_ >= 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      if (::recv(fd_, buf, sizeof buf, 0) <= 0) return true;
    }
    return true;
  }

 private:
  int fd_ = -1;
};

/// The status code of a reply ("HTTP/1.1 200 OK..."), 0 when there is none.
inline int statusOf(const std::string& reply) {
  if (reply.size() < 12 || reply.compare(0, 5, "HTTP/") != 0) return 0;
  return std::atoi(reply.c_str() + 9);
}

/// The body of a reply (after the head), empty when there is none.
inline std::string bodyOf(const std::string& reply) {
  const auto at = reply.find("\r\n\r\n");
  return at == std::string::npos ? std::string() : reply.substr(at + 4);
}

/// A request with a body, as a browser or curl sends it; `extra` are header lines ending in "\r\n".
inline std::string postRequest(int port, const std::string& path, const std::string& body,
                               const std::string& content_type = "application/json", const std::string& extra = "") {
  std::string r = "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n" + extra;
  if (!content_type.empty()) r += "Content-Type: " + content_type + "\r\n";
  return r + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

/// Sends one request on a fresh connection and returns the reply (bounded by `timeout_s`).
inline std::string roundTrip(int port, const std::string& request, double timeout_s = 10.0) {
  RawConnection c(port);
  if (c.fd() < 0 || !c.send(request)) return {};
  return c.readReply(timeout_s);
}

/// kB of resident memory of this process (VmRSS in /proc/self/status), or of `pid`.
inline long residentKb(int pid = 0) {
  std::ifstream in(pid > 0 ? "/proc/" + std::to_string(pid) + "/status" : "/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

/// Clients that keep connections to 127.0.0.1:port open by sending a request
/// a byte at a time and never finishing it, as a slow or hostile client
/// does: `head` is sent once connected, then one byte of `trickle` per
/// connection every step(). A connection the server closes (or answers) is
/// opened again at the next step, so `count` of them keep trying for as long
/// as the object lives. Non-blocking throughout: a server that does not
/// accept cannot stall the steps.
class Tricklers {
 public:
  Tricklers(int port, int count, std::string head, std::string trickle)
      : port_(port), head_(std::move(head)), trickle_(std::move(trickle)), conns_(static_cast<std::size_t>(count)) {}
  ~Tricklers() {
    for (auto& c : conns_)
      if (c.fd >= 0) ::close(c.fd);
  }
  Tricklers(const Tricklers&) = delete;
  Tricklers& operator=(const Tricklers&) = delete;

  void step() {
    for (auto& c : conns_) {
      if (c.fd < 0) {
        open(c);
        continue;
      }
      pollfd p{c.fd, static_cast<short>(POLLIN | POLLOUT), 0};
      if (poll(&p, 1, 0) < 0) continue;
      if (!c.connected) {
        if (!(p.revents & (POLLOUT | POLLERR | POLLHUP))) continue;  // still connecting
        int err = 0;
        socklen_t len = sizeof err;
        getsockopt(c.fd, SOL_SOCKET, SO_ERROR, &err, &len);
        if (err != 0) {
          drop(c, false);
          continue;
        }
        c.connected = true;
        ++opened_;
      }
      if (p.revents & (POLLIN | POLLERR | POLLHUP)) {
        // Closed, reset, or answered (a 408 or 401 ends it as well).
        drop(c, true);
        continue;
      }
      if (c.head_sent < head_.size()) {
        const ssize_t n = ::send(c.fd, head_.data() + c.head_sent, head_.size() - c.head_sent,
                                 MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0) c.head_sent += static_cast<std::size_t>(n);
        continue;
      }
      const char byte = trickle_[c.sent % trickle_.size()];
      if (::send(c.fd, &byte, 1, MSG_NOSIGNAL | MSG_DONTWAIT) == 1) ++c.sent;
    }
  }
  /// Connections that completed the TCP handshake so far, over all attempts.
  long opened() const { return opened_; }
  long closedByServer() const { return closed_by_server_; }

 private:
  struct Conn {
    int fd = -1;
    bool connected = false;
    std::size_t head_sent = 0, sent = 0;
  };
  void open(Conn& c) {
    c = Conn{};
    c.fd = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    if (c.fd < 0) return;
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port_));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(c.fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 && errno != EINPROGRESS)
      drop(c, false);
  }
  void drop(Conn& c, bool by_server) {
    if (c.fd >= 0) ::close(c.fd);
    c = Conn{};
    if (by_server) ++closed_by_server_;
  }

  int port_;
  std::string head_, trickle_;
  std::vector<Conn> conns_;
  std::atomic<long> opened_{0}, closed_by_server_{0};  // read by other threads while step() runs
};

}  // namespace cp::test
