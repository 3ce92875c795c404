#include "calib/png_dpi.hpp"

#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/errors.hpp"

namespace cp::calib {

namespace {

constexpr std::size_t kSignature = 8;         // the PNG signature's bytes
constexpr std::size_t kIhdrEnd = 8 + 8 + 13 + 4;  // signature, IHDR length+type, its 13 bytes, CRC

/// CRC-32 of PNG chunks (ISO 3309, polynomial 0xEDB88320), over type and data.
std::uint32_t crc32(const std::string& bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (const unsigned char b : bytes) c = table[(c ^ b) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void putBigEndian(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xFFu));
}

std::uint32_t getBigEndian(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

}  // namespace

std::string encodePngWithDpi(const cv::Mat& image, int dpi) {
  if (dpi < 1 || dpi > 100000) throw InputError("PNG resolution: must be 1..100000 DPI (got " + std::to_string(dpi) + ")");
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", image, buf)) throw InputError("PNG: OpenCV cannot encode this image");
  std::string png(buf.begin(), buf.end());
  if (png.size() < kIhdrEnd || png.compare(12, 4, "IHDR") != 0)
    throw InputError("PNG: OpenCV's output does not start with IHDR");
  const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::string body = "pHYs";
  putBigEndian(body, ppm);
  putBigEndian(body, ppm);
  body.push_back('\x01');  // unit: the metre
  std::string chunk;
  putBigEndian(chunk, 9);
  chunk += body;
  putBigEndian(chunk, crc32(body));
  png.insert(kIhdrEnd, chunk);
  return png;
}

long pngPixelsPerMetre(const std::string& png) {
  std::size_t at = kSignature;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = getBigEndian(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (type == "pHYs" && length == 9 && at + 8 + 9 <= png.size())
      return png[at + 8 + 8] == '\x01' ? static_cast<long>(getBigEndian(png, at + 8)) : 0;
    if (type == "IDAT" || type == "IEND") return 0;  // pHYs must come before the image data
    at += 12 + length;
  }
  return 0;
}

}  // namespace cp::calib
