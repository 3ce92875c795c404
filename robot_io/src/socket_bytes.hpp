#pragma once
// How many bytes the kernel has received on a TCP socket, for bounding a
// reply by what arrived rather than by what the HTTP library chose to keep.
// Private to robot_io.
namespace cp::robot_io {

/// Bytes received on TCP socket `fd` since it connected (TCP_INFO's
/// tcpi_bytes_received, Linux 4.1+); -1 when it cannot tell.
long long socketBytesReceived(int fd);

}  // namespace cp::robot_io
