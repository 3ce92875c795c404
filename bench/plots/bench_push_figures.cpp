// How long the figures of a push take to write: a 3500-tick trace (a 115 s
// push at 30 Hz, like the demo's) on data/maps/room.yaml.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "planning/map_io.hpp"
#include "plots/activation_figure.hpp"
#include "plots/signals_figure.hpp"
#include "plots/trajectory_figure.hpp"
#include "fixtures/synthetic_trace.hpp"

namespace {

constexpr int kTicks = 3500;

std::filesystem::path outDir() {
  const auto dir = std::filesystem::temp_directory_path() / "cp_bench_plots";
  std::filesystem::create_directories(dir);
  return dir;
}

void BM_Trajectory(benchmark::State& state) {
  const cp::OccupancyGrid map = cp::planning::loadMap(std::filesystem::path(CP_SOURCE_DIR) / "data/maps/room.yaml");
  const auto trace = plots_test::sineTrace(kTicks);
  const auto corridor = plots_test::sineCorridor();
  const auto dir = outDir();
  for (auto _ : state)
    cp::plots::writeTrajectoryFigure(dir / "trajectory", map, corridor, trace, cp::Vec2(2 * M_PI, 0.0));
}
BENCHMARK(BM_Trajectory)->Unit(benchmark::kMillisecond);

void BM_Signals(benchmark::State& state) {
  const auto trace = plots_test::sineTrace(kTicks);
  const auto dir = outDir();
  for (auto _ : state) cp::plots::writeSignalsFigure(dir / "signals", trace, {"push", 0.15});
}
BENCHMARK(BM_Signals)->Unit(benchmark::kMillisecond);

void BM_Activation(benchmark::State& state) {
  const auto trace = plots_test::sineTrace(kTicks);
  const auto dir = outDir();
  for (auto _ : state) cp::plots::writeActivationFigure(dir / "activation", trace);
}
BENCHMARK(BM_Activation)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
