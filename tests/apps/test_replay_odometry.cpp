// `replay` and the recorded odometry. A short simulated push is recorded
// once (shared by the suite's processes, shared_run.hpp); each test writes
// its own odometry.csv from the recorded one and
// replays the recording with it (--odometry). A malformed file (unsorted,
// a stamp twice, NaN or inf, a cell that is not a number, too few columns,
// no header, the header alone, empty) is refused before any frame, exit 2,
// the message naming the file and the line. A well-formed file whose
// odometry is impossible (a lasting 10 m jump, frozen while the robot
// drives, seq counting down) ends the replay as it would a live push: exit 3
// naming the rule and the values. The recording as it was replays cleanly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"
#include "shared_run.hpp"

using namespace cp::test;

namespace {

class ReplayOdometry : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Each test of the suite is a process of its own, and ctest runs two at
    // once: each writes its files into a folder of its own, and all replay
    // the one recording (shared_run.hpp).
    dir_ = tempDir("replay_odometry_" + std::to_string(::getpid()));
    const SharedRun sim = sharedRun(
        "replay_odometry_sim", {"sim", "--config", scene("short_scene.yaml"), "--record", "--headless", "--no-video"});
    ASSERT_EQ(sim.result.code, 0) << sim.result.output;
    recording_ = sim.dir;
    std::istringstream in(readFile(recording_ + "/odometry.csv"));
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }

  /// Writes `lines` as <name>.csv and replays the recording with it.
  RunResult replayWith(const std::string& name, const std::vector<std::string>& lines) {
    const std::string file = dir_ + "/" + name + ".csv";
    std::ofstream out(file);
    for (const std::string& l : lines) out << l << "\n";
    out.close();
    return run({"replay", "--config", scene("short_scene.yaml"), "--video", recording_ + "/camera.mkv", "--odometry",
                file, "--no-video", "--out", dir_ + "/" + name},
               dir_ + "/" + name + ".log");
  }
  std::string file(const std::string& name) const { return dir_ + "/" + name + ".csv"; }

  /// The recorded rows from the middle of the push on, changed by `edit`
  /// (cells: t, x, y, phi, vx, vy, omega, seq).
  std::vector<std::string> editedFromMiddle(const std::function<void(std::vector<double>&, std::size_t)>& edit) const {
    std::vector<std::string> out = lines_;
    const std::size_t from = out.size() / 2;
    for (std::size_t i = from; i < out.size(); ++i) {
      std::vector<double> v;
      for (const std::string& c : csvCells(out[i])) v.push_back(std::stod(c));
      edit(v, i - from);
      char line[320];
      std::snprintf(line, sizeof line, "%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.0f", v[0], v[1], v[2], v[3], v[4], v[5],
                    v[6], v[7]);
      out[i] = line;
    }
    return out;
  }

  static std::string dir_;
  static std::string recording_;  ///< the simulated push's recording, shared by the suite's processes
  static std::vector<std::string> lines_;  ///< the recorded odometry.csv, header first
};

std::string ReplayOdometry::dir_;
std::string ReplayOdometry::recording_;
std::vector<std::string> ReplayOdometry::lines_;

void expectRefused(const RunResult& r, const std::string& where, const std::string& why) {
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.output;
  EXPECT_NE(r.output.find(why), std::string::npos) << "expected '" << why << "' in:\n" << r.output;
}

}  // namespace

