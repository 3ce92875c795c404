#pragma once
// One run of the app whose outputs several test processes read: ctest runs
// every TEST as a process of its own, so a suite whose tests all replay the
// same recording would otherwise record it once per test (ReplayOdometry:
// ten recordings of the same simulated push, ~10 s each).
//
// The run's folder lives in the build tree, keyed by what it depends on: the
// arguments, the app binary (its size and modification time) and the content
// of every file named in the arguments. A process that finds the folder with
// a matching key reads it; otherwise it runs the app into a fresh folder and
// renames it into place. An exclusive lock (flock) serialises the processes
// that ctest runs at once, so the second waits for the first's run instead
// of running it again. A run that fails leaves no folder, and the next
// process runs it again.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "process.hpp"

namespace cp::test {

struct SharedRun {
  std::string dir;  ///< the run's --out folder (empty when the run failed)
  RunResult result;  ///< the run's own result when this process ran it; code 0 and the log when reused
};

/// What the outputs of `corridor_push args` depend on, as one line.
inline std::string sharedRunKey(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::string key;
  std::error_code ec;
  key += std::to_string(fs::file_size(CP_APP, ec)) + ":";
  key += std::to_string(fs::last_write_time(CP_APP, ec).time_since_epoch().count());
  for (const std::string& a : args) {
    key += " " + a;
    if (fs::is_regular_file(a, ec)) key += "#" + std::to_string(std::hash<std::string>{}(readFile(a)));
  }
  return key;
}

/// `corridor_push args --out <dir>` run once for every process that asks for
/// the same `name` and `args` (see above).
inline SharedRun sharedRun(const std::string& name, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const std::string root = std::string(CP_BINARY_DIR) + "/test_out/shared";
  fs::create_directories(root);
  const std::string dir = root + "/" + name;
  const std::string key_file = dir + ".key";
  const std::string key = sharedRunKey(args);

  const int lock = ::open((root + "/" + name + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  if (lock >= 0) ::flock(lock, LOCK_EX);
  SharedRun out;
  if (fs::is_directory(dir) && readFile(key_file) == key) {
    out.dir = dir;
    out.result.code = 0;
    out.result.output = readFile(dir + ".log");
  } else {
    fs::remove_all(dir);
    fs::remove(key_file);
    const std::string fresh = dir + ".fresh." + std::to_string(::getpid());
    fs::remove_all(fresh);
    std::vector<std::string> full = args;
    full.insert(full.end(), {"--out", fresh});
    out.result = run(full, dir + ".log");
    if (out.result.code == 0) {
      fs::rename(fresh, dir);
      std::ofstream(key_file) << key;
      out.dir = dir;
    } else {
      fs::remove_all(fresh);
    }
  }
  if (lock >= 0) {
    ::flock(lock, LOCK_UN);
    ::close(lock);
  }
  return out;
}

}  // namespace cp::test
