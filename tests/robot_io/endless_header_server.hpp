#pragma once
// A hostile robot on 127.0.0.1 (any free port) whose every reply is a status
// line and then header lines without end: as fast as the socket takes them,
// or one line per `line_period` s (trickled: each read is quick, the headers
// never end). Raw sockets, because an HTTP library would never send this.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace cp::test {

class EndlessHeaderServer {
 public:
  explicit EndlessHeaderServer(double line_period = 0.0) : line_period_(line_period) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listen_fd_, 16) != 0 || ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      throw std::runtime_error("EndlessHeaderServer: cannot listen on 127.0.0.1");
    port_ = ntohs(a.sin_port);
    acceptor_ = std::thread([this] { acceptLoop(); });
  }

  ~EndlessHeaderServer() {
    stop_ = true;
    acceptor_.join();
    std::lock_guard lock(mutex_);
    for (auto& t : connections_) t.join();
    ::close(listen_fd_);
  }

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  /// Header bytes written to clients so far (the kernel's buffers hold some).
  long long bytesSent() const { return sent_; }

 private:
  /// Waits up to 50 ms for `fd` to be ready for `events`; false when stopping.
  bool ready(int fd, short events) const {
    pollfd p{fd, events, 0};
    while (!stop_)
      if (::poll(&p, 1, 50) > 0) return true;
    return false;
  }

  void acceptLoop() {
    while (ready(listen_fd_, POLLIN)) {
      const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (fd < 0) continue;
      std::lock_guard lock(mutex_);
      connections_.emplace_back([this, fd] { serve(fd); });
    }
  }

  void serve(int fd) {
    // Each request: read it (up to its blank line), then headers forever.
    std::string request;
    char buf[4096];
    while (request.find("\r\n\r\n") == std::string::npos && request.size() < 65536 && ready(fd, POLLIN)) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      request.append(buf, static_cast<std::size_t>(n));
    }
    if (request.find("\r\n\r\n") != std::string::npos) {
      const std::string line = "X-Pad: " + std::string(100, 'a') + "\r\n";
      std::string out = "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\n";
      if (line_period_ <= 0.0)
        while (out.size() < 64 * 1024) out += line;  // as fast as possible: 64 kB a write
      for (;;) {
        std::size_t off = 0;
        while (off < out.size() && ready(fd, POLLOUT)) {
          const ssize_t n = ::send(fd, out.data() + off, out.size() - off, MSG_NOSIGNAL);
          if (n <= 0) break;
          off += static_cast<std::size_t>(n);
          sent_ += n;
        }
        if (off < out.size()) break;  // the client hung up, or we stop
        if (line_period_ > 0.0) {
          std::this_thread::sleep_for(std::chrono::duration<double>(line_period_));
          out = line;
        } else if (out.compare(0, 5, "HTTP/") == 0) {
          out.erase(0, out.find("X-Pad"));
        }
      }
    }
    ::close(fd);
  }

  double line_period_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<long long> sent_{0};
  std::thread acceptor_;
  std::mutex mutex_;
  std::vector<std::thread> connections_;
};

}  // namespace cp::test
