// The lab guide's stand-in rehearsal (docs/lab_guide.md, section 0) works as
// written: every `sh` block between its markers is run in order, from a
// folder holding the repository's data/, against the sim-server its first
// block starts (here on a free loopback port, whose URL replaces the
// guide's http://127.0.0.1:8080). Blocks marked `sh hardware` or
// `sh interactive` are skipped, each named in the output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "process.hpp"

using namespace cp::test;

namespace {

struct Block {
  std::string info;                   ///< the fence's info string: "sh", "sh hardware", ...
  std::vector<std::string> commands;  ///< one shell command each (continuations joined)
};

/// The fenced blocks between the rehearsal's two markers.
std::vector<Block> rehearsalBlocks(const std::string& guide) {
  const auto begin = guide.find("<!-- stand-in rehearsal:");
  const auto end = guide.find("<!-- end of the stand-in rehearsal -->");
  if (begin == std::string::npos || end == std::string::npos || end < begin) return {};
  std::stringstream in(guide.substr(begin, end - begin));
  std::vector<Block> blocks;
  std::string line;
  bool inside = false;
  std::string pending;
  while (std::getline(in, line)) {
    if (!inside && line.rfind("```", 0) == 0) {
      inside = true;
      blocks.push_back({line.substr(3), {}});
      continue;
    }
    if (inside && line.rfind("```", 0) == 0) {
      inside = false;
      continue;
    }
    if (!inside) continue;
    if (!line.empty() && line.back() == '\\') {
      pending += line.substr(0, line.size() - 1) + " ";
      continue;
    }
    pending += line;
    if (pending.find_first_not_of(" \t") != std::string::npos) blocks.back().commands.push_back(pending);
    pending.clear();
  }
  return blocks;
}

/// "corridor_push ..." with the executable's path and the server's URL.
std::string asRun(std::string command, const std::string& url) {
  static const std::regex app("^\\s*corridor_push ");
  command = std::regex_replace(command, app, std::string(CP_APP) + " ");
  return std::regex_replace(command, std::regex("http://127\\.0\\.0\\.1:8080"), url);
}

std::string firstWordAfterApp(const std::string& command) {
  std::smatch m;
  return std::regex_search(command, m, std::regex("corridor_push (\\S+)")) ? m[1].str() : "";
}

}  // namespace

TEST(LabGuide, TheStandInRehearsalExtractsEveryStep) {
  const auto blocks = rehearsalBlocks(readFile(std::string(CP_SOURCE_DIR) + "/docs/lab_guide.md"));
  ASSERT_GE(blocks.size(), 6u) << "the markers of the stand-in rehearsal are missing from docs/lab_guide.md";
  ASSERT_FALSE(blocks[0].commands.empty());
  EXPECT_EQ(firstWordAfterApp(blocks[0].commands[0]), "sim-server") << "the first block starts the stand-in";
  std::vector<std::string> steps;
  for (const auto& b : blocks)
    for (const auto& c : b.commands) steps.push_back(firstWordAfterApp(c));
  for (const char* want : {"tags", "calibrate", "robot", "detect", "plan", "run", "replay"})
    EXPECT_NE(std::find(steps.begin(), steps.end(), want), steps.end()) << "no `" << want << "` step";
}

