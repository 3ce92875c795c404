// The frame gate: sizes libapriltag cannot take, the cap, the calibrated
// size, and compressed headers refused before decoding.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "perception/frame_check.hpp"
#include "perception/tag_detector.hpp"

namespace cp::perception {
namespace {

std::vector<std::uint8_t> encode(const std::string& ext, const cv::Mat& img) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(ext, img, bytes));
  return bytes;
}

/// A real JPEG whose frame header (SOF0) is rewritten to claim w x h.
std::vector<std::uint8_t> jpegClaiming(int w, int h) {
  std::vector<std::uint8_t> jpg = encode(".jpg", cv::Mat(32, 32, CV_8UC3, cv::Scalar(10, 200, 30)));
  for (std::size_t i = 2; i + 8 < jpg.size(); ++i)
    if (jpg[i] == 0xFF && jpg[i + 1] == 0xC0) {
      jpg[i + 5] = static_cast<std::uint8_t>(h >> 8);
      jpg[i + 6] = static_cast<std::uint8_t>(h & 255);
      jpg[i + 7] = static_cast<std::uint8_t>(w >> 8);
      jpg[i + 8] = static_cast<std::uint8_t>(w & 255);
      return jpg;
    }
  ADD_FAILURE() << "no SOF0 in the encoded JPEG";
  return jpg;
}

TEST(FrameCheck, AcceptsOrdinaryFramesOfEveryDetectorType) {
  EXPECT_FALSE(checkFrame(cv::Mat(480, 640, CV_8UC3)));
  EXPECT_FALSE(checkFrame(cv::Mat(480, 640, CV_8UC1)));
  EXPECT_FALSE(checkFrame(cv::Mat(480, 640, CV_8UC4)));
  EXPECT_FALSE(checkFrame(cv::Mat(16, 16, CV_8UC1)));  // the minimum itself
}

TEST(FrameCheck, RefusesEmptyWrongTypeTinyAndHuge) {
  EXPECT_EQ(checkFrame(cv::Mat()).value_or(""), "empty frame");
  const auto wrong_type = checkFrame(cv::Mat(480, 640, CV_16UC1));
  ASSERT_TRUE(wrong_type);
  EXPECT_NE(wrong_type->find("16U"), std::string::npos) << *wrong_type;
  EXPECT_TRUE(checkFrame(cv::Mat(480, 640, CV_8UC2)));
  const auto tiny = checkFrame(cv::Mat(3, 640, CV_8UC3));
  ASSERT_TRUE(tiny);
  EXPECT_NE(tiny->find("640x3"), std::string::npos) << *tiny;
  EXPECT_TRUE(checkFrame(cv::Mat(640, 15, CV_8UC1)));
  const auto huge = checkFrame(cv::Mat(8193, 16, CV_8UC1));
  ASSERT_TRUE(huge);
  EXPECT_NE(huge->find("larger"), std::string::npos) << *huge;
}

TEST(FrameCheck, MinimumGrowsWithDecimation) {
  // libapriltag needs 1 + (h - 1) / decimate >= 3 rows; the limit doubles that.
  EXPECT_EQ(FrameLimits::forDecimation(2).min_height, 16);
  EXPECT_EQ(FrameLimits::forDecimation(8).min_height, 32);
  EXPECT_EQ(FrameLimits::forDecimation(2.5).min_width, 16);
  EXPECT_TRUE(checkFrame(cv::Mat(17, 640, CV_8UC1), FrameLimits::forDecimation(8)));
  EXPECT_FALSE(checkFrame(cv::Mat(32, 640, CV_8UC1), FrameLimits::forDecimation(8)));
}

TEST(FrameCheck, RefusesAFrameOfAnotherSizeThanTheCalibration) {
  const FrameLimits limits = FrameLimits{}.withCamera(cp::CameraIntrinsics::fromFov(1280, 720, 1.2));
  EXPECT_FALSE(checkFrame(cv::Mat(720, 1280, CV_8UC3), limits));
  const auto other = checkFrame(cv::Mat(480, 640, CV_8UC3), limits);
  ASSERT_TRUE(other);
  EXPECT_NE(other->find("1280x720"), std::string::npos) << *other;
}

