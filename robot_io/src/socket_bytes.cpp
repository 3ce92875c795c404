#include "socket_bytes.hpp"

// linux/tcp.h, not netinet/tcp.h: glibc's tcp_info lacks tcpi_bytes_received.
// The two cannot share a translation unit (httplib.h includes glibc's), hence
// this file of its own.
#include <linux/tcp.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstddef>

namespace cp::robot_io {

long long socketBytesReceived(int fd) {
  if (fd < 0) return -1;
  tcp_info info{};
  socklen_t len = sizeof info;
  if (::getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &len) != 0 ||
      len < offsetof(tcp_info, tcpi_bytes_received) + sizeof info.tcpi_bytes_received)
    return -1;
  return static_cast<long long>(info.tcpi_bytes_received);
}

}  // namespace cp::robot_io