TEST(LabGuide, TheStandInRehearsalRunsAsWritten) {
  const auto blocks = rehearsalBlocks(readFile(std::string(CP_SOURCE_DIR) + "/docs/lab_guide.md"));
  ASSERT_GE(blocks.size(), 6u);
  const std::string dir = tempDir("lab_guide");
  std::filesystem::create_directory_symlink(std::string(CP_SOURCE_DIR) + "/data", dir + "/data");

  // The first block: sim-server, as written but on a free port, in the background.
  const std::string server_cmd = blocks[0].commands.at(0);
  ASSERT_EQ(firstWordAfterApp(server_cmd), "sim-server");
  const std::string server_log = dir + "/server.log";
  const pid_t server = fork();
  if (server == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    const std::string cmd = "exec " + asRun(server_cmd, "") + " --port 0 > server.log 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  struct Reaper {  // the server never outlives the test, whatever fails
    pid_t pid;
    ~Reaper() {
      kill(pid, SIGINT);
      waitFor(pid);
    }
  } reaper{server};
  std::string url;
  const std::regex re("sim-server: (http://127\\.0\\.0\\.1:[0-9]+)");
  for (int i = 0; i < 300 && url.empty(); ++i) {
    std::smatch m;
    const std::string text = readFile(server_log);
    if (std::regex_search(text, m, re)) url = m[1];
    else std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(url.empty()) << readFile(server_log);
  // It prints every URL it serves: the robot, the camera's stream and still, the list.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string served = readFile(server_log);
  for (const std::string& want : {url + "/overhead.mjpg", url + "/overhead.jpg", url + "/sim/cameras"})
    EXPECT_NE(served.find(want), std::string::npos) << "sim-server does not print " << want << ":\n" << served;

  int step = 0;
  for (std::size_t b = 1; b < blocks.size(); ++b) {
    const Block& block = blocks[b];
    for (const auto& command : block.commands) {
      if (block.info != "sh") {
        std::printf("[skipped] %s (marked `%s`: needs %s)\n", command.c_str(), block.info.c_str(),
                    block.info == "sh hardware" ? "hardware" : "an operator at the console");
        continue;
      }
      ASSERT_EQ(command.find('\''), std::string::npos) << "quoted for sh -c: " << command;
      // Bounded: the push runs at the robot's pace (~45 s of wall time on
      // an idle machine), everything else takes seconds.
      const std::string log = dir + "/step" + std::to_string(++step) + ".log";
      const std::string cmd = "cd '" + dir + "' && env -u DISPLAY timeout -k 10 400 sh -c '" + asRun(command, url) +
                              "' > '" + log + "' 2>&1";
      const int status = std::system(cmd.c_str());
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      std::printf("[ran] exit %d: %s\n", code, command.c_str());
      EXPECT_EQ(code, 0) << command << "\n" << readFile(log);
    }
  }
  // What the steps were for: the floor calibrated, the box delivered, the replay done.
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/calib/floor.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/plan/plan.png"));
  const auto summary = readJson(dir + "/out/run/summary.json");
  EXPECT_TRUE(summary["delivered"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/replay/summary.json"));
  // The guide's `run` is the operator's path on the embedded scene over REST
  // (sim-server with the scene's defaults, the camera the server lists): it
  // leaves the robot stopped. (This push was also run, with --camera given,
  // as a test of its own; that one took 46 s of both ctest slots.)
  const auto status = run({"robot", "status", "--url", url, "--json"}, dir + "/status.log");
  ASSERT_EQ(status.code, 0) << status.output;
  const auto odo = nlohmann::json::parse(status.output.substr(status.output.find('{')))["odometry"];
  std::printf("[measured] the guide's run on the embedded scene: delivered %d, push %.1f s, %ld ticks, final error "
              "%.3f m, detect p50 %.1f ms p99 %.1f ms; robot velocity after %.4f %.4f %.4f\n",
              summary["delivered"].get<bool>(), summary["time_s"].get<double>(), summary["ticks"].get<long>(),
              summary["final_error_m"].get<double>(), summary["timing_median"]["detect_ms"].get<double>(),
              summary["timing_p99"]["detect_ms"].get<double>(), odo[3].get<double>(), odo[4].get<double>(),
              odo[5].get<double>());
  EXPECT_LT(std::abs(odo[3].get<double>()) + std::abs(odo[4].get<double>()), 0.01);
  EXPECT_LT(std::abs(odo[5].get<double>()), 0.02);
}

// A sim-server started without a camera lists none: `run` with the scene's
// `sim` camera says so at once (exit 2, naming the key and the list's URL)
// instead of waiting on a stream that never comes.
TEST(LabGuide, RunAgainstASimServerWithoutACameraNamesTheMissingCamera) {
  const std::string dir = tempDir("lab_guide_no_camera");
  std::string url;
  const pid_t server = startServer(dir, url, {"--no-camera"}, std::string(CP_SOURCE_DIR) + "/data/scene.yaml");
  ASSERT_GT(server, 0) << readFile(dir + "/server.log");
  const auto r = run({"run", "--config", std::string(CP_SOURCE_DIR) + "/data/scene.yaml", "--robot-url", url,
                      "--headless", "--out", dir + "/run"},
                     dir + "/run.log");
  kill(server, SIGINT);
  waitFor(server);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("camera.source"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(url + "/sim/cameras"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("serves no overhead camera"), std::string::npos) << r.output;
}