TEST(FrameCheck, EveryCheckedSizeIsSafeForTheDetector) {
  // The frames just above the limit go through libapriltag without a crash
  // (below it, libapriltag 3.2 segfaults: that is why the limit exists).
  for (double decimate : {2.0, 8.0}) {  // the default and the largest allowed
    const FrameLimits limits = FrameLimits::forDecimation(decimate);
    DetectorParams params;
    params.decimate = static_cast<float>(decimate);
    const TagDetector detector(params);
    cv::Mat frame(limits.min_height, 640, CV_8UC1);
    cv::randu(frame, 0, 255);
    ASSERT_FALSE(checkFrame(frame, limits));
    EXPECT_NO_FATAL_FAILURE(detector.detect(frame));
  }
}

TEST(FrameCheck, ReadsJpegAndPngHeadersWithoutDecoding) {
  std::string error;
  const auto jpg = encode(".jpg", cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
  const auto h = readImageHeader(jpg.data(), jpg.size(), error);
  ASSERT_TRUE(h) << error;
  EXPECT_EQ(h->format, "jpeg");
  EXPECT_EQ(h->width, 64);
  EXPECT_EQ(h->height, 48);
  EXPECT_EQ(h->components, 3);
  const auto png = encode(".png", cv::Mat(20, 30, CV_8UC1, cv::Scalar(7)));
  const auto p = readImageHeader(png.data(), png.size(), error);
  ASSERT_TRUE(p) << error;
  EXPECT_EQ(p->format, "png");
  EXPECT_EQ(p->width, 30);
  EXPECT_EQ(p->height, 20);
  EXPECT_EQ(p->components, 1);
  // Progressive JPEG (SOF2) too.
  std::vector<std::uint8_t> prog;
  ASSERT_TRUE(cv::imencode(".jpg", cv::Mat(40, 50, CV_8UC3, cv::Scalar(9, 9, 9)), prog,
                           {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  const auto pr = readImageHeader(prog.data(), prog.size(), error);
  ASSERT_TRUE(pr) << error;
  EXPECT_EQ(pr->width, 50);
  EXPECT_EQ(pr->height, 40);
}

TEST(FrameCheck, TruncatedOrForeignHeadersAreRefusedWithAReason) {
  std::string error;
  const auto jpg = encode(".jpg", cv::Mat(48, 64, CV_8UC3));
  EXPECT_FALSE(readImageHeader(jpg.data(), 4, error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  const std::uint8_t text[] = {'h', 'e', 'l', 'l', 'o'};
  EXPECT_FALSE(readImageHeader(text, sizeof text, error));
  EXPECT_FALSE(readImageHeader(nullptr, 0, error));
  const std::uint8_t bad_marker[] = {0xFF, 0xD8, 0x12, 0x34};
  EXPECT_FALSE(readImageHeader(bad_marker, sizeof bad_marker, error));
  EXPECT_NE(error.find("no marker"), std::string::npos) << error;
}

TEST(FrameCheck, AHeaderClaiming60000SquareIsNeverDecoded) {
  const auto jpg = jpegClaiming(60000, 60000);
  std::string error;
  const auto h = readImageHeader(jpg.data(), jpg.size(), error);
  ASSERT_TRUE(h) << error;
  EXPECT_EQ(h->width, 60000);
  std::string reason;
  const cv::Mat img = decodeCheckedImage(jpg.data(), jpg.size(), FrameLimits{}, reason);
  EXPECT_TRUE(img.empty());
  EXPECT_NE(reason.find("60000x60000"), std::string::npos) << reason;
  EXPECT_NE(reason.find("larger"), std::string::npos) << reason;
}

TEST(FrameCheck, DecodeCheckedImageDecodesGoodAndRefusesTinyFrames) {
  std::string reason;
  const auto good = encode(".jpg", cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 255)));
  const cv::Mat img = decodeCheckedImage(good.data(), good.size(), FrameLimits{}, reason);
  ASSERT_FALSE(img.empty()) << reason;
  EXPECT_EQ(img.cols, 64);
  EXPECT_EQ(img.type(), CV_8UC3);
  const auto tiny = encode(".png", cv::Mat(3, 640, CV_8UC1));
  EXPECT_TRUE(decodeCheckedImage(tiny.data(), tiny.size(), FrameLimits{}, reason).empty());
  EXPECT_NE(reason.find("640x3"), std::string::npos) << reason;
  // A valid header followed by garbage: the decoder fails, nothing throws.
  std::vector<std::uint8_t> broken(good.begin(), good.begin() + static_cast<long>(good.size() / 3));
  broken.insert(broken.end(), 200, 0x55);
  EXPECT_NO_THROW(decodeCheckedImage(broken.data(), broken.size(), FrameLimits{}, reason));
}

}  // namespace
}  // namespace cp::perception
