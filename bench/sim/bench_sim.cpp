// sim benchmarks. Run: build-sim/bench/sim/sim_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// "realtime_x" is simulated seconds per wall second (the target is >= 300x
// for the physics loop on one core); each world benchmark is paired with the
// idle world of the same run as its baseline.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/tag_mount.hpp"
#include "planning/map_io.hpp"
#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

using namespace cp;
using namespace cp::sim;

namespace {

const std::vector<ObjectSpec>& objects() {
  static const std::vector<ObjectSpec> set = loadObjectSet(defaultObjectSetPath(CP_SOURCE_DIR));
  return set;
}

// A 40 x 40 m map at 5 cm: outer walls, a grid of 1 x 0.6 m furniture blocks
// and scattered single-cell clutter (the worst case for rectangle merging).
const OccupancyGrid& bigMap() {
  static const OccupancyGrid map = [] {
    OccupancyGrid g;
    g.width = g.height = 800;
    g.resolution = 0.05;
    g.origin = Pose2{-20.0, -20.0, 0.0};
    g.cells.assign(800 * 800, 0);
    auto fill = [&](int x0, int y0, int x1, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) g.cells[static_cast<std::size_t>(y) * 800 + x] = 1;
    };
    fill(0, 0, 800, 4);
    fill(0, 796, 800, 800);
    fill(0, 0, 4, 800);
    fill(796, 0, 800, 800);
    for (int bx = 40; bx < 760; bx += 80)
      for (int by = 40; by < 760; by += 80)
        if ((bx / 80 + by / 80) % 3 != 0) fill(bx, by, bx + 20, by + 12);
    for (int k = 0; k < 400; ++k) {
      const int x = (k * 7919) % 780 + 10, y = (k * 104729) % 780 + 10;
      g.cells[static_cast<std::size_t>(y) * 800 + x] = 1;
    }
    // Keep the benchmark's pushing lane (around the origin) free.
    for (int y = 380; y < 420; ++y)
      for (int x = 360; x < 500; ++x) g.cells[static_cast<std::size_t>(y) * 800 + x] = 0;
    return g;
  }();
  return map;
}

