// Cost of one control tick (target point Eq. 1-2 + the paper's controller)
// on paths of 10^2 .. 10^5 waypoints (spacing 0.05 m), against naive searches
// in the same binary:
//   NaiveFull      projects over the whole path, evaluates every waypoint ahead
//                  with full d_max / d_min scans (O(N^2)); up to 10^4 waypoints.
//   NaiveWindowed  the same within the selector's max_lookahead (O(N) projection
//                  + O(window^2)), to separate the window's gain from the pruning's.
// Run: build-control/bench/control/bench_control --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "control/controller_factory.hpp"
#include "control/target_point.hpp"

using namespace cp;
using namespace cp::control;

namespace {

/// A sine-wave path (the paper's shape, repeated) with n waypoints 0.05 m apart.
Corridor corridorWithWaypoints(std::size_t n) {
  std::vector<Vec2> dense;
  const double spacing = 0.05;
  // Arc length of y = sin x is about 1.216 x; oversample, then resample.
  const double x_end = static_cast<double>(n - 1) * spacing / 1.216;
  const std::size_t m = 4 * n;
  for (std::size_t i = 0; i <= m; ++i) {
    const double x = x_end * static_cast<double>(i) / static_cast<double>(m);
    dense.emplace_back(x, std::sin(x));
  }
  return Corridor(Path(dense).resampled(spacing), 1.6, 0.23, 0.12);
}

/// The object moves back and forth over 2 m in the middle of the path, 5 mm per tick.
struct Motion {
  explicit Motion(const Path& p) : path(p), s0(0.5 * p.length()) {}
  Vec2 next() {
    s += ds;
    if (s > 2.0 || s < 0.0) ds = -ds;
    return path.pointAt(s0 + s) + Vec2(0.0, 0.03 * std::sin(7.0 * s));
  }
  const Path& path;
  double s0, s = 0.0, ds = 0.005;
};

void BM_Tick(benchmark::State& state) {
  const Corridor c = corridorWithWaypoints(static_cast<std::size_t>(state.range(0)));
  SkillParams p;  // the object shuttles back and forth: never time out
  p.timeout = 1e12;
  p.no_progress_window = 1e12;
  auto ctrl = makeController("paper", p);
  ctrl->reset(c, c.path().back());
  Motion motion(c.path());
  double t = 0.0;
  for (auto _ : state) {
    const Vec2 o = motion.next();
    SkillInput in{t, Pose2{o.x() - 0.35, o.y(), 0.0}, o, 0.12, true};
    t += 0.05;
    const SkillOutput out = ctrl->step(in);
    if (out.state == PushState::Done || out.state == PushState::Failed) state.SkipWithError(out.reason.c_str());
    benchmark::DoNotOptimize(out);
  }
  state.counters["waypoints"] = static_cast<double>(c.path().size());
}

void BM_TargetPoint(benchmark::State& state) {
  const Corridor c = corridorWithWaypoints(static_cast<std::size_t>(state.range(0)));
  TargetPointSelector sel(c, {});
  Motion motion(c.path());
  for (auto _ : state) benchmark::DoNotOptimize(sel.select(motion.next()));
  state.counters["waypoints"] = static_cast<double>(c.path().size());
}

void BM_NaiveFull(benchmark::State& state) {
  const Corridor c = corridorWithWaypoints(static_cast<std::size_t>(state.range(0)));
  TargetPointConfig cfg;
  cfg.max_lookahead = std::numeric_limits<double>::infinity();
  Motion motion(c.path());
  for (auto _ : state) benchmark::DoNotOptimize(selectTargetNaive(c, motion.next(), cfg));
  state.counters["waypoints"] = static_cast<double>(c.path().size());
}

void BM_NaiveWindowed(benchmark::State& state) {
  const Corridor c = corridorWithWaypoints(static_cast<std::size_t>(state.range(0)));
  Motion motion(c.path());
  for (auto _ : state) benchmark::DoNotOptimize(selectTargetNaive(c, motion.next(), {}));
  state.counters["waypoints"] = static_cast<double>(c.path().size());
}

}  // namespace

BENCHMARK(BM_Tick)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TargetPoint)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NaiveWindowed)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NaiveFull)->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
