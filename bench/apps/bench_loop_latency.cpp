// The live loop's latency from frame arrival to command sent, stage by stage,
// on rendered 1280x720 frames of the demo scene (camera 4 m up, the demo's
// tags): detect (libapriltag), estimate (floor-plane poses + filters), skill
// (target point + controller), send (safety layer + driver hand-off). The
// "tick" benchmark runs all four; its p99 is the number to hold under 20 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "control/controller_factory.hpp"
#include "core/camera_info.hpp"
#include "core/clock.hpp"
#include "perception/floor_pose.hpp"
#include "perception/pose_estimator.hpp"
#include "perception/state_estimator.hpp"
#include "perception/tag_detector.hpp"
#include "perception/tag_layout.hpp"
#include "planning/map_io.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/sim_driver.hpp"
#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

using namespace cp;

namespace {

struct Fixture {
  OccupancyGrid map;
  perception::TagLayout layout;
  CameraIntrinsics intrinsics;
  std::vector<cv::Mat> frames;
  Corridor corridor;

  Fixture() {
    const std::string data = std::string(CP_SOURCE_DIR) + "/data/";
    map = planning::loadMap(data + "maps/room.yaml");
    layout = perception::loadTagLayout(YamlReader::fromFile(data + "scene.yaml").child("tags"));
    intrinsics = loadCameraIntrinsics(data + "camera_overhead.yaml");
    const auto objects = sim::loadObjectSet(data + "objects.yaml");
    sim::RenderScene rs;
    rs.family = layout.family;
    rs.robot_tag = {layout.robot.id, layout.robot.size, layout.robot.height, 0.0, Vec2::Zero()};
    rs.object_tag = {layout.object.id, layout.object.size, layout.object.height, 0.0, Vec2::Zero()};
    for (const auto& a : layout.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
    sim::OverheadRenderer renderer(intrinsics, sim::OverheadRenderer::lookDownFrom(3.0, 2.5, 4.0), rs,
                                   sim::RenderParams{});
    // Ten poses along the room, as a push would see them.
    for (int k = 0; k < 10; ++k) {
      const double s = 0.1 * k;
      const Pose2 object{1.1 + 3.0 * s, 1.0 + 2.0 * s, 0.3 * k};
      const Pose2 robot{object.x - 0.5, object.y - 0.3, 0.5};
      sim::World world(sim::WorldParams{}, sim::findObject(objects, "large_box"), &map, robot, object, 1);
      frames.push_back(renderer.render(world));
    }
    corridor = Corridor(Path({{1.1, 1.0}, {3.0, 2.2}, {5.2, 3.9}}).resampled(0.05), 1.4, 0.23, 0.195);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

struct Loop {
  perception::CameraModel camera{fixture().intrinsics};
  perception::TagDetector detector{perception::DetectorParams{}};
  perception::FloorCalibration floor;
  std::unique_ptr<perception::OverheadPoseEstimator> poses;
  perception::StateEstimator state;
  std::unique_ptr<control::PushController> skill = control::makeController("ours", control::SkillParams{});
  std::unique_ptr<robot_io::Driver> driver =
      robot_io::makeCallbackDriver([](const Twist2&) {}, [] { return std::optional<robot_io::Odometry>{}; },
                                   [] { return false; });
  robot_io::SafetyLayer safety{*driver, robot_io::SafetyParams{}};
  double t = 0.0;

  Loop() {
    floor = perception::estimateFloorFromAnchors(detector.detect(fixture().frames[0]), fixture().layout, camera);
    poses = std::make_unique<perception::OverheadPoseEstimator>(camera, fixture().layout, floor);
    skill->reset(fixture().corridor, {5.2, 3.9});
  }
};

/// Records each iteration's time so the p99 is reported beside the median.
void reportPercentiles(benchmark::State& state, std::vector<double>& ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters["p50_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
}

void BM_Detect(benchmark::State& st) {
  Loop loop;
  std::size_t i = 0;
  std::vector<double> ms;
  for (auto _ : st) {
    const double t0 = monotonicNow();
    benchmark::DoNotOptimize(loop.detector.detect(fixture().frames[i++ % fixture().frames.size()]));
    ms.push_back((monotonicNow() - t0) * 1e3);
  }
  reportPercentiles(st, ms);
}

void BM_Estimate(benchmark::State& st) {
  Loop loop;
  std::vector<std::vector<perception::TagDetection>> dets;
  for (const auto& f : fixture().frames) dets.push_back(loop.detector.detect(f));
  std::size_t i = 0;
  std::vector<double> ms;
  for (auto _ : st) {
    const double t0 = monotonicNow();
    loop.t += 1.0 / 30.0;
    const auto obs = loop.poses->estimate(dets[i++ % dets.size()], loop.t);
    loop.state.addObservation(obs);
    benchmark::DoNotOptimize(loop.state.state(loop.t));
    ms.push_back((monotonicNow() - t0) * 1e3);
  }
  reportPercentiles(st, ms);
}

void BM_SkillAndSend(benchmark::State& st) {
  Loop loop;
  std::vector<double> ms;
  control::SkillInput in;
  in.robot = {1.0, 0.9, 0.5};
  in.object = {1.3, 1.1};
  in.object_radius = 0.195;
  const Vec2 along = Vec2(1.9, 1.2).normalized();
  int k = 0;
  for (auto _ : st) {
    // A push in progress: the object advances along the corridor with the
    // robot behind it; restart before the skill could finish or give up.
    if (++k % 300 == 0) {
      st.PauseTiming();
      loop.skill->reset(fixture().corridor, {5.2, 3.9});
      in.object = {1.3, 1.1};
      st.ResumeTiming();
    }
    in.object += 0.004 * along;
    in.robot = {in.object.x() - 0.42 * along.x(), in.object.y() - 0.42 * along.y(), std::atan2(along.y(), along.x())};
    const double t0 = monotonicNow();
    in.t = (loop.t += 1.0 / 30.0);
    const auto out = loop.skill->step(in);
    benchmark::DoNotOptimize(loop.safety.apply(out.cmd, in.t, 0.01));
    ms.push_back((monotonicNow() - t0) * 1e3);
  }
  reportPercentiles(st, ms);
}

void BM_Tick(benchmark::State& st) {
  Loop loop;
  std::size_t i = 0;
  std::vector<double> ms;
  for (auto _ : st) {
    const double t0 = monotonicNow();
    loop.t += 1.0 / 30.0;
    const auto dets = loop.detector.detect(fixture().frames[i++ % fixture().frames.size()]);
    loop.state.addObservation(loop.poses->estimate(dets, loop.t));
    const auto ps = loop.state.state(loop.t);
    control::SkillInput in{loop.t, ps.robot.pose, ps.object.position, ps.object_radius, ps.object.valid};
    const auto out = loop.skill->step(in);
    benchmark::DoNotOptimize(loop.safety.apply(out.cmd, loop.t, ps.robot.age()));
    ms.push_back((monotonicNow() - t0) * 1e3);
  }
  reportPercentiles(st, ms);
}

}  // namespace

BENCHMARK(BM_Detect)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Estimate)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SkillAndSend)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Tick)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
