#include "calib/atomic_image.hpp"

#include <opencv2/imgcodecs.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace cp::calib {

void writeImageAtomically(const std::filesystem::path& file, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  const std::string ext = file.extension().string();
  bool ok = false;
  try {
    ok = !image.empty() && cv::imencode(ext.empty() ? ".png" : ext, image, bytes);
  } catch (const cv::Exception& e) {
    throw InputError(file.string() + ": cannot encode image (" + e.what() + ")");
  }
  if (!ok) throw InputError(file.string() + ": cannot encode image as '" + ext + "'");
  writeFileAtomically(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace cp::calib
