#pragma once
// Splits an MJPEG byte stream (multipart/x-mixed-replace parts, or JPEGs
// simply concatenated) into complete JPEG images, whatever the chunking.
//
// The parser walks the JPEG structure instead of searching for the first
// EOI after an SOI: marker segments are skipped by their length (so an EXIF
// thumbnail, which has its own SOI..EOI inside APP1, does not end the
// frame), and the entropy-coded data after SOS is scanned with its byte
// stuffing (FF00) and restart markers. Anything between images (multipart
// boundaries and headers, garbage) is skipped; a malformed image is dropped
// and the parser resynchronises at the next SOI. Memory is bounded: an image
// growing beyond `max_image_bytes` is dropped.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cp::perception {

class MjpegParser {
 public:
  static constexpr std::size_t kDefaultMaxImageBytes = 16u << 20;
  explicit MjpegParser(std::size_t max_image_bytes = kDefaultMaxImageBytes);

  /// Consumes `bytes`; returns the images they complete (SOI..EOI), oldest first.
  std::vector<std::string> feed(std::string_view bytes);

  /// Bytes held for an image not yet complete (at most max_image_bytes).
  std::size_t buffered() const { return buffer_.size(); }
  /// Images dropped for exceeding max_image_bytes.
  long oversizedImages() const { return oversized_; }
  /// Images dropped because their marker structure was broken.
  long malformedImages() const { return malformed_; }
  /// Forgets a partial image (after a reconnect).
  void reset();

 private:
  enum class State { kSeekStart, kMarker, kEntropy };
  void parse(std::vector<std::string>& out);
  void resync(std::size_t keep_from);

  std::size_t max_image_bytes_;
  std::string buffer_;  ///< from the current image's SOI (or leftover bytes while seeking one)
  std::size_t pos_ = 0; ///< parse position inside buffer_
  State state_ = State::kSeekStart;
  long oversized_ = 0, malformed_ = 0;
};

}  // namespace cp::perception
