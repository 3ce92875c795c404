#include "mjpeg_streams.hpp"

#include <microhttpd.h>
#include <poll.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "core/clock.hpp"

namespace cp::ui {

struct MjpegStreams::Stream {
  MjpegStreams* owner = nullptr;
  MHD_Connection* connection = nullptr;
  int fd = -1;
  std::uint64_t last_seq = 0;
  double next_due = 0.0;
  bool suspended = false;
  bool viewer_gone = false;
  // The part being written: head, JPEG, CRLF; `offset` bytes of it are out.
  std::string head;
  std::shared_ptr<const std::string> jpeg;
  std::size_t offset = 0;

  std::size_t partSize() const { return jpeg ? head.size() + jpeg->size() + 2 : 0; }
};

MjpegStreams::MjpegStreams(FrameEncoder& encoder, int max_streams, double max_fps)
    : encoder_(encoder), max_streams_(std::max(0, max_streams)), period_s_(max_fps > 0 ? 1.0 / max_fps : 0.0) {}

MjpegStreams::~MjpegStreams() = default;

MHD_Response* MjpegStreams::open(MHD_Connection* connection, int fd) {
  std::lock_guard lock(mutex_);
  if (closed_ || static_cast<int>(streams_.size()) >= max_streams_) return nullptr;
  auto* s = new Stream;
  s->owner = this;
  s->connection = connection;
  s->fd = fd;
  MHD_Response* r = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 64 * 1024, &MjpegStreams::read, s,
                                                      &MjpegStreams::release);
  if (!r) {
    delete s;
    return nullptr;
  }
  streams_.push_back(s);
  return r;
}

ssize_t MjpegStreams::fill(Stream& s, char* buf, std::size_t max) {
  std::size_t n = 0;
  const std::size_t total = s.partSize();
  while (n < max && s.offset < total) {
    const std::size_t head = s.head.size(), body = s.jpeg->size();
    const char* src;
    std::size_t avail;
    if (s.offset < head) {
      src = s.head.data() + s.offset;
      avail = head - s.offset;
    } else if (s.offset < head + body) {
      src = s.jpeg->data() + (s.offset - head);
      avail = head + body - s.offset;
    } else {
      src = "\r\n" + (s.offset - head - body);
      avail = total - s.offset;
    }
    const std::size_t k = std::min(avail, max - n);
    std::memcpy(buf + n, src, k);
    n += k;
    s.offset += k;
  }
  return static_cast<ssize_t>(n);
}

ssize_t MjpegStreams::read(void* cls, std::uint64_t, char* buf, std::size_t max) {
  Stream& s = *static_cast<Stream*>(cls);
  MjpegStreams& self = *s.owner;
  std::lock_guard lock(self.mutex_);
  if (s.viewer_gone) return MHD_CONTENT_READER_END_WITH_ERROR;
  if (self.closed_) return MHD_CONTENT_READER_END_OF_STREAM;
  if (s.jpeg && s.offset < s.partSize()) return fill(s, buf, max);
  const EncodedFrame frame = self.encoder_.latest();
  const double now = monotonicNow();
  if (frame.jpeg && frame.seq > s.last_seq && now >= s.next_due) {
    s.last_seq = frame.seq;
    s.next_due = now + self.period_s_;
    s.jpeg = frame.jpeg;
    s.head = std::string("--") + kMjpegBoundary + "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
             std::to_string(frame.jpeg->size()) + "\r\n\r\n";
    s.offset = 0;
    return fill(s, buf, max);
  }
  // Nothing to send yet: step out of the server's loop until wake().
  MHD_suspend_connection(s.connection);
  s.suspended = true;
  return 0;
}

void MjpegStreams::release(void* cls) {
  auto* s = static_cast<Stream*>(cls);
  MjpegStreams& self = *s->owner;
  {
    std::lock_guard lock(self.mutex_);
    self.streams_.erase(std::remove(self.streams_.begin(), self.streams_.end(), s), self.streams_.end());
  }
  delete s;
}

void MjpegStreams::wake(double now) {
  std::vector<MHD_Connection*> resume;
  {
    std::lock_guard lock(mutex_);
    const std::uint64_t latest = encoder_.latest().seq;
    for (Stream* s : streams_) {
      if (!s->suspended) continue;
      // A waiting stream writes nothing, so only the socket tells that the
      // viewer left; its slot is freed at once rather than at the next frame.
      pollfd p{s->fd, static_cast<short>(POLLRDHUP), 0};
      if (poll(&p, 1, 0) > 0 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR))) s->viewer_gone = true;
      if (closed_ || s->viewer_gone || (latest > s->last_seq && now >= s->next_due)) {
        s->suspended = false;
        resume.push_back(s->connection);
      }
    }
  }
  // Outside the lock (see DeferredReplies::complete): only the caller that
  // cleared `suspended` resumes, and a suspended connection is never freed.
  for (MHD_Connection* c : resume) MHD_resume_connection(c);
}

void MjpegStreams::shutdown() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  wake(monotonicNow());
}

int MjpegStreams::viewers() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(streams_.size());
}

}  // namespace cp::ui
