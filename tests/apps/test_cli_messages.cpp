// What the command line says when it is used wrongly or reports: a mistyped
// option or command is named with the nearest known one, numbers in
// messages are rounded, a failed command leaves no empty --out folder, and
// eval's progress written to a file is a line per 10 %, not a bar redrawn
// with carriage returns.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "process.hpp"

using namespace cp::test;

TEST(CliMessages, AMistypedOptionNamesTheNearestOne) {
  const std::string dir = tempDir("cli_typo_option");
  const auto r = run({"sim", "--confg", "x"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("sim: unknown option --confg: did you mean --config?"), std::string::npos) << r.output;
  const auto p = run({"plan", "--mapp", "m.yaml"}, dir + "/log2.txt");
  EXPECT_EQ(p.code, 2);
  EXPECT_NE(p.output.find("did you mean --map?"), std::string::npos) << p.output;
}

TEST(CliMessages, AMistypedCommandNamesTheNearestOne) {
  const std::string dir = tempDir("cli_typo_command");
  const auto r = run({"simm"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown command 'simm': did you mean sim?"), std::string::npos) << r.output;
  const auto c = run({"calibrate", "flor"}, dir + "/log2.txt");
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.output.find("calibrate: unknown subcommand 'flor': did you mean floor?"), std::string::npos)
      << c.output;
  const auto none = run({}, dir + "/log3.txt");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.output.find("a command is required: "), std::string::npos) << none.output;
  EXPECT_NE(none.output.find("sim-server"), std::string::npos) << none.output;
}

TEST(CliMessages, PlanPrintsItsLengthRounded) {
  const std::string dir = tempDir("cli_plan_rounded");
  const auto r = run({"plan", "--map", std::string(CP_SOURCE_DIR) + "/data/maps/room.yaml", "--start", "1", "1",
                      "--goal", "5.2", "3.9", "--out", dir + "/plan"},
                     dir + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("plan: [0-9]+\\.[0-9]{2} m path"))) << r.output;
  EXPECT_FALSE(std::regex_search(r.output, std::regex("[0-9]\\.[0-9]{6,}"))) << "no unrounded number:\n" << r.output;
}

TEST(CliMessages, AFailedCommandLeavesNoEmptyOutFolder) {
  const std::string dir = tempDir("cli_no_empty_out");
  const auto r = run({"run", "--config", dir + "/missing.yaml", "--out", dir + "/new/run"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/new")) << "the folders it made are taken back";
  // A folder that was there before is kept (empty or not).
  std::filesystem::create_directories(dir + "/old");
  const auto s = run({"sim", "--config", dir + "/missing.yaml", "--out", dir + "/old"}, dir + "/log2.txt");
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/old"));
}

TEST(CliMessages, EvalProgressIntoAFileIsALinePerTenPercent) {
  const std::string dir = tempDir("cli_eval_progress");
  const auto r = run({"eval", "--trials", "40", "--sensing", "perfect", "--controllers", "paper", "--paths", "straight",
                      "--widths", "1.8", "--objects", "small_cylinder", "--time-limit", "1", "--jobs", "1",
                      "--no-figures", "--out", dir + "/out"},
                     dir + "/log.txt");
  ASSERT_EQ(r.code == 0 || r.code == 1, true) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no carriage-return redraws in a file";
  std::smatch m;
  const std::regex line("eval: ([0-9]+)/([0-9]+) trials \\(([0-9]+) %\\)");
  int lines = 0, last_percent = -1;
  for (std::sregex_iterator it(r.output.begin(), r.output.end(), line), end; it != end; ++it) {
    ++lines;
    const int percent = std::stoi((*it)[3]);
    EXPECT_GT(percent, last_percent);
    EXPECT_EQ(percent % 10, 0);
    last_percent = percent;
  }
  EXPECT_GE(lines, 2);
  EXPECT_LE(lines, 11);
  EXPECT_EQ(last_percent, 100);
}

namespace {
/// A loopback port nothing listens on: bound by this test, then closed.
int closedLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  close(fd);
  return port;
}
}  // namespace

// With an unreachable robot and a camera that cannot be opened, the camera
// (the first cause: nothing can start without it) is reported first, before
// any warning of the robot's link.
TEST(CliMessages, TheCameraErrorComesBeforeTheRobotsLinkWarnings) {
  const std::string dir = tempDir("cli_first_cause");
  const std::string url = "http://127.0.0.1:" + std::to_string(closedLoopbackPort());
  const auto r = run({"run", "--config", scene("short_scene.yaml"), "--robot-url", url, "--camera", "7", "--headless",
                      "--out", dir + "/run"},
                     dir + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  const auto camera = r.output.find("camera device 7 cannot be opened");
  ASSERT_NE(camera, std::string::npos) << r.output;
  EXPECT_EQ(r.output.substr(0, camera).find("[warning]"), std::string::npos) << "a warning before the cause:\n"
                                                                               << r.output;
}

// Help in words: no CLI11 notation ("{false}", "FLOAT:", "TEXT", "=[]",
// "x 2"), value placeholders and ranges spelled out, and each shared option
// only on the commands it does something for.
TEST(CliMessages, HelpShowsNoParserNotationAndOnlyTheOptionsThatApply) {
  const std::string dir = tempDir("cli_help");
  for (const std::string cmd : {"sim", "run", "eval", "plan", "tags", "sim-server", "detect"}) {
    const auto r = run({cmd, "--help"}, dir + "/" + cmd + ".txt");
    EXPECT_EQ(r.code, 0) << r.output;
    for (const char* notation : {"{false}", "{true}", "FLOAT", "TEXT", "=[", " x 2", "NUMBER in ["})
      EXPECT_EQ(r.output.find(notation), std::string::npos) << cmd << " --help shows " << notation << ":\n" << r.output;
  }
  const auto run_help = run({"run", "--help"}, dir + "/run2.txt").output;
  EXPECT_NE(run_help.find("--goal NUMBER NUMBER"), std::string::npos) << run_help;
  EXPECT_NE(run_help.find("(range 0.1 .. 3600) (default 10)"), std::string::npos) << run_help;
  EXPECT_NE(run_help.find("--headless"), std::string::npos);
  const auto server_help = run({"sim-server", "--help"}, dir + "/server2.txt").output;
  EXPECT_EQ(server_help.find("--out"), std::string::npos) << server_help;
  EXPECT_EQ(server_help.find("--headless"), std::string::npos) << server_help;
  const auto tags_help = run({"tags", "--help"}, dir + "/tags2.txt").output;
  EXPECT_EQ(tags_help.find("--headless"), std::string::npos) << tags_help;
  EXPECT_NE(tags_help.find("--out"), std::string::npos) << tags_help;
}
