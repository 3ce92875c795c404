// Frame sources: video files with and without sidecar stamps, still images,
// an MJPEG stream and a snapshot URL served on loopback, and bad input.
#include <gtest/gtest.h>
#include <httplib.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/errors.hpp"
#include "perception/frame_check.hpp"
#include "perception/frame_source.hpp"
#include "temp_dir.hpp"

namespace cp::perception {
namespace {
namespace fs = std::filesystem;

// This process's folder, removed when its tests are done (temp_dir.hpp).
fs::path tempDir() { return cp::test::processTempDir("frames"); }

cv::Mat numberedFrame(int k) {
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(20 * k, 100, 200 - 20 * k));
  cv::putText(img, std::to_string(k), {60, 80}, cv::FONT_HERSHEY_SIMPLEX, 2, cv::Scalar(255, 255, 255), 3);
  return img;
}

fs::path writeVideo(const std::string& name, int frames, double fps) {
  const fs::path file = tempDir() / name;
  cv::VideoWriter w(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, {160, 120});
  EXPECT_TRUE(w.isOpened());
  for (int k = 0; k < frames; ++k) w.write(numberedFrame(k));
  return file;
}

TEST(FrameSource, VideoStampsComeFromTheSidecarOrTheFrameRate) {
  const fs::path video = writeVideo("clip.avi", 5, 25.0);
  {
    auto src = openFrameSource(video.string());
    Frame f;
    std::vector<double> stamps;
    while (src->read(f)) stamps.push_back(f.stamp);
    ASSERT_EQ(stamps.size(), 5u);
    EXPECT_NEAR(stamps[4], 4 / 25.0, 1e-9);
    EXPECT_TRUE(src->isFinite());
  }
  std::ofstream(video.string() + ".timestamps") << "frame,t\n0,10.0\n1,10.05\n2,10.11\n3,10.2\n";
  auto src = openFrameSource(video.string());
  Frame f;
  std::vector<double> stamps;
  std::vector<int> indices;
  while (src->read(f)) {
    stamps.push_back(f.stamp);
    indices.push_back(f.index);
  }
  ASSERT_EQ(stamps.size(), 5u);
  EXPECT_DOUBLE_EQ(stamps[2], 10.11);
  EXPECT_NEAR(stamps[4], 10.2 + 1 / 25.0, 1e-9);  // past a truncated sidecar: the frame rate
  EXPECT_EQ(indices, (std::vector<int>{0, 1, 2, 3, 4}));
  fs::remove(video.string() + ".timestamps");
}

TEST(FrameSource, BadFilesAreInputErrorsNamingThem) {
  const auto expectNamed = [](const std::function<void()>& f, const std::string& name) {
    try {
      f();
      FAIL() << "no exception for " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expectNamed([] { openFrameSource("/nonexistent/video.mp4"); }, "/nonexistent/video.mp4");
  const fs::path not_video = tempDir() / "notes.avi";
  std::ofstream(not_video) << "not a video";
  expectNamed([&] { openFrameSource(not_video.string()); }, "notes.avi");
  expectNamed([] { openFrameSource("sim"); }, "sim");
  const fs::path stamps = tempDir() / "bad.timestamps";
  std::ofstream(stamps) << "0.0\n0.1\n0.05\n";
  expectNamed([&] { loadFrameTimestamps(stamps); }, "line 3");
  const fs::path bad_image = tempDir() / "broken.png";
  std::ofstream(bad_image) << "garbage";
  auto src = openFrameSource(bad_image.string());
  Frame f;
  expectNamed([&] { src->read(f); }, "broken.png");
}

TEST(FrameSource, StillImagesInOrder) {
  std::vector<fs::path> files;
  for (int k = 0; k < 3; ++k) {
    files.push_back(tempDir() / ("img" + std::to_string(k) + ".png"));
    cv::imwrite(files.back().string(), numberedFrame(k));
  }
  auto src = openImageFiles(files);
  Frame f;
  int n = 0;
  while (src->read(f)) {
    EXPECT_EQ(f.index, n);
    EXPECT_EQ(f.image.cols, 160);
    ++n;
  }
  EXPECT_EQ(n, 3);
}

class LoopbackCamera {
 public:
  LoopbackCamera() {
    std::vector<uchar> jpg;
    cv::imencode(".jpg", numberedFrame(3), jpg);
    jpeg_.assign(jpg.begin(), jpg.end());
    server_.Get("/snapshot.jpg", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(jpeg_, "image/jpeg");
    });
    server_.Get("/stream.mjpg", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content_provider("multipart/x-mixed-replace; boundary=frame",
                               [this](std::size_t, httplib::DataSink& sink) {
                                 for (int k = 0; k < 5 && !stop_; ++k) {
                                   const std::string part = "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                                                            std::to_string(jpeg_.size()) + "\r\n\r\n" + jpeg_ + "\r\n";
                                   if (!sink.write(part.data(), part.size())) return false;
                                   std::this_thread::sleep_for(std::chrono::milliseconds(20));
                                 }
                                 sink.done();
                                 return true;
                               });
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~LoopbackCamera() {
    stop_ = true;
    server_.stop();
    thread_.join();
  }
  std::string url(const std::string& path) const { return "http://127.0.0.1:" + std::to_string(port_) + path; }

 private:
  httplib::Server server_;
  std::string jpeg_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

TEST(FrameSource, MjpegStreamAndSnapshotUrlDeliverDecodedFrames) {
  LoopbackCamera cam;
  FrameSourceOptions o;
  o.timeout = 2.0;
  for (const char* path : {"/stream.mjpg", "/snapshot.jpg"}) {
    auto src = openFrameSource(cam.url(path), o);
    Frame f;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(src->read(f)) << path << ": " << src->lastError();
      EXPECT_EQ(f.image.cols, 160);
      EXPECT_EQ(f.index, k);
      EXPECT_GT(f.stamp, 0);
    }
  }
}

// --- Bad frames: dropped and counted, never handed out, never a crash. ---

/// A real JPEG whose SOF0 is rewritten to claim w x h (a few bytes that
/// would make imdecode allocate gigabytes, or throw on the reader thread).
std::string jpegClaiming(int w, int h) {
  std::vector<uchar> jpg;
  cv::imencode(".jpg", numberedFrame(0), jpg);
  for (std::size_t i = 2; i + 8 < jpg.size(); ++i)
    if (jpg[i] == 0xFF && jpg[i + 1] == 0xC0) {
      jpg[i + 5] = static_cast<uchar>(h >> 8);
      jpg[i + 6] = static_cast<uchar>(h & 255);
      jpg[i + 7] = static_cast<uchar>(w >> 8);
      jpg[i + 8] = static_cast<uchar>(w & 255);
      break;
    }
  return {jpg.begin(), jpg.end()};
}

std::string encoded(const cv::Mat& img, const std::string& ext = ".jpg") {
  std::vector<uchar> bytes;
  cv::imencode(ext, img, bytes);
  return {bytes.begin(), bytes.end()};
}

/// The number numberedFrame(k) was made with, from its blue channel.
int frameNumber(const cv::Mat& img) { return static_cast<int>(std::lround(img.at<cv::Vec3b>(5, 5)[0] / 20.0)); }

TEST(FrameSource, TinyAndHugeClaimedImagesAreDroppedAndCounted) {
  const fs::path d = tempDir();
  const fs::path tiny = d / "tiny.png", huge = d / "huge.jpg", good = d / "good.png";
  ASSERT_TRUE(cv::imwrite(tiny.string(), cv::Mat(3, 640, CV_8UC3, cv::Scalar(1, 2, 3))));
  std::ofstream(huge, std::ios::binary) << jpegClaiming(60000, 60000);
  ASSERT_TRUE(cv::imwrite(good.string(), numberedFrame(1)));
  auto src = openImageFiles({tiny, good, huge, good});
  Frame f;
  std::vector<int> indices;
  while (src->read(f)) {
    EXPECT_FALSE(checkFrame(f.image)) << "a refused frame was handed out";
    indices.push_back(f.index);
  }
  EXPECT_EQ(indices, (std::vector<int>{1, 3}));  // the good ones, with their positions
  EXPECT_EQ(src->droppedFrames(), 2);
  EXPECT_NE(src->lastDropReason().find("huge.jpg"), std::string::npos) << src->lastDropReason();
  EXPECT_NE(src->lastDropReason().find("60000x60000"), std::string::npos) << src->lastDropReason();
}

TEST(FrameSource, LimitsOfTheOptionsApplyToFilesAndVideos) {
  const fs::path video = writeVideo("small.avi", 3, 25.0);  // 160x120 frames
  FrameSourceOptions o;
  o.limits = FrameLimits{}.withCamera(cp::CameraIntrinsics::fromFov(640, 480, 1.0));
  auto src = openFrameSource(video.string(), o);
  Frame f;
  EXPECT_FALSE(src->read(f));  // every frame has the wrong size for the calibration
  EXPECT_EQ(src->droppedFrames(), 3);
  EXPECT_NE(src->lastDropReason().find("640x480"), std::string::npos) << src->lastDropReason();
}

/// Serves /stream.mjpg: good frames 0..2, a 640x3 JPEG, a JPEG claiming
/// 60000x60000, a part with garbage, then good frames 3..5, once per connection.
class BadFrameCamera {
 public:
  BadFrameCamera() {
    for (int k = 0; k < 3; ++k) parts_.push_back(encoded(numberedFrame(k)));
    parts_.push_back(encoded(cv::Mat(3, 640, CV_8UC3, cv::Scalar(200, 200, 200))));
    parts_.push_back(jpegClaiming(60000, 60000));
    parts_.push_back(std::string("\xFF\xD8\xFF\xC0\x00\x11garbage", 13));
    for (int k = 3; k < 6; ++k) parts_.push_back(encoded(numberedFrame(k)));
    server_.Get("/stream.mjpg", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content_provider("multipart/x-mixed-replace; boundary=frame", [this](std::size_t, httplib::DataSink& sink) {
        for (const std::string& jpg : parts_) {
          if (stop_) return false;
          const std::string part = "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                                   std::to_string(jpg.size()) + "\r\n\r\n" + jpg + "\r\n";
          if (!sink.write(part.data(), part.size())) return false;
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
        }
        sink.done();
        return true;
      });
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~BadFrameCamera() {
    stop_ = true;
    server_.stop();
    thread_.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/stream.mjpg"; }

 private:
  std::vector<std::string> parts_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

TEST(FrameSource, BadFramesInAnMjpegStreamAreDroppedAndTheStreamGoesOn) {
  BadFrameCamera cam;
  FrameSourceOptions o;
  o.timeout = 2.0;
  o.reconnect_interval = 0.05;
  auto src = openFrameSource(cam.url(), o);
  Frame f;
  int last_number = -1;
  // Bounded: the stream repeats on reconnect; stop once a frame from after the bad ones arrived.
  for (int reads = 0; reads < 40 && last_number < 3; ++reads) {
    ASSERT_TRUE(src->read(f)) << src->lastError();
    EXPECT_FALSE(checkFrame(f.image)) << "a refused frame was handed out";
    EXPECT_EQ(f.image.cols, 160);
    last_number = frameNumber(f.image);
  }
  EXPECT_GE(last_number, 3) << "no good frame after the bad ones";
  // The tiny frame and the huge claim are refused and counted; the garbage
  // part is counted too when the parser hands it over as a frame, but the
  // parser may also skip it as not-a-JPEG while resyncing (chunk boundaries).
  EXPECT_GE(src->droppedFrames(), 2);
}

TEST(FrameSource, UnreachableUrlTimesOutWithAReasonInsteadOfCrashing) {
  FrameSourceOptions o;
  o.timeout = 0.3;
  o.reconnect_interval = 0.05;
  // A port nobody listens on (bound then released).
  int port = 0;
  {
    httplib::Server s;
    port = s.bind_to_any_port("127.0.0.1");
  }
  auto src = openFrameSource("http://127.0.0.1:" + std::to_string(port) + "/cam0", o);
  Frame f;
  EXPECT_FALSE(src->read(f));
  EXPECT_NE(src->lastError().find("no frame"), std::string::npos) << src->lastError();
  EXPECT_THROW(openFrameSource("https://example.invalid/cam0", o), InputError);
}

}  // namespace
}  // namespace cp::perception
