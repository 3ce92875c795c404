// perception::MjpegParser on any byte stream, in chunks chosen by the input.
// Checks: every image it returns is SOI..EOI; the buffer stays bounded; and
// the images do not depend on the chunking (fed whole vs fed in pieces).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_common.hpp"
#include "perception/mjpeg_parser.hpp"

namespace {

using cp::fuzz::finding;

void checkImages(const std::vector<std::string>& images) {
  for (const auto& img : images)
    if (img.size() < 4 || img.compare(0, 2, "\xFF\xD8") != 0 || img.compare(img.size() - 2, 2, "\xFF\xD9") != 0)
      finding("an image that is not SOI..EOI");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // First byte: the chunk length (1..256); the rest is the stream.
  const std::size_t chunk = std::size_t{data[0]} + 1;
  const std::string_view stream(reinterpret_cast<const char*>(data + 1), size - 1);

  cp::perception::MjpegParser whole;  // the default bound (16 MiB) is beyond any fuzz input: no drops
  std::vector<std::string> a = whole.feed(stream);
  checkImages(a);

  cp::perception::MjpegParser pieces;
  std::vector<std::string> b;
  for (std::size_t off = 0; off < stream.size(); off += chunk)
    for (auto& img : pieces.feed(stream.substr(off, chunk))) b.push_back(std::move(img));
  if (a != b) finding("the images depend on the chunking");
  if (whole.malformedImages() != pieces.malformedImages()) finding("malformed count depends on the chunking");

  // A tight bound: between feeds the buffer never holds more than it.
  cp::perception::MjpegParser tight(64);
  for (std::size_t off = 0; off < stream.size(); off += chunk) {
    checkImages(tight.feed(stream.substr(off, chunk)));
    if (tight.buffered() > 64) finding("buffer beyond its bound");
  }
  return 0;
}
