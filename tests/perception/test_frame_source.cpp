// Frame sources: video files with and without sidecar stamps, still images,
// an MJPEG stream and a snapshot URL served on loopback, and bad input.
#include <gtest/gtest.h>
#include <httplib.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>
#include <thread>

#include "core/errors.hpp"
#include "perception/frame_source.hpp"

namespace cp::perception {
namespace {
namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("cp_frames_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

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
