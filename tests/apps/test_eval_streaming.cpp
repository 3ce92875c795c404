// eval streams its sweep: a huge --trials costs no more memory than a small
// one, and trials.csv grows while the trials run (every finished trial is a
// flushed row), instead of 100 million TrialSpecs and results held in memory
// (4.9 GB after 10 s) before anything is written.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "process.hpp"

namespace {

using cp::test::spawn;
using cp::test::tempDir;

/// kB of the process's peak resident set (VmHWM); -1 once it is gone.
long peakRssKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

/// Data rows of a CSV file (its lines but the header); 0 while it does not exist.
long dataRows(const std::string& file) {
  std::ifstream in(file);
  long lines = 0;
  std::string line;
  while (std::getline(in, line)) ++lines;
  return lines > 0 ? lines - 1 : 0;
}

}  // namespace

TEST(EvalStreaming, AHugeTrialCountRunsInBoundedMemoryAndWritesTrialsAsTheyFinish) {
  const std::string dir = tempDir("eval_streaming");
  const std::string csv = dir + "/out/trials.csv";
  // The cheapest trial there is: perfect sensing, one cell, one simulated
  // second per trial (~1.5 ms of CPU each), one job.
  const pid_t pid = spawn({"eval", "--trials", "100000000", "--sensing", "perfect", "--controllers", "paper", "--paths",
                           "straight", "--widths", "1.8", "--objects", "small_cylinder", "--time-limit", "1", "--jobs",
                           "1", "--no-figures", "--out", dir + "/out"},
                          dir + "/log.txt");
  const long kLimitKb = 200 * 1024;
  long peak_kb = 0, first_rows = 0, rows = 0;
  bool alive = true;
  // At least 3 s (the old eval passed 200 MB within the first second) and 50
  // rows, at most 60 s on a loaded machine; stop at once past the limit.
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    const long kb = peakRssKb(pid);
    if (kb < 0) {
      alive = false;
      break;
    }
    peak_kb = std::max(peak_kb, kb);
    if (peak_kb > kLimitKb) break;
    rows = dataRows(csv);
    if (first_rows == 0) first_rows = rows;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if ((elapsed > 3.0 && rows >= 50 && rows > first_rows) || elapsed > 60.0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(alive) << cp::test::readFile(dir + "/log.txt");
  EXPECT_LT(peak_kb, kLimitKb) << "peak RSS " << peak_kb << " kB";
  EXPECT_GE(rows, 50) << "trials.csv rows while running";
  EXPECT_GT(rows, first_rows) << "trials.csv did not grow while eval ran";
  // Every row a whole trial of the cell asked for.
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.rfind("controller,path,width,object,trial,seed", 0), 0u) << header;
  EXPECT_EQ(row.rfind("paper,straight,1.80,small_cylinder,0,", 0), 0u) << row;
}
