// Command round trip on loopback, so the driver never limits the control
// rate (goal: p99 under 5 ms). Baseline in the same run: a bare cpp-httplib
// POST to a handler that does nothing, i.e. the cost of HTTP on loopback.
//
//   build-*/bench/robot_io/bench_robot_io --benchmark_min_time=2
//
// Counters: p50_us / p99_us per round trip (from per-iteration samples),
// items_per_second = sustained commands per second on one connection.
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
#include "robot_io/robotino_client.hpp"
#include "robot_io/robotino_rest.hpp"

namespace {

void reportPercentiles(benchmark::State& state, std::vector<double>& samples) {
  if (samples.empty()) return;
  const auto p = cp::bench::percentiles(samples);
  state.counters["p50_us"] = p.p50 * 1e6;
  state.counters["p99_us"] = p.p99 * 1e6;
  state.SetItemsProcessed(static_cast<int64_t>(samples.size()));
}

/// Baseline: bare cpp-httplib POST round trip, same socket options.
void BM_BareHttplibPost(benchmark::State& state) {
  httplib::Server server;
  server.set_keep_alive_max_count(1000000);
  server.set_tcp_nodelay(true);
  server.Post("/data/omnidrive",
              [](const httplib::Request&, httplib::Response& r) { r.set_content("{}", "application/json"); });
  const int port = server.bind_to_any_port("127.0.0.1");
  std::thread t([&] { server.listen_after_bind(); });
  while (!server.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // stop() is a no-op before
  httplib::Client client("127.0.0.1", port);
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  std::vector<double> samples;
  for (auto _ : state) {
    const double t0 = cp::monotonicNow();
    auto r = client.Post("/data/omnidrive?sid=bench", "[0.1,0,0]", "application/json");
    samples.push_back(cp::monotonicNow() - t0);
    benchmark::DoNotOptimize(r);
  }
  reportPercentiles(state, samples);
  server.stop();
  t.join();
}
BENCHMARK(BM_BareHttplibPost)->UseRealTime();

/// RobotinoClient::postOmnidrive against the simulated Robotino server.
void BM_RobotinoClientPost(benchmark::State& state) {
  cp::bench::BenchServer bench;
  cp::robot_io::RobotinoClient client(cp::robot_io::parseRobotinoUrl(bench.server.url()), {});
  std::vector<double> samples;
  std::string error;
  double vx = 0.0;
  for (auto _ : state) {
    vx += 1e-6;
    const double t0 = cp::monotonicNow();
    const bool ok = client.postOmnidrive({vx, 0.0, 0.0}, error);
    samples.push_back(cp::monotonicNow() - t0);
    if (!ok) state.SkipWithError(error.c_str());
  }
  reportPercentiles(state, samples);
}
BENCHMARK(BM_RobotinoClientPost)->UseRealTime();

/// Driver end to end: sendVelocity() of a new command until the server
/// applied it (through the sender thread and HTTP).
void BM_DriverCommandLatency(benchmark::State& state) {
  cp::bench::BenchServer bench;
  cp::robot_io::RestParams p;
  p.url = bench.server.url();
  p.odometry_hz = 0;  // commands only
  p.command_ttl = 10.0;
  cp::robot_io::RobotinoRestDriver driver(p);
  driver.waitConnected(1.0);
  std::vector<double> samples;
  long k = 0;
  for (auto _ : state) {
    const double vx = static_cast<double>(++k % 1000 + 1) * 1e-4;  // distinct, exact in 6 digits
    const double t0 = cp::monotonicNow();
    driver.sendVelocity({vx, 0.0, 0.0});
    if (!bench.backend.waitFor(vx)) state.SkipWithError("command not applied within 1 s");
    samples.push_back(cp::monotonicNow() - t0);
  }
  reportPercentiles(state, samples);
  driver.stop();
}
BENCHMARK(BM_DriverCommandLatency)->UseRealTime();

/// What the control loop pays per tick: sendVelocity() itself.
void BM_SendVelocityCall(benchmark::State& state) {
  cp::bench::BenchServer bench;
  cp::robot_io::RestParams p;
  p.url = bench.server.url();
  p.command_ttl = 10.0;
  cp::robot_io::RobotinoRestDriver driver(p);
  double vx = 0.0;
  for (auto _ : state) {
    vx += 1e-9;
    driver.sendVelocity({vx, 0.0, 0.0});
  }
  driver.stop();
}
BENCHMARK(BM_SendVelocityCall);

}  // namespace

BENCHMARK_MAIN();
