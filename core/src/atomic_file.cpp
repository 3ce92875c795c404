#include "core/atomic_file.hpp"

#include <fstream>
#include <string>
#include <system_error>

#include "core/errors.hpp"

namespace cp {

void writeFileAtomically(const std::filesystem::path& file, std::string_view content) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  std::error_code ignored;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file.string() + ": cannot write");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();  // flushes: a full disk shows here at the latest
    if (!out) {
      std::filesystem::remove(tmp, ignored);
      throw InputError(file.string() + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw InputError(file.string() + ": cannot replace: " + ec.message());
  }
}

}  // namespace cp
