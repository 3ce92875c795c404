// writeFileAtomically (core/atomic_file.hpp) and the core file written with
// it: the content arrives whole or not at all, the old file survives a
// failed write, no temporary is left behind, and every failure is an
// InputError naming the file. A full disk is a file size limit
// (RLIMIT_FSIZE with SIGXFSZ ignored: a write past it fails with EFBIG, as
// on a full disk), set only around the one write.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/atomic_file.hpp"
#include "core/camera_info.hpp"
#include "core/errors.hpp"
#include "error_message.hpp"
#include "fresh_dir.hpp"

using namespace cp;
using cp::test::freshDir;
using cp::test::messageOf;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Files this process writes are capped at `bytes` while it lives.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    ok_ = setrlimit(RLIMIT_FSIZE, &lim) == 0;
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  bool ok() const { return ok_; }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = SIG_DFL;
  bool ok_ = false;
};

}  // namespace

TEST(AtomicFile, WritesEveryByteAndLeavesNoTemporary) {
  const fs::path f = freshDir("atomic_bytes") / "out.bin";
  const std::string content("a\0b\nc\r\n\xff", 8);
  writeFileAtomically(f, content);
  EXPECT_EQ(readAll(f), content);
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(AtomicFile, ReplacesALongerFileWhole) {
  const fs::path f = freshDir("atomic_replace") / "out.txt";
  writeFileAtomically(f, std::string(5000, 'x'));
  writeFileAtomically(f, "short\n");
  EXPECT_EQ(readAll(f), "short\n");
}

TEST(AtomicFile, AMissingFolderIsAnInputErrorNamingTheFile) {
  const fs::path f = freshDir("atomic_missing") / "no_such_dir" / "out.yaml";
  const std::string what = messageOf([&] { writeFileAtomically(f, "x"); });
  EXPECT_EQ(what, f.string() + ": cannot write");
}

TEST(AtomicFile, AFailedReplaceKeepsTheTargetAndRemovesTheTemporary) {
  // The target is a folder with a file in it: the rename over it fails.
  const fs::path f = freshDir("atomic_rename") / "out.yaml";
  fs::create_directories(f / "inside");
  const std::string what = messageOf([&] { writeFileAtomically(f, "x"); });
  EXPECT_EQ(what.rfind(f.string() + ": cannot replace: ", 0), 0u) << what;
  EXPECT_GT(what.size(), (f.string() + ": cannot replace: ").size()) << "no reason given";
  EXPECT_TRUE(fs::is_directory(f / "inside"));
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(AtomicFile, AFullDiskKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path f = freshDir("atomic_full") / "out.txt";
  writeFileAtomically(f, "old\n");
  std::string what;
  {
    FileSizeLimit limit(100);
    ASSERT_TRUE(limit.ok());
    // Small enough to stay in the stream's buffer (libstdc++ writes 1 kB and
    // more directly): the failure shows only when it is flushed.
    what = messageOf([&] { writeFileAtomically(f, std::string(600, 'n')); });
  }
  EXPECT_EQ(what, f.string() + ": write failed (disk full?)");
  EXPECT_EQ(readAll(f), "old\n");
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST(CameraInfoFile, AFullDiskKeepsTheOldCalibrationWhole) {
  const fs::path f = freshDir("atomic_camera") / "camera.yaml";
  const CameraIntrinsics old_cam = CameraIntrinsics::fromFov(640, 480, 1.0);
  saveCameraIntrinsics(old_cam, f);
  const std::string before = readAll(f);
  ASSERT_GT(before.size(), 200u);
  CameraIntrinsics new_cam = CameraIntrinsics::fromFov(1280, 720, 1.2);
  new_cam.D = {-0.1, 0.02, 0.001, -0.002, 0.0};
  std::string what;
  {
    FileSizeLimit limit(100);
    ASSERT_TRUE(limit.ok());
    what = messageOf([&] { saveCameraIntrinsics(new_cam, f); });
  }
  EXPECT_EQ(what, f.string() + ": write failed (disk full?)");
  EXPECT_EQ(readAll(f), before);
  EXPECT_EQ(loadCameraIntrinsics(f).width, 640);
}

TEST(CameraInfoFile, AnUnreplaceableTargetIsAnInputErrorNamingTheFile) {
  const fs::path f = freshDir("atomic_camera_dir") / "camera.yaml";
  fs::create_directories(f / "inside");
  const std::string what = messageOf([&] { saveCameraIntrinsics(CameraIntrinsics::fromFov(640, 480, 1.0), f); });
  EXPECT_EQ(what.rfind(f.string() + ": cannot replace", 0), 0u) << what;
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}
