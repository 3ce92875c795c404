#pragma once
// Writing an image so that a reader never sees it half-written: encoded in
// memory, then written by core's writeFileAtomically (a temporary file
// beside the target, renamed over it).
#include <opencv2/core.hpp>

#include <filesystem>

namespace cp::calib {

/// Encodes `image` by the extension of `file` (.png, .jpg; none: PNG) and
/// writes it atomically. Throws InputError naming the file.
void writeImageAtomically(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace cp::calib
