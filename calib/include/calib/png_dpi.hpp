#pragma once
// A PNG that carries its print resolution: OpenCV's imwrite writes no pHYs
// chunk, so a printer driver falls back to its own DPI (72 or 96) and prints
// the tag at the wrong size. This encodes with OpenCV and inserts the pHYs
// chunk (pixels per metre, PNG 1.2 section 4.2.4.2) right after IHDR.
#include <opencv2/core.hpp>

#include <string>

namespace cp::calib {

/// The image as PNG bytes with a pHYs chunk of `dpi` (rounded to whole
/// pixels per metre: 300 DPI is 11811 px/m). Throws InputError on a DPI
/// outside 1..100000 or an image OpenCV cannot encode.
std::string encodePngWithDpi(const cv::Mat& image, int dpi);

/// The pHYs resolution of PNG bytes in pixels per metre (x), 0 when the
/// chunk is absent or its unit is not the metre (for checks and tests).
long pngPixelsPerMetre(const std::string& png);

}  // namespace cp::calib
