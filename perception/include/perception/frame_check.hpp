#pragma once
// The gate every frame passes before it reaches the detector. libapriltag
// has no input checks of its own: a frame whose decimated height is below 3
// rows segfaults inside apriltag_detector_detect (measured with libapriltag
// 3.2 on Debian 12: height <= 2 * decimate crashes, whatever the width, blur
// or content), and a JPEG header may claim any size up to 65535 x 65535,
// which OpenCV then tries to allocate (or throws from imdecode). So frames
// are checked here, and compressed images are checked by their header before
// they are decoded.
#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/camera_info.hpp"

namespace cp::perception {

struct FrameLimits {
  /// Smallest accepted frame; 16 px keeps a margin of 8x over libapriltag's
  /// crash bound at the default decimate 2 (see forDecimation for larger ones).
  int min_width = 16, min_height = 16;
  /// Largest accepted frame: 8192 x 8192 x 3 bytes is 192 MiB, well beyond
  /// any camera we use, small enough that a lying header cannot exhaust memory.
  int max_width = 8192, max_height = 8192;
  /// When > 0, a frame must be exactly this size: the size the camera was
  /// calibrated at (a frame of another size makes K wrong, silently).
  int expected_width = 0, expected_height = 0;

  /// Default limits with the minimum raised for a detector decimating by
  /// `decimate` (libapriltag needs 1 + (h - 1) / decimate >= 3 rows; we ask
  /// for twice that: max(16, 4 * ceil(decimate)) on each side).
  static FrameLimits forDecimation(double decimate);
  /// These limits, requiring the frame size of `camera` (when it has one).
  FrameLimits withCamera(const cp::CameraIntrinsics& camera) const;
};

/// Why `image` must not be passed on, or nullopt when it is fine: empty, not
/// 8-bit with 1, 3 or 4 channels, smaller or larger than the limits, or not
/// the calibrated size.
std::optional<std::string> checkFrame(const cv::Mat& image, const FrameLimits& limits = {});
/// The size part of checkFrame, for a size read from a header.
std::optional<std::string> checkFrameSize(int width, int height, const FrameLimits& limits = {});

/// The size and colour components a compressed image declares in its header.
struct ImageHeader {
  int width = 0, height = 0, components = 0;
  std::string format;  ///< "jpeg" or "png"
};

/// Reads the frame header of a JPEG (the first SOFn segment: baseline,
/// progressive, lossless or arithmetic) or the IHDR of a PNG, without
/// decoding. Returns nullopt and sets `error` when the data is neither, or the
/// header is truncated or malformed before the size is reached.
std::optional<ImageHeader> readImageHeader(const std::uint8_t* data, std::size_t size, std::string& error);

/// Decodes a compressed image (cv::IMREAD_COLOR) only when its header's size
/// passes `limits`, then checks the decoded frame too. Never throws: returns an
/// empty Mat and sets `reason` on any refusal, decoder failure or exception.
cv::Mat decodeCheckedImage(const std::uint8_t* data, std::size_t size, const FrameLimits& limits,
                           std::string& reason);

}  // namespace cp::perception
