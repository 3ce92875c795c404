// A sweep on Slurm, end to end: the test starts a single-node cluster of its
// own (munged with a key it makes, slurmctld and slurmd on 127.0.0.1 with a
// slurm.conf it writes, every state file in a temporary folder), submits a
// small sweep as an array of 4 shards through scripts/eval_slurm.sh, waits
// for the merge job and compares trials.csv and summary.md with the sweep run
// at once; then marks a shard killed and runs the script again: only that
// shard runs, the merge gives the same files. The daemons are children of
// the test and stopped by it; every wait is bounded.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fresh_dir.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A free TCP port on 127.0.0.1 (bound, read, released).
int freePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

/// Runs `command` in a shell with a time bound (coreutils timeout); its exit code, its output in `output`.
int shell(const std::string& command, std::string* output = nullptr, int seconds = 60) {
  const std::string file = (fs::temp_directory_path() / ("cp_slurm_sh_" + std::to_string(getpid()))).string();
  const int status =
      std::system(("timeout -k 5 " + std::to_string(seconds) + " bash -c '" + command + "' > " + file + " 2>&1").c_str());
  if (output) *output = slurp(file);
  fs::remove(file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

bool onPath(const std::string& tool) { return shell("command -v " + tool) == 0; }

/// munged, slurmctld and slurmd in the foreground as children of the test.
class SingleNodeSlurm {
 public:
  explicit SingleNodeSlurm(const fs::path& dir) : dir_(dir) {}
  ~SingleNodeSlurm() { stop(); }

  /// Empty when the cluster answers with its node idle, else what went wrong.
  std::string start() {
    fs::create_directories(dir_ / "munge");
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    chmod(dir_.c_str(), 0755);
    chmod((dir_ / "munge").c_str(), 0755);
    {
      // munged refuses a key others may read.
      std::mt19937_64 rng(std::random_device{}());
      std::ofstream key(dir_ / "munge.key", std::ios::binary);
      for (int i = 0; i < 128; ++i) {
        const std::uint64_t v = rng();
        key.write(reinterpret_cast<const char*>(&v), sizeof v);
      }
    }
    chmod((dir_ / "munge.key").c_str(), 0400);
    const std::string socket = (dir_ / "munge" / "munge.socket").string();
    spawn({"/usr/sbin/munged", "-F", "-f", "--key-file=" + (dir_ / "munge.key").string(), "--socket=" + socket,
           "--pid-file=" + (dir_ / "munged.pid").string(), "--log-file=" + (dir_ / "munged.log").string(),
           "--seed-file=" + (dir_ / "munged.seed").string()},
          "munged.out");
    if (!waitUntil([&] { return fs::exists(socket); }, 20)) return "munged did not start: " + slurp(dir_ / "munged.log");

    const fs::path conf = dir_ / "slurm.conf";
    std::ofstream c(conf);
    c << "ClusterName=cptest\n"
      << "SlurmctldHost=localhost\n"
      << "SlurmctldPort=" << freePort() << "\n"
      << "SlurmdPort=" << freePort() << "\n"
      << "AuthType=auth/munge\nCredType=cred/munge\n"
      << "AuthInfo=socket=" << socket << "\n"
      << "SlurmUser=root\nSlurmdUser=root\n"
      << "StateSaveLocation=" << (dir_ / "state").string() << "\n"
      << "SlurmdSpoolDir=" << (dir_ / "spool").string() << "\n"
      << "SlurmctldPidFile=" << (dir_ / "slurmctld.pid").string() << "\n"
      << "SlurmdPidFile=" << (dir_ / "slurmd.pid").string() << "\n"
      << "SlurmctldLogFile=" << (dir_ / "slurmctld.log").string() << "\n"
      << "SlurmdLogFile=" << (dir_ / "slurmd.log").string() << "\n"
      // No cgroups: processes tracked by their parent ids, tasks not bound.
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
      << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
      << "JobCompType=jobcomp/none\nMpiDefault=none\n"
      << "SchedulerType=sched/backfill\nSelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
      << "ReturnToService=2\n"
      << "NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
      << "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    c.close();
    setenv("SLURM_CONF", conf.c_str(), 1);
    spawn({"/usr/sbin/slurmctld", "-D", "-i", "-f", conf.string()}, "slurmctld.out");
    spawn({"/usr/sbin/slurmd", "-D", "-N", "localhost", "-f", conf.string()}, "slurmd.out");
    std::string state;
    if (!waitUntil(
            [&] {
              shell("sinfo -h -n localhost -o %T", &state, 10);
              return state.rfind("idle", 0) == 0;
            },
            60))
      return "the node did not come up (sinfo: '" + state + "'); slurmctld.log:\n" + slurp(dir_ / "slurmctld.log") +
             "\nslurmd.log:\n" + slurp(dir_ / "slurmd.log");
    return "";
  }

  void stop() {
    if (pids_.empty()) return;
    shell("scancel --quiet --user=root", nullptr, 10);
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) kill(*it, SIGTERM);
    for (pid_t pid : pids_) {
      int status = 0;
      bool gone = false;
      for (int i = 0; i < 100 && !gone; ++i) {  // 10 s each, then SIGKILL
        gone = waitpid(pid, &status, WNOHANG) == pid;
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (!gone) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
      }
    }
    pids_.clear();
    unsetenv("SLURM_CONF");
  }

 private:
  template <typename F>
  static bool waitUntil(F ready, int seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (ready()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return ready();
  }

  void spawn(std::vector<std::string> args, const std::string& log) {
    const pid_t pid = fork();
    if (pid == 0) {
      const std::string file = (dir_ / log).string();
      if (!freopen(file.c_str(), "w", stdout) || !freopen(file.c_str(), "a", stderr)) _exit(127);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }

  fs::path dir_;
  std::vector<pid_t> pids_;
};

/// The sweep: cheap (noisy sensing, one short path, 8 trials of ~0.1 CPU-s).
const std::string kSweep =
    "--sensing noisy --controllers ours,paper --paths straight --widths 1.8 --objects small_cylinder,large_box "
    "--trials 2 --seed 5 --time-limit 60";

}  // namespace

TEST(Slurm, ShardsOnAJobArrayMergeIntoTheWholeSweepAndResume) {
  for (const std::string tool : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo", "squeue", "scancel"})
    if (!onPath(tool) && !fs::exists("/usr/sbin/" + tool))
      GTEST_SKIP() << tool << " is not installed (scripts/setup.sh installs slurm-wlm and munge)";
  if (geteuid() != 0) GTEST_SKIP() << "slurmd starts jobs as their user and must run as root (CI does)";

  const fs::path root = cp::test::freshDir("slurm");
  SingleNodeSlurm cluster(root / "cluster");
  const std::string error = cluster.start();
  ASSERT_EQ(error, "");

  const std::string app = CP_APP;
  const std::string script = std::string(CP_SOURCE_DIR) + "/scripts/eval_slurm.sh";
  const fs::path whole = root / "whole", sweep = root / "sweep";
  std::string out;
  ASSERT_EQ(shell(app + " eval " + kSweep + " --jobs 2 --out " + whole.string(), &out, 120), 0) << out;
  const std::string run = script + " --out " + sweep.string() + " --shards 4 --app " + app + " --wait -- " + kSweep;
  ASSERT_EQ(shell(run, &out, 150), 0) << out;
  EXPECT_NE(out.find("4 to run"), std::string::npos) << out;
  for (int k = 1; k <= 4; ++k)
    EXPECT_NE(slurp(sweep / ("shard-" + std::to_string(k) + "-of-4") / "sweep.yaml").find("complete: true"),
              std::string::npos)
        << "shard " << k;
  EXPECT_EQ(slurp(sweep / "merged" / "trials.csv"), slurp(whole / "trials.csv"));
  EXPECT_EQ(slurp(sweep / "merged" / "summary.md"), slurp(whole / "summary.md"));
  const std::string rows = slurp(whole / "trials.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 9);  // the header and 8 trials

  // Shard 3 killed mid-run: its record says incomplete and a row is gone.
  const fs::path third = sweep / "shard-3-of-4";
  std::string record = slurp(third / "sweep.yaml");
  record.replace(record.find("complete: true"), 14, "complete: false");
  std::ofstream(third / "sweep.yaml") << record;
  fs::remove(third / "trials.csv");
  fs::remove_all(sweep / "merged");
  const auto first_mtime = fs::last_write_time(sweep / "shard-1-of-4" / "trials.csv");
  ASSERT_EQ(shell(run, &out, 150), 0) << out;
  EXPECT_NE(out.find("3 complete, 1 to run"), std::string::npos) << out;
  EXPECT_NE(out.find("shards 3: job array"), std::string::npos) << out;
  EXPECT_EQ(fs::last_write_time(sweep / "shard-1-of-4" / "trials.csv"), first_mtime);  // not run again
  EXPECT_EQ(slurp(sweep / "merged" / "trials.csv"), slurp(whole / "trials.csv"));
  EXPECT_EQ(slurp(sweep / "merged" / "summary.md"), slurp(whole / "summary.md"));

  // Other options into the same folder: refused before anything is submitted.
  EXPECT_EQ(shell(script + " --out " + sweep.string() + " --shards 4 --app " + app + " -- " + kSweep + " --seed 6",
                  &out, 30),
            2);
  EXPECT_NE(out.find("holds a sweep of other options"), std::string::npos) << out;

  cluster.stop();
  fs::remove_all(root);
}