// One control tick of 50 ms (10 physics substeps) per iteration.
void runWorld(benchmark::State& state, const char* object_name, bool with_map, bool pushing) {
  const ObjectSpec& o = findObject(objects(), object_name);
  const double gap = pushing ? o.bounding_radius + 0.23 + 0.01 : 5.0;
  World w(WorldParams{}, o, with_map ? &bigMap() : nullptr, Pose2{-gap, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
  int tick = 0;
  for (auto _ : state) {
    // A gently weaving push, like the controller's corrections.
    w.setCommand({pushing ? 0.15 : 0.0, pushing ? 0.02 * std::sin(0.1 * tick) : 0.0, 0.0});
    w.step(0.05);
    if (++tick == 400) {  // keep the object in the free lane
      state.PauseTiming();
      w = World(WorldParams{}, o, with_map ? &bigMap() : nullptr, Pose2{-gap, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
      tick = 0;
      state.ResumeTiming();
    }
  }
  state.counters["substeps_per_s"] = benchmark::Counter(10.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(0.05 * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_WorldIdle(benchmark::State& s) { runWorld(s, "large_box", false, false); }
void BM_WorldPushBox(benchmark::State& s) { runWorld(s, "large_box", false, true); }
void BM_WorldPushBoxBigMap(benchmark::State& s) { runWorld(s, "large_box", true, true); }
void BM_WorldPushWheeledToyBigMap(benchmark::State& s) { runWorld(s, "wheeled_toy", true, true); }
void BM_WorldPushLShapeBigMap(benchmark::State& s) { runWorld(s, "l_shape", true, true); }

void BM_WorldConstructBigMap(benchmark::State& state) {
  const ObjectSpec& o = findObject(objects(), "large_box");
  int fixtures = 0;
  for (auto _ : state) {
    World w(WorldParams{}, o, &bigMap(), Pose2{-1.0, 0.0, 0.0}, Pose2{0.0, 0.0, 0.0}, 1);
    fixtures = w.obstacleFixtureCount();
    benchmark::DoNotOptimize(fixtures);
  }
  state.counters["fixtures"] = fixtures;
}

struct RenderSetup {
  World world{WorldParams{}, findObject(objects(), "large_box"), &bigMap(), Pose2{-0.5, 0.3, 0.4},
              Pose2{0.3, -0.2, -0.3}, 1};
  OverheadRenderer renderer;
  RenderSetup()
      : renderer(
            [] {
              CameraIntrinsics c = CameraIntrinsics::fromFov(1280, 720, 80.0 * kPi / 180.0);
              c.D = {-0.25, 0.07, 0.0, 0.0, 0.0};
              return c;
            }(),
            OverheadRenderer::lookDownFrom(0.0, 0.0, 3.0),
            [] {
              RenderScene s;
              s.anchors = {{10, 0.16, -1.5, 0.8, 0.0}, {11, 0.16, 1.5, -0.8, 0.0}};
              return s;
            }(),
            RenderParams{}) {}
};

void BM_RenderBackground1280x720(benchmark::State& state) {
  RenderSetup s;
  s.renderer.render(s.world);  // builds the cached floor
  for (auto _ : state) benchmark::DoNotOptimize(s.renderer.renderBackground().data);
}

void BM_Render1280x720(benchmark::State& state) {
  RenderSetup s;
  s.renderer.render(s.world);
  for (auto _ : state) benchmark::DoNotOptimize(s.renderer.render(s.world).data);
}

// The onboard webcam (640x480, 70 deg, mild barrel) on the robot in the big
// map's free lane, 0.35 m up, looking along the lane at the large box (a
// face tag) and the furniture beyond (walls of 0.5 m, a wall anchor):
// every pixel is traced, the rays near the horizon march far through the grid.
// A 6 x 5 m room at 5 cm (the demo room's size): walls around, a table and
// a shelf; origin at its lower-left corner.
const OccupancyGrid& roomMap() {
  static const OccupancyGrid map = [] {
    OccupancyGrid g;
    g.width = 120;
    g.height = 100;
    g.resolution = 0.05;
    g.origin = Pose2{0.0, 0.0, 0.0};
    g.cells.assign(120 * 100, 0);
    auto fill = [&](int x0, int y0, int x1, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) g.cells[static_cast<std::size_t>(y) * 120 + x] = 1;
    };
    fill(0, 0, 120, 2);
    fill(0, 98, 120, 100);
    fill(0, 0, 2, 100);
    fill(118, 0, 120, 100);
    fill(70, 30, 90, 46);   // table
    fill(100, 70, 118, 78);  // shelf
    return g;
  }();
  return map;
}

void runOnboard(benchmark::State& state, double pitch_deg, bool room, bool reference = false) {
  World world = room ? World(WorldParams{}, findObject(objects(), "large_box"), &roomMap(), Pose2{1.0, 1.0, 0.35},
                             Pose2{2.0, 1.4, -0.2}, 1)
                     : World(WorldParams{}, findObject(objects(), "large_box"), &bigMap(), Pose2{-0.5, 0.0, 0.1},
                             Pose2{0.4, 0.05, -0.2}, 1);
  CameraIntrinsics cam = CameraIntrinsics::fromFov(640, 480, 70.0 * kPi / 180.0);
  cam.D = {-0.04, 0.008, 0.0, 0.0, 0.0};
  OnboardScene scene;
  scene.object_tags = {{5, 0.12, uprightTag(-0.15, 0.0, 0.125, kPi)}};
  scene.world_tags = {{20, 0.16, uprightTag(4.0, 0.5, 0.25, kPi)}, {21, 0.16, faceUpTag(1.0, -0.4, 0.0, 0.0)}};
  OnboardRenderer renderer(cam, cameraOpticalPose(0.15, 0.0, 0.35, 0.0, pitch_deg * kPi / 180.0, 0.0), scene,
                           RenderParams{});
  for (auto _ : state)
    benchmark::DoNotOptimize((reference ? renderer.renderReference(world) : renderer.render(world)).data);
}

// The onboard push's own view (data/scene_onboard.yaml): the demo room's map
// (data/maps/room.yaml), data/camera_onboard.yaml at the scene's on_robot
// pose, the large box with its four face tags and top tag, the floor and wall
// anchors, walls of 0.5 m; the robot and the box at eight poses of a
// delivered run (corridor_push sim --config data/scene_onboard.yaml), one
// per iteration in turn.
void runScenePush(benchmark::State& state, bool reference) {
  static const OccupancyGrid room = planning::loadMap(std::string(CP_SOURCE_DIR) + "/data/maps/room.yaml");
  const CameraIntrinsics cam = loadCameraIntrinsics(std::string(CP_SOURCE_DIR) + "/data/camera_onboard.yaml");
  OnboardScene scene;
  for (int k = 0; k < 4; ++k) {
    const double yaw = std::array<double, 4>{kPi, 0.0, 0.5 * kPi, -0.5 * kPi}[k];
    const double x = std::array<double, 4>{-0.152, 0.152, 0.0, 0.0}[k];
    const double y = std::array<double, 4>{0.0, 0.0, 0.127, -0.127}[k];
    scene.object_tags.push_back({2 + k, 0.12, uprightTag(x, y, 0.17, yaw)});
  }
  scene.world_tags = {{10, 0.20, faceUpTag(0.45, 0.45, 0.0, 0.0)},      {11, 0.20, faceUpTag(5.55, 0.45, 0.0, 0.0)},
                      {12, 0.20, faceUpTag(2.50, 4.50, 0.0, 0.0)},      {13, 0.20, faceUpTag(5.55, 4.55, 0.0, 0.0)},
                      {20, 0.20, uprightTag(2.99, 1.50, 0.38, kPi)},    {21, 0.20, uprightTag(2.99, 0.40, 0.38, kPi)},
                      {22, 0.20, uprightTag(5.89, 2.60, 0.38, kPi)},    {23, 0.20, uprightTag(5.89, 3.60, 0.38, kPi)},
                      {24, 0.20, uprightTag(4.00, 4.89, 0.38, -0.5 * kPi)}, {25, 0.20, uprightTag(5.30, 4.89, 0.38, -0.5 * kPi)},
                      {26, 0.20, uprightTag(4.39, 1.30, 0.38, kPi)}};
  scene.object_top_tag = RenderTag{1, 0.16, 0.25, 0.0, Vec2::Zero()};
  scene.obstacle_height = 0.5;
  OnboardRenderer renderer(cam, cameraOpticalPose(0.10, 0.0, 0.30, 0.0, 0.30, 0.0), scene, RenderParams{});
  // robot x, y, yaw; box x, y (the box turned like the robot)
  const double poses[8][5] = {{0.38, 1.00, 0.00, 1.10, 1.00}, {1.72, 1.79, 0.78, 2.00, 2.05},
                              {2.43, 2.94, -0.07, 2.82, 2.90}, {4.17, 2.81, 0.44, 4.51, 2.99},
                              {4.33, 2.63, 1.05, 4.54, 3.00}, {4.42, 2.89, 1.06, 4.60, 3.22},
                              {4.75, 4.01, -0.05, 5.12, 3.96}, {4.95, 4.25, -0.79, 5.19, 3.95}};
  std::vector<World> worlds;
  worlds.reserve(8);
  for (const auto& p : poses) {
    // 3 cm further from the box than in the run (no start in contact).
    const Vec2 away = (Vec2(p[0], p[1]) - Vec2(p[3], p[4])).normalized() * 0.03;
    worlds.emplace_back(WorldParams{}, findObject(objects(), "large_box"), &room,
                        Pose2{p[0] + away.x(), p[1] + away.y(), p[2]}, Pose2{p[3], p[4], p[2]}, 1);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const World& w = worlds[k++ % worlds.size()];
    benchmark::DoNotOptimize((reference ? renderer.renderReference(w) : renderer.render(w)).data);
  }
}

void BM_OnboardRenderScenePush(benchmark::State& s) { runScenePush(s, false); }
// The same frames by the reference path (OnboardRenderer::renderReference):
// the renderer before the culling, for the ratio in one run.
void BM_OnboardRenderScenePushReference(benchmark::State& s) { runScenePush(s, true); }

void BM_OnboardRender640x480Room(benchmark::State& s) { runOnboard(s, 10.0, true); }
void BM_OnboardRender640x480BigMap(benchmark::State& s) { runOnboard(s, 10.0, false); }
void BM_OnboardRender640x480BigMapLevel(benchmark::State& s) { runOnboard(s, 0.0, false); }
// The same by the reference path (OnboardRenderer::renderReference).
void BM_OnboardRender640x480RoomReference(benchmark::State& s) { runOnboard(s, 10.0, true, true); }
void BM_OnboardRender640x480BigMapReference(benchmark::State& s) { runOnboard(s, 10.0, false, true); }
void BM_OnboardRender640x480BigMapLevelReference(benchmark::State& s) { runOnboard(s, 0.0, false, true); }

}  // namespace

BENCHMARK(BM_WorldIdle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldPushBox)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldPushBoxBigMap)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldPushWheeledToyBigMap)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldPushLShapeBigMap)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldConstructBigMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderBackground1280x720)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render1280x720)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRenderScenePush)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRenderScenePushReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRender640x480Room)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRender640x480BigMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRender640x480BigMapLevel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRender640x480RoomReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRender640x480BigMapReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OnboardRender640x480BigMapLevelReference)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
