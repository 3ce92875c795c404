// The robot link's safety nets, timed on loopback:
//  - dead-man switch: trip() (what a crash does) until the first zero arrives
//    at the server, and the cost of arming (spawning the supervisor);
//  - a command POST round trip while N camera viewers stream /overhead.mjpg
//    from the same simulated server (each connection has its own thread).
//
//   build/bench/robot_io/bench_robot_io_reliability
//
// Counters: p50_ms / p99_ms / max_ms over the iterations.
#include <Eigen/Core>  // before httplib.h (<resolv.h> defines _res, which breaks Eigen)
#include <benchmark/benchmark.h>
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "bench_backend.hpp"
#include "core/clock.hpp"
#include "robot_io/dead_man_switch.hpp"
#include "robot_io/robotino_client.hpp"

namespace {

void report(benchmark::State& state, std::vector<double>& s) {
  if (s.empty()) return;
  const auto p = cp::bench::percentiles(s);
  state.counters["p50_ms"] = p.p50 * 1e3;
  state.counters["p99_ms"] = p.p99 * 1e3;
  state.counters["max_ms"] = p.max * 1e3;
}

void BM_DeadManTripToFirstZero(benchmark::State& state) {
  cp::bench::BenchServer bench;
  cp::robot_io::DeadManParams p;
  p.url = bench.server.url();
  p.supervisor = CP_DEADMAN_EXE;
  std::vector<double> trip, arm;
  for (auto _ : state) {
    const double t_arm = cp::monotonicNow();
    cp::robot_io::DeadManSwitch sw(p);
    arm.push_back(cp::monotonicNow() - t_arm);
    const long before = bench.backend.count();
    const double t0 = cp::monotonicNow();
    sw.trip();
    if (!bench.backend.waitZeroAfter(before, 2.0)) state.SkipWithError("no zero within 2 s");
    const double dt = cp::monotonicNow() - t0;
    trip.push_back(dt);
    state.SetIterationTime(dt);
  }  // each destructor waits for the supervisor's 0.5 s of zeros
  report(state, trip);
  std::sort(arm.begin(), arm.end());
  state.counters["arm_p50_ms"] = arm[arm.size() / 2] * 1e3;
}
BENCHMARK(BM_DeadManTripToFirstZero)->UseManualTime()->Iterations(20)->Unit(benchmark::kMillisecond);

void BM_CommandWhileViewersStream(benchmark::State& state) {
  const int viewers = static_cast<int>(state.range(0));
  cp::sim::RobotinoServerParams sp;
  sp.mjpeg_fps = 30;
  cp::bench::BenchServer bench(sp);
  std::atomic<bool> quit{false};
  std::atomic<int> streaming{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < viewers; ++i)
    threads.emplace_back([&] {
      httplib::Client c("127.0.0.1", bench.server.port());
      bool counted = false;
      c.Get("/overhead.mjpg", [&](const char*, size_t) {
        if (!counted) ++streaming, counted = true;
        return !quit.load();
      });
    });
  const double wait_until = cp::monotonicNow() + 10.0;
  while (streaming.load() < viewers && cp::monotonicNow() < wait_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  cp::robot_io::RobotinoClient client(cp::robot_io::parseRobotinoUrl(bench.server.url()), {});
  std::vector<double> rtt;
  std::string error;
  for (auto _ : state) {
    const double t0 = cp::monotonicNow();
    if (!client.postOmnidrive({0, 0, 0}, error)) state.SkipWithError(error.c_str());
    rtt.push_back(cp::monotonicNow() - t0);
  }
  quit = true;
  for (auto& t : threads) t.join();
  report(state, rtt);
}
BENCHMARK(BM_CommandWhileViewersStream)->Arg(0)->Arg(16)->Arg(64)->Iterations(200)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
