#include "calib/atomic_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "core/errors.hpp"

namespace cp::calib {

void writeFileAtomically(const std::filesystem::path& file, const std::vector<unsigned char>& bytes) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file.string() + ": cannot write");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(file.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string() + ": cannot replace: " + ec.message());
  }
}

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
  writeFileAtomically(file, bytes);
}

}  // namespace cp::calib
