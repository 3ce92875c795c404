// An MJPEG-over-HTTP (or JPEG-per-request) frame source on a reader thread.
#include <httplib.h>

#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "perception/frame_check.hpp"
#include "perception/frame_source.hpp"
#include "perception/mjpeg_parser.hpp"

namespace cp::perception {
namespace {

// Splits "http://host:port/path?q" into "http://host:port" and "/path?q".
void splitUrl(const std::string& url, std::string& base, std::string& path) {
  const auto scheme_end = url.find("://");
  const auto slash = url.find('/', scheme_end == std::string::npos ? 0 : scheme_end + 3);
  base = slash == std::string::npos ? url : url.substr(0, slash);
  path = slash == std::string::npos ? "/" : url.substr(slash);
  if (base.size() <= scheme_end + 3) throw InputError("camera URL '" + url + "' has no host");
}

class HttpStreamSource final : public FrameSource {
 public:
  HttpStreamSource(const std::string& url, const FrameSourceOptions& o) : url_(url), opts_(o) {
    if (url.rfind("https://", 0) == 0)
      throw InputError("camera URL '" + url + "': https is not supported (plain http only)");
    splitUrl(url, base_, path_);
    if (!(o.timeout > 0.0 && o.timeout <= 3600.0))  // also refuses NaN (the cast below would be undefined)
      throw InputError("camera URL '" + url + "': timeout must lie in (0, 3600] s (got " + std::to_string(o.timeout) + ")");
    client_ = std::make_unique<httplib::Client>(base_);
    client_->set_connection_timeout(std::chrono::milliseconds(static_cast<int>(o.stream_timeout * 1000)));
    client_->set_read_timeout(std::chrono::milliseconds(static_cast<int>(o.stream_timeout * 1000)));
    thread_ = std::thread([this] { run(); });
  }
  ~HttpStreamSource() override {
    running_ = false;
    client_->stop();
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  bool read(Frame& f) override {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool got = cv_.wait_for(lock, std::chrono::duration<double>(opts_.timeout),
                                  [&] { return latest_seq_ > returned_seq_ || !running_; });
    if (!got || latest_seq_ <= returned_seq_) {
      error_ = "no frame from " + url_ + " within " + std::to_string(opts_.timeout) + " s" +
               (server_error_.empty() ? "" : " (" + server_error_ + ")");
      return false;
    }
    f.image = latest_;  // the reader thread never writes into a handed-out Mat: it decodes into new ones
    f.stamp = latest_stamp_;
    f.index = next_index_++;
    returned_seq_ = latest_seq_;
    error_.clear();
    return true;
  }
  std::string describe() const override { return "http stream " + url_; }
  std::string lastError() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  /// Decodes one complete JPEG from the stream after checking its header:
  /// a refused or undecodable frame is counted, never handed out.
  void publish(const std::string& jpeg) {
    std::string reason;
    cv::Mat img;
    try {
      img = decodeCheckedImage(reinterpret_cast<const std::uint8_t*>(jpeg.data()), jpeg.size(), opts_.limits, reason);
    } catch (const std::exception& e) {  // bad_alloc: decodeCheckedImage catches the decoder's own
      reason = e.what();
    }
    if (img.empty()) {
      countDrop(url_ + ": " + reason);
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = img;
    latest_stamp_ = monotonicNow();
    ++latest_seq_;
    server_error_.clear();
    cv_.notify_all();
  }

  /// Images the parser threw away (broken structure, oversized) are dropped frames too.
  void countParserDrops() {
    for (; parser_malformed_ < parser_.malformedImages(); ++parser_malformed_)
      countDrop(url_ + ": malformed JPEG in the stream");
    for (; parser_oversized_ < parser_.oversizedImages(); ++parser_oversized_)
      countDrop(url_ + ": JPEG larger than " + std::to_string(MjpegParser::kDefaultMaxImageBytes) + " bytes in the stream");
  }

  void setServerError(const std::string& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    server_error_ = e;
  }

  void sleepFor(double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return !running_.load(); });
  }

  /// The reader thread: nothing may escape it (an exception leaving a
  /// std::thread terminates the process), so every attempt is guarded and a
  /// failure becomes the server error read() reports, then a reconnect.
  void run() {
    while (running_) {
      try {
        attempt();
      } catch (const std::exception& e) {
        setServerError(std::string("reader: ") + e.what());
        sleepFor(opts_.reconnect_interval);
      } catch (...) {
        setServerError("reader: unknown exception");
        sleepFor(opts_.reconnect_interval);
      }
    }
  }

  /// One request: a stream read until it ends, or one snapshot.
  void attempt() {
    parser_.reset();
    bool single_image = false;
    auto res = client_->Get(
        path_,
        [&](const httplib::Response& r) {
          if (r.status != 200) {
            setServerError("HTTP " + std::to_string(r.status));
            return false;
          }
          single_image = r.get_header_value("Content-Type").rfind("image/", 0) == 0;
          return running_.load();
        },
        [&](const char* data, std::size_t len) {
          for (const std::string& jpeg : parser_.feed(std::string_view(data, len))) publish(jpeg);
          countParserDrops();
          return running_.load();
        });
    if (!running_) return;
    if (!res) {
      setServerError(httplib::to_string(res.error()));
      sleepFor(opts_.reconnect_interval);
    } else if (single_image && res->status == 200) {
      sleepFor(opts_.poll_interval);  // a snapshot URL: ask again
    } else {
      sleepFor(opts_.reconnect_interval);  // stream ended or HTTP error: reconnect
    }
  }

  std::string url_, base_, path_;
  FrameSourceOptions opts_;
  std::unique_ptr<httplib::Client> client_;
  std::thread thread_;
  std::atomic<bool> running_{true};
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  MjpegParser parser_;  // reader thread only, as are the two counts below
  long parser_malformed_ = 0, parser_oversized_ = 0;
  cv::Mat latest_;
  double latest_stamp_ = -1;
  long latest_seq_ = 0, returned_seq_ = 0;
  int next_index_ = 0;
  std::string error_, server_error_;
};

}  // namespace

std::unique_ptr<FrameSource> openHttpStream(const std::string& url, const FrameSourceOptions& o) {
  return std::make_unique<HttpStreamSource>(url, o);
}

}  // namespace cp::perception