TEST_F(ReplayOdometry, TheRecordedOdometryReplaysCleanly) {
  ASSERT_GT(lines_.size(), 50u);
  const auto r = replayWith("as_recorded", lines_);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("odometry jumped"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("odometry frozen"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("seq went backwards"), std::string::npos) << r.output;
}

TEST_F(ReplayOdometry, AnUnsortedFileIsRefusedNamingTheLine) {
  std::vector<std::string> l = lines_;
  std::swap(l[10], l[11]);  // lines 11 and 12 of the file (1: the header)
  expectRefused(replayWith("unsorted", l), file("unsorted") + ":12:", "is before line 11's");
}

TEST_F(ReplayOdometry, ADuplicatedStampIsRefusedNamingTheLine) {
  std::vector<std::string> l = lines_;
  l.insert(l.begin() + 21, l[20]);  // line 21 twice: lines 21 and 22
  expectRefused(replayWith("duplicated", l), file("duplicated") + ":22:", "repeats line 21's");
}

TEST_F(ReplayOdometry, NanAndInfRowsAreRefusedNamingTheLineAndColumn) {
  std::vector<std::string> l = lines_;
  std::vector<std::string> c = csvCells(l[30]);
  c[2] = "nan";
  std::string row = c[0];
  for (std::size_t i = 1; i < c.size(); ++i) row += "," + c[i];
  l[30] = row;
  expectRefused(replayWith("nan_row", l), file("nan_row") + ":31:", "y: not a finite number: 'nan'");

  l = lines_;
  c = csvCells(l[5]);
  l[5] = "inf" + l[5].substr(c[0].size());
  expectRefused(replayWith("inf_row", l), file("inf_row") + ":6:", "t: not a finite number: 'inf'");
}

TEST_F(ReplayOdometry, UnparsableRowsAreRefusedNamingTheLine) {
  std::vector<std::string> l = lines_;
  const std::vector<std::string> c = csvCells(l[40]);
  l[40] = c[0] + "," + c[1] + "m" + l[40].substr(c[0].size() + 1 + c[1].size());  // "1.234m": a unit, not a number
  expectRefused(replayWith("junk_cell", l), file("junk_cell") + ":41:", "x: not a finite number");

  l = lines_;
  l[7] = "this is not odometry";
  expectRefused(replayWith("text_row", l), file("text_row") + ":8:", "not a finite number");

  l = lines_;
  l[9] = l[9].substr(0, l[9].rfind(','));  // seq missing
  expectRefused(replayWith("seven_columns", l), file("seven_columns") + ":10:", "expected 8 columns");
}

TEST_F(ReplayOdometry, AFileWithoutSamplesOrHeaderIsRefused) {
  expectRefused(replayWith("header_only", {lines_[0]}), file("header_only"), "no sample after the header");
  expectRefused(replayWith("empty", {}), file("empty"), "empty (expected the header");
  std::vector<std::string> l(lines_.begin() + 1, lines_.end());  // the samples without the header
  expectRefused(replayWith("no_header", l), file("no_header") + ":1:", "expected the header");
}

TEST_F(ReplayOdometry, ALiveRecordingOfARobotWithoutOdometryReplaysWithoutIt) {
  // What `run` records with robot.driver: none: camera-paced, odometry.csv
  // the header alone. Its own file, not given by --odometry: replayed
  // without odometry, with a warning.
  namespace fs = std::filesystem;
  const std::string rec = dir_ + "/no_odometry_recording";
  fs::create_directories(rec);
  for (const char* f : {"camera.mkv", "camera.mkv.timestamps"})
    fs::copy_file(recording_ + "/" + f, rec + "/" + f, fs::copy_options::overwrite_existing);
  std::string yaml = readFile(recording_ + "/recording.yaml");
  const std::size_t clock = yaml.find("clock: odometry");
  ASSERT_NE(clock, std::string::npos) << yaml;
  yaml.replace(clock, 15, "clock: camera");
  std::ofstream(rec + "/recording.yaml") << yaml;
  std::ofstream(rec + "/odometry.csv") << lines_[0] << "\n";
  const auto r = run({"replay", "--config", scene("short_scene.yaml"), "--video", rec, "--background",
                      recording_ + "/background.png", "--no-video", "--out", dir_ + "/no_odometry"},
                     dir_ + "/no_odometry.log");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("holds no sample (the recorded robot sent no odometry)"), std::string::npos) << r.output;
}

TEST_F(ReplayOdometry, ALastingJumpInTheRecordingEndsTheReplayWithExit3) {
  const auto r = replayWith("jump", editedFromMiddle([](std::vector<double>& v, std::size_t) { v[1] += 10.0; }));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("odometry jumped 10."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(file("jump")), std::string::npos) << r.output;
}

TEST_F(ReplayOdometry, OdometryFrozenWhileDrivenEndsTheReplayWithExit3) {
  std::vector<double> first;
  const auto r = replayWith("frozen", editedFromMiddle([&](std::vector<double>& v, std::size_t k) {
                              if (k == 0) first = v;
                              const double t = v[0];
                              v = first;
                              v[0] = t;  // later stamps, the same sample
                            }));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("odometry frozen at"), std::string::npos) << r.output;
}

TEST_F(ReplayOdometry, ASeqRunningBackwardsEndsTheReplayWithExit3) {
  double base = 0.0;
  const auto r = replayWith("backwards", editedFromMiddle([&](std::vector<double>& v, std::size_t k) {
                              if (k == 0) base = v[7];
                              v[7] = std::max(0.0, base - 1.0 - static_cast<double>(k));
                            }));
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("odometry seq went backwards"), std::string::npos) << r.output;
}
