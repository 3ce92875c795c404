// The frame gate (frame_check.hpp): sizes checked before detection, and the
// headers of compressed frames checked before decoding.
#include "perception/frame_check.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <string_view>
#include <cmath>
#include <exception>

namespace cp::perception {
namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

std::optional<std::string> checkFrameSize(int w, int h, const FrameLimits& l) {
  if (w < l.min_width || h < l.min_height)
    return sizeText(w, h) + " is smaller than the minimum " + sizeText(l.min_width, l.min_height);
  if (w > l.max_width || h > l.max_height)
    return sizeText(w, h) + " is larger than the maximum " + sizeText(l.max_width, l.max_height);
  if ((l.expected_width > 0 && w != l.expected_width) || (l.expected_height > 0 && h != l.expected_height))
    return sizeText(w, h) + " is not the calibrated size " + sizeText(l.expected_width, l.expected_height);
  return std::nullopt;
}

namespace {

int be16(const std::uint8_t* p) { return (p[0] << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

/// SOF0..SOF15 carry the frame size; C4 (DHT), C8 (reserved) and CC (DAC)
/// share the range but are not frame headers.
bool isStartOfFrame(std::uint8_t m) { return m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC; }

std::optional<ImageHeader> readJpegHeader(const std::uint8_t* d, std::size_t size, std::string& error) {
  std::size_t pos = 2;  // after SOI
  for (;;) {
    if (pos >= size) break;
    if (d[pos] != 0xFF) {
      error = "JPEG: no marker at byte " + std::to_string(pos);
      return std::nullopt;
    }
    while (pos < size && d[pos] == 0xFF) ++pos;  // fill bytes
    if (pos >= size) break;
    const std::uint8_t m = d[pos++];
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) continue;  // TEM, RSTn: no length
    if (m == 0xD8 || m == 0xD9 || m == 0xDA || m == 0x00) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", m);
      error = std::string("JPEG: marker ") + hex + " before the frame header";
      return std::nullopt;
    }
    if (pos + 2 > size) break;
    const int len = be16(d + pos);
    if (len < 2) {
      error = "JPEG: segment length " + std::to_string(len) + " at byte " + std::to_string(pos);
      return std::nullopt;
    }
    if (isStartOfFrame(m)) {
      if (len < 8) {
        error = "JPEG: frame header of " + std::to_string(len) + " bytes";
        return std::nullopt;
      }
      if (pos + 8 > size) break;
      ImageHeader h;
      h.format = "jpeg";
      h.height = be16(d + pos + 3);
      h.width = be16(d + pos + 5);
      h.components = d[pos + 7];
      return h;
    }
    pos += static_cast<std::size_t>(len);
  }
  error = "JPEG: truncated before the frame header";
  return std::nullopt;
}

std::optional<ImageHeader> readPngHeader(const std::uint8_t* d, std::size_t size, std::string& error) {
  // Signature (8), IHDR length (4) and type (4), then width, height (4 each),
  // bit depth and colour type.
  if (size < 26 || std::string_view(reinterpret_cast<const char*>(d + 12), 4) != "IHDR") {
    error = "PNG: no IHDR header";
    return std::nullopt;
  }
  const std::uint32_t w = be32(d + 16), h = be32(d + 20);
  if (w > INT_MAX || h > INT_MAX) {
    error = "PNG: size " + std::to_string(w) + "x" + std::to_string(h) + " out of range";
    return std::nullopt;
  }
  ImageHeader out;
  out.format = "png";
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  switch (d[25]) {
    case 0: out.components = 1; break;
    case 2: out.components = 3; break;
    case 3: out.components = 3; break;  // palette
    case 4: out.components = 2; break;
    case 6: out.components = 4; break;
    default: error = "PNG: colour type " + std::to_string(d[25]); return std::nullopt;
  }
  return out;
}

}  // namespace

FrameLimits FrameLimits::forDecimation(double decimate) {
  FrameLimits l;
  if (std::isfinite(decimate) && decimate > 1.0) {
    const int side = static_cast<int>(std::min(4.0 * std::ceil(decimate), 4096.0));
    l.min_width = std::max(l.min_width, side);
    l.min_height = std::max(l.min_height, side);
  }
  return l;
}

FrameLimits FrameLimits::withCamera(const cp::CameraIntrinsics& camera) const {
  FrameLimits l = *this;
  if (camera.width > 0 && camera.height > 0) {
    l.expected_width = camera.width;
    l.expected_height = camera.height;
  }
  return l;
}

std::optional<std::string> checkFrame(const cv::Mat& image, const FrameLimits& limits) {
  if (image.empty()) return std::string("empty frame");
  if (image.dims != 2) return "frame has " + std::to_string(image.dims) + " dimensions";
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    return "frame type " + cv::typeToString(image.type()) + " is not 8-bit gray, BGR or BGRA";
  return checkFrameSize(image.cols, image.rows, limits);
}

std::optional<ImageHeader> readImageHeader(const std::uint8_t* data, std::size_t size, std::string& error) {
  static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (data != nullptr && size >= 2 && data[0] == 0xFF && data[1] == 0xD8) return readJpegHeader(data, size, error);
  if (data != nullptr && size >= 8 && std::equal(kPng, kPng + 8, data)) return readPngHeader(data, size, error);
  error = "neither a JPEG nor a PNG";
  return std::nullopt;
}

cv::Mat decodeCheckedImage(const std::uint8_t* data, std::size_t size, const FrameLimits& limits,
                           std::string& reason) {
  std::string error;
  const auto header = readImageHeader(data, size, error);
  if (!header) {
    reason = error;
    return {};
  }
  if (const auto bad = checkFrameSize(header->width, header->height, limits)) {
    reason = header->format + " header: " + *bad;
    return {};
  }
  if (size > static_cast<std::size_t>(INT_MAX)) {
    reason = "compressed image of " + std::to_string(size) + " bytes";
    return {};
  }
  cv::Mat img;
  try {
    const cv::Mat buf(1, static_cast<int>(size), CV_8U, const_cast<std::uint8_t*>(data));
    img = cv::imdecode(buf, cv::IMREAD_COLOR);
  } catch (const std::exception& e) {
    reason = header->format + " decoder: " + e.what();
    return {};
  }
  if (img.empty()) {
    reason = header->format + ": cannot be decoded";
    return {};
  }
  if (const auto bad = checkFrame(img, limits)) {
    reason = "decoded " + header->format + ": " + *bad;
    return {};
  }
  return img;
}

}  // namespace cp::perception
