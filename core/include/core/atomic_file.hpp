#pragma once
// Writing an output file so that a reader never sees it half-written (a
// calibration, a push's summary.json): the bytes go to a temporary file
// beside the target, `file`.tmp, which is then renamed over it; a failed
// write leaves the old file as it was and no temporary behind.
#include <filesystem>
#include <string_view>

namespace cp {

/// Writes `content` to `file` through `file`.tmp + rename. Throws
/// InputError naming the file: "<file>: cannot write" (the temporary cannot
/// be created), "<file>: write failed (disk full?)", "<file>: cannot
/// replace: <reason>" (the rename failed).
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

}  // namespace cp
