// MjpegParser: images out of a multipart stream whatever the chunking,
// nested thumbnails, garbage and broken images skipped, memory bounded.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <random>
#include <string>
#include <vector>

#include "perception/mjpeg_parser.hpp"

namespace cp::perception {
namespace {

std::string jpeg(int k, int w = 160, int h = 120) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(30 * k, 90, 250 - 30 * k));
  cv::putText(img, std::to_string(k), {w / 3, h / 2}, cv::FONT_HERSHEY_SIMPLEX, 1.5, cv::Scalar(255, 255, 255), 3);
  std::vector<uchar> bytes;
  cv::imencode(".jpg", img, bytes);
  return {bytes.begin(), bytes.end()};
}

std::string part(const std::string& jpg) {
  return "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpg.size()) + "\r\n\r\n" + jpg +
         "\r\n";
}

/// A JPEG carrying a complete JPEG thumbnail inside an APP1 segment, as
/// cameras write EXIF: a parser that stops at the first EOI cuts it short.
std::string withThumbnail(const std::string& main, const std::string& thumb) {
  const std::size_t len = thumb.size() + 2 + 6;
  std::string app1 = "\xFF\xE1";
  app1 += static_cast<char>(len >> 8);
  app1 += static_cast<char>(len & 255);
  app1 += std::string("Exif\0\0", 6);
  app1 += thumb;
  return main.substr(0, 2) + app1 + main.substr(2);
}

TEST(MjpegParser, SplitsAMultipartStreamFedInOneChunk) {
  const std::vector<std::string> jpgs = {jpeg(0), jpeg(1), jpeg(2)};
  std::string stream;
  for (const auto& j : jpgs) stream += part(j);
  MjpegParser parser;
  const auto images = parser.feed(stream);
  ASSERT_EQ(images.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(images[i], jpgs[i]) << i;
  EXPECT_EQ(parser.buffered(), 0u);  // the trailing CRLF is not kept
  EXPECT_EQ(parser.malformedImages(), 0);
}

TEST(MjpegParser, ChunkingDoesNotMatter) {
  const std::vector<std::string> jpgs = {jpeg(3), jpeg(4), jpeg(5), jpeg(6)};
  std::string stream;
  for (const auto& j : jpgs) stream += part(j);
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    MjpegParser parser;
    std::vector<std::string> images;
    for (std::size_t off = 0; off < stream.size();) {
      const std::size_t n = trial == 0 ? 1 : std::uniform_int_distribution<std::size_t>(1, 3000)(rng);
      for (auto& img : parser.feed(std::string_view(stream).substr(off, n))) images.push_back(std::move(img));
      off += n;
    }
    EXPECT_EQ(images, jpgs) << "trial " << trial;
  }
}

TEST(MjpegParser, AThumbnailInsideApp1DoesNotEndTheImage) {
  const std::string full = withThumbnail(jpeg(7), jpeg(8, 32, 24));
  MjpegParser parser;
  const auto images = parser.feed(part(full) + part(jpeg(9)));
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0], full);
  const cv::Mat decoded = cv::imdecode(std::vector<uchar>(images[0].begin(), images[0].end()), cv::IMREAD_COLOR);
  EXPECT_EQ(decoded.cols, 160);
}

TEST(MjpegParser, ProgressiveImagesWithSeveralScansAreKeptWhole) {
  cv::Mat img(64, 80, CV_8UC3);
  cv::randu(img, 0, 255);
  std::vector<uchar> bytes;
  ASSERT_TRUE(cv::imencode(".jpg", img, bytes, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  const std::string prog(bytes.begin(), bytes.end());
  MjpegParser parser;
  const auto images = parser.feed(part(prog) + part(prog));
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0], prog);
}

TEST(MjpegParser, GarbageAndBrokenImagesAreSkippedAndCounted) {
  const std::string good = jpeg(1);
  std::string stream = "junk before anything \xFF\x01 more";
  stream += std::string("\xFF\xD8", 2) + "not a marker";  // an SOI followed by garbage
  stream += part(good);
  stream += std::string("\xFF\xD8\xFF\xE0\x00\x01", 6);  // a segment length below 2
  stream += part(good);
  MjpegParser parser;
  const auto images = parser.feed(stream);
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0], good);
  EXPECT_EQ(images[1], good);
  EXPECT_EQ(parser.malformedImages(), 2);
}

TEST(MjpegParser, AnImageStartingInsideAnotherResynchronises) {
  const std::string a = jpeg(2), b = jpeg(3);
  // `a` cut off in the middle of its header, then a whole `b`.
  const std::string stream = a.substr(0, 20) + b;
  MjpegParser parser;
  const auto images = parser.feed(stream);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0], b);
}

TEST(MjpegParser, MemoryIsBounded) {
  MjpegParser parser(4096);
  cv::Mat noise(240, 320, CV_8UC3);
  cv::randu(noise, 0, 255);  // noise does not compress: tens of kilobytes
  std::vector<uchar> bytes;
  cv::imencode(".jpg", noise, bytes);
  const std::string big(bytes.begin(), bytes.end());
  ASSERT_GT(big.size(), 4096u * 2);
  const std::string small = jpeg(5, 32, 24);
  ASSERT_LT(small.size(), 4096u);
  std::vector<std::string> images;
  for (std::size_t off = 0; off < big.size(); off += 512) {
    for (auto& i : parser.feed(std::string_view(big).substr(off, 512))) images.push_back(i);
    EXPECT_LE(parser.buffered(), 4096u + 512u);
  }
  for (auto& i : parser.feed(part(small))) images.push_back(i);
  EXPECT_EQ(parser.oversizedImages(), 1);
  ASSERT_FALSE(images.empty());
  EXPECT_EQ(images.back(), small);
  // A megabyte of bytes without any marker keeps nothing.
  MjpegParser idle;
  EXPECT_TRUE(idle.feed(std::string(1u << 20, 'x')).empty());
  EXPECT_LE(idle.buffered(), 1u);
}

TEST(MjpegParser, ResetForgetsAPartialImage) {
  const std::string a = jpeg(6), b = jpeg(7);
  MjpegParser parser;
  EXPECT_TRUE(parser.feed(a.substr(0, a.size() / 2)).empty());
  EXPECT_GT(parser.buffered(), 0u);
  parser.reset();
  EXPECT_EQ(parser.buffered(), 0u);
  const auto images = parser.feed(a.substr(a.size() / 2) + b);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0], b);
}

}  // namespace
}  // namespace cp::perception
