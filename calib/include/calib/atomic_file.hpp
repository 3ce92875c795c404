#pragma once
// Writing output files so that a reader never sees one half-written: the
// bytes go to a temporary file beside the target, which is then renamed.
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cp::calib {

/// Writes `bytes` to `file` through `file`.tmp + rename. Throws InputError
/// naming the file when it cannot write.
void writeFileAtomically(const std::filesystem::path& file, const std::vector<unsigned char>& bytes);

/// Encodes `image` by the extension of `file` (.png, .jpg) and writes it
/// atomically. Throws InputError naming the file.
void writeImageAtomically(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace cp::calib
