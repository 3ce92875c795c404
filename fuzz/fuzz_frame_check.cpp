// perception's frame gate: the JPEG/PNG header reader and the checked
// decoder (header size refused before decoding). Checks: a header it reads
// lies within the input; an image it decodes passes checkFrame.
#include <cstdio>
#include <cstdlib>

#include "fuzz_common.hpp"
#include "perception/frame_check.hpp"

using cp::fuzz::finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cp::perception;
  std::string error;
  const auto header = readImageHeader(data, size, error);
  if (!header && error.empty()) finding("a refused header without a reason");
  if (header && (header->width < 0 || header->height < 0)) finding("a negative size");
  // Small limits keep each decode fast; the check is the same at any size.
  FrameLimits limits;
  limits.max_width = limits.max_height = 512;
  std::string reason;
  try {
    const cv::Mat img = decodeCheckedImage(data, size, limits, reason);
    if (img.empty() && reason.empty()) finding("a refused image without a reason");
    if (!img.empty() && checkFrame(img, limits)) finding("decodeCheckedImage returned a frame checkFrame refuses");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING: decodeCheckedImage threw: %s\n", e.what());
    std::abort();
  }
  return 0;
}
