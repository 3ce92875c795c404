#pragma once
// A folder of outputs that several test processes read, made once: ctest
// runs every TEST as a process of its own, so a suite whose SetUpTestSuite
// makes the same expensive outputs (a sweep and its shards, say) would make
// them again in every one of its tests' processes.
//
// The folder lives in the build tree (test_out/shared/<name>), keyed by the
// test program itself (its size and modification time: the code that made
// the outputs is linked into it, so a rebuild makes them afresh) and by what
// the caller adds (`key`). A process that finds the folder with a matching
// key reads it; otherwise it makes the outputs into a fresh folder and
// renames that into place. An exclusive lock (flock) serialises the
// processes ctest runs at once, so the second waits for the first's outputs
// instead of making them again. Outputs whose making throws leave no folder
// (the next process tries again). The folder is for reading only: a test
// that changes a file copies it into its own folder first.
// (tests/apps/shared_run.hpp does the same for a run of the app.)
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace cp::test {

namespace detail {

inline std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The running test program, as one line: its path, size and modification time.
inline std::string thisProgramKey() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return exe.string() + ":" + std::to_string(fs::file_size(exe, ec)) + ":" +
         std::to_string(fs::last_write_time(exe, ec).time_since_epoch().count());
}

}  // namespace detail

/// The folder `make` filled once for every process of this test program
/// that asks for the same `name` and `key` (see above).
inline std::filesystem::path sharedDir(const std::string& name, const std::string& key,
                                       const std::function<void(const std::filesystem::path&)>& make) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(CP_BINARY_DIR) / "test_out" / "shared";
  fs::create_directories(root);
  const fs::path dir = root / name;
  const fs::path key_file = root / (name + ".key");
  const std::string full_key = detail::thisProgramKey() + " " + key;

  struct Lock {  // released however this returns
    int fd;
    ~Lock() {
      if (fd >= 0) {
        ::flock(fd, LOCK_UN);
        ::close(fd);
      }
    }
  } lock{::open((root / (name + ".lock")).c_str(), O_RDWR | O_CREAT, 0644)};
  if (lock.fd >= 0) ::flock(lock.fd, LOCK_EX);

  if (fs::is_directory(dir) && detail::fileText(key_file) == full_key) return dir;
  fs::remove_all(dir);
  fs::remove(key_file);
  const fs::path fresh = root / (name + ".fresh." + std::to_string(::getpid()));
  fs::remove_all(fresh);
  fs::create_directories(fresh);
  try {
    make(fresh);
  } catch (...) {
    fs::remove_all(fresh);
    throw;
  }
  fs::rename(fresh, dir);
  std::ofstream(key_file) << full_key;
  return dir;
}

}  // namespace cp::test
