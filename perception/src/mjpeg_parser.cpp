// MJPEG stream splitting (mjpeg_parser.hpp). The parse position is kept
// between feeds so that an image arriving in many small chunks is scanned
// once, not once per chunk.
#include "perception/mjpeg_parser.hpp"

#include <algorithm>

namespace cp::perception {
namespace {

constexpr unsigned char kMarker = 0xFF;
constexpr unsigned char kSoi = 0xD8, kEoi = 0xD9, kSos = 0xDA;
/// Input is taken in slices so that the buffer never exceeds its bound by more than one slice.
constexpr std::size_t kSlice = 64u << 10;

bool isRestartOrTem(unsigned char m) { return m == 0x01 || (m >= 0xD0 && m <= 0xD7); }
unsigned char byteAt(const std::string& s, std::size_t i) { return static_cast<unsigned char>(s[i]); }

}  // namespace

MjpegParser::MjpegParser(std::size_t max_image_bytes) : max_image_bytes_(std::max<std::size_t>(max_image_bytes, 4)) {}

void MjpegParser::reset() {
  buffer_.clear();
  pos_ = 0;
  state_ = State::kSeekStart;
}

void MjpegParser::resync(std::size_t keep_from) {
  ++malformed_;
  buffer_.erase(0, std::max<std::size_t>(keep_from, 1));  // at least the SOI's first byte: no endless loop
  pos_ = 0;
  state_ = State::kSeekStart;
}

std::vector<std::string> MjpegParser::feed(std::string_view bytes) {
  std::vector<std::string> out;
  for (std::size_t off = 0; off < bytes.size(); off += kSlice) {
    buffer_.append(bytes.substr(off, kSlice));
    parse(out);
    if (state_ != State::kSeekStart && buffer_.size() > max_image_bytes_) {
      ++oversized_;
      reset();
    }
  }
  return out;
}

void MjpegParser::parse(std::vector<std::string>& out) {
  for (;;) {
    switch (state_) {
      case State::kSeekStart: {
        const auto soi = buffer_.find("\xFF\xD8");
        if (soi == std::string::npos) {
          // Keep a trailing FF: it may be the first half of the next SOI.
          const bool keep = !buffer_.empty() && byteAt(buffer_, buffer_.size() - 1) == kMarker;
          buffer_.erase(0, buffer_.size() - (keep ? 1 : 0));
          return;
        }
        buffer_.erase(0, soi);
        pos_ = 2;
        state_ = State::kMarker;
        break;
      }
      case State::kMarker: {
        if (pos_ >= buffer_.size()) return;
        if (byteAt(buffer_, pos_) != kMarker) {
          resync(pos_);
          break;
        }
        while (pos_ + 1 < buffer_.size() && byteAt(buffer_, pos_ + 1) == kMarker) ++pos_;  // fill bytes
        if (pos_ + 1 >= buffer_.size()) return;
        const unsigned char m = byteAt(buffer_, pos_ + 1);
        if (m == kEoi) {
          out.emplace_back(buffer_, 0, pos_ + 2);
          buffer_.erase(0, pos_ + 2);
          pos_ = 0;
          state_ = State::kSeekStart;
          break;
        }
        if (isRestartOrTem(m)) {
          pos_ += 2;
          break;
        }
        if (m == kSoi || m == 0x00) {  // a new image before this one ended, or stuffing outside a scan
          resync(pos_);
          break;
        }
        if (pos_ + 4 > buffer_.size()) return;
        const std::size_t len = (std::size_t{byteAt(buffer_, pos_ + 2)} << 8) | byteAt(buffer_, pos_ + 3);
        if (len < 2) {
          resync(pos_);
          break;
        }
        pos_ += 2 + len;
        if (m == kSos) state_ = State::kEntropy;
        break;
      }
      case State::kEntropy: {
        // Entropy-coded data ends at the first FF not followed by 00 (stuffing), FF (fill) or RSTn.
        for (;;) {
          if (pos_ >= buffer_.size()) return;
          const auto ff = buffer_.find(static_cast<char>(kMarker), pos_);
          if (ff == std::string::npos) {
            pos_ = buffer_.size();
            return;
          }
          if (ff + 1 >= buffer_.size()) {
            pos_ = ff;
            return;
          }
          const unsigned char next = byteAt(buffer_, ff + 1);
          if (next == 0x00 || (next >= 0xD0 && next <= 0xD7)) {
            pos_ = ff + 2;
          } else if (next == kMarker) {
            pos_ = ff + 1;
          } else {
            pos_ = ff;
            state_ = State::kMarker;
            break;
          }
        }
        break;
      }
    }
  }
}

}  // namespace cp::perception
