// Planner comparison on the shipped maps (results in bench/planning/README.md).
// Per map and planner: planning time (median over seeds), path length
// relative to the shortest path, and corridor width relative to the widest
// corridor the map allows along a path at most 10 % longer than the shortest. References come from
// full-resolution grid search (A* + line of sight) in this same run.
//
//   build-planning/bench/planning/planning_bench --benchmark_counters_tabular=true
//
// Counters: median_ms (wall clock of the whole plan() call), median_cpu_ms
// (its thread CPU time: what it costs when the machine is not shared),
// len_ratio (mean of length /
// shortest), width_ratio (worst of width / widest-within-10 %), ok (fraction
// of seeds meeting both goals: len_ratio <= 1.10 and width_ratio >= 0.95),
// ompl_share (fraction of seeds whose final path came from OMPL rather than
// the lattice fallback), failed (seeds where OMPL found no path in time:
// possible only in the plan_ompl_only runs, which turn the fallback off).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <numeric>

#include "planning/corridor_builder.hpp"
#include "planning/grid_search.hpp"
#include "planning/map_io.hpp"
#include "planning/planner.hpp"

using cp::Vec2;
using namespace cp::planning;

namespace {

/// This thread's CPU time: on a shared machine the wall clock also counts
/// other processes' load.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

constexpr double kObjectRadius = 0.12;
constexpr double kRobotRadius = 0.23;
constexpr int kSeeds = 7;

struct Query {
  const char* map;
  Vec2 start, goal;
  double time_limit;  ///< the planning-time target for this map: 100 ms (room, home), 500 ms (warehouse)
};

const Query kQueries[] = {
    {"room", Vec2(0.9, 1.1), Vec2(5.0, 3.6), 0.1},
    {"home", Vec2(1.0, 2.0), Vec2(10.5, 7.0), 0.1},
    {"warehouse", Vec2(2.0, 5.0), Vec2(38.0, 35.0), 0.5},
};

struct Reference {
  cp::OccupancyGrid grid;
  std::unique_ptr<ClearanceField> field;
  double shortest = 0.0;      ///< grid path at the object's bare clearance
  double widest_width = 0.0;  ///< 2 x the largest clearance within 1.10 x shortest
};

const Reference& reference(const Query& q) {
  static std::map<std::string, Reference> cache;
  auto it = cache.find(q.map);
  if (it != cache.end()) return it->second;
  Reference r;
  r.grid = loadMap(std::filesystem::path(CP_SOURCE_DIR) / "data" / "maps" / (std::string(q.map) + ".yaml"));
  r.field = std::make_unique<ClearanceField>(r.grid);
  const double c_floor = kObjectRadius + PlannerParams{}.collision_margin;
  const GridSearch exact(*r.field, 1);
  r.shortest = exact.shortest(q.start, q.goal, c_floor)->length;
  const auto ok = [&](double c) {
    const auto p = exact.shortest(q.start, q.goal, c);
    return p && p->length <= 1.10 * r.shortest;
  };
  double lo = c_floor, hi = std::min(r.field->clearance(q.start), r.field->clearance(q.goal));
  if (ok(hi)) lo = hi;
  while (hi - lo > 0.005) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  r.widest_width = 2.0 * lo;
  return cache.emplace(q.map, std::move(r)).first->second;
}

void planOnMap(benchmark::State& state, const Query& q, const std::string& algorithm, bool lattice_fallback) {
  const Reference& ref = reference(q);
  std::vector<double> ms, cpu_ms, len_ratio, width_ratio;
  int ok = 0, from_ompl = 0, failed = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    PlannerParams p;
    p.algorithm = algorithm;
    p.time_limit = q.time_limit;
    p.seed = seed++;
    p.lattice_fallback = lattice_fallback;
    Planner planner(ref.grid, p);  // outside the timed plan(): the field is built once per map in use
    const double cpu0 = threadCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult r;
    try {
      r = planner.plan(q.start, q.goal, kObjectRadius);
    } catch (const Unreachable&) {
      // Only possible without the lattice fallback: OMPL found nothing in time.
      ++failed;
      ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      cpu_ms.push_back(1e3 * (threadCpuSeconds() - cpu0));
      continue;
    }
    cpu_ms.push_back(1e3 * (threadCpuSeconds() - cpu0));
    const cp::Corridor c = buildCorridor(r, kRobotRadius, kObjectRadius);
    ms.push_back(1e3 * r.planning_time_s);
    len_ratio.push_back(r.path.length() / ref.shortest);
    width_ratio.push_back(c.width() / ref.widest_width);
    ok += len_ratio.back() <= 1.10 && width_ratio.back() >= 0.95;
    from_ompl += r.source == "ompl";
  }
  state.counters["median_ms"] = median(ms);
  state.counters["median_cpu_ms"] = median(cpu_ms);
  state.counters["failed"] = failed;
  if (!len_ratio.empty()) {
    state.counters["len_ratio"] = std::accumulate(len_ratio.begin(), len_ratio.end(), 0.0) / len_ratio.size();
    state.counters["width_ratio"] = *std::min_element(width_ratio.begin(), width_ratio.end());
  }
  state.counters["ok"] = static_cast<double>(ok) / ms.size();
  state.counters["ompl_share"] = static_cast<double>(from_ompl) / ms.size();
  state.counters["widest_w"] = ref.widest_width;
}

void replanOnRoom(benchmark::State& state) {
  const Query& q = kQueries[0];
  const Reference& ref = reference(q);
  Planner planner(ref.grid, PlannerParams{});
  const PlanResult first = planner.plan(q.start, q.goal, kObjectRadius);
  // The object pushed 0.3 m off the path, a third of the way along.
  const double s = first.path.length() / 3;
  const Vec2 off = first.path.pointAt(s) + 0.3 * Vec2(-first.path.tangentAt(s).y(), first.path.tangentAt(s).x());
  std::vector<double> ms, cpu_ms;
  for (auto _ : state) {
    const double cpu0 = threadCpuSeconds();
    ms.push_back(1e3 * planner.replan(off).planning_time_s);
    cpu_ms.push_back(1e3 * (threadCpuSeconds() - cpu0));
  }
  state.counters["median_ms"] = median(ms);
  state.counters["median_cpu_ms"] = median(cpu_ms);
}

void buildField(benchmark::State& state, const Query& q) {
  const Reference& ref = reference(q);
  for (auto _ : state) benchmark::DoNotOptimize(ClearanceField(ref.grid).maxClearance());
}

const int registered = [] {
  for (const Query& q : kQueries) {
    for (const char* a : {"rrtconnect", "rrtstar", "informedrrtstar", "prmstar", "bitstar"}) {
      benchmark::RegisterBenchmark((std::string("plan/") + q.map + "/" + a).c_str(),
                                   [q, a](benchmark::State& s) { planOnMap(s, q, a, true); })
          ->Iterations(kSeeds)->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((std::string("plan_ompl_only/") + q.map + "/" + a).c_str(),
                                   [q, a](benchmark::State& s) { planOnMap(s, q, a, false); })
          ->Iterations(kSeeds)->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark((std::string("clearance_field/") + q.map).c_str(),
                                 [q](benchmark::State& s) { buildField(s, q); })
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("replan/room", replanOnRoom)->Iterations(20)->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
