// The push loop's latency per stage on the embedded scene (data/scene.yaml),
// measured where it runs: the pipeline's PushSession ticking the simulated
// world with the rendered 1280x720 overhead camera and the real perception
// (SimStateSource "vision"), through the safety layer to the driver. Each
// benchmark iteration is one session of `ticks` control ticks; the counters
// are the medians and 99th percentiles of the per-stage times the session
// itself records (summary.json's timing_median / timing_p99). Rendering is
// the simulator's work, not the loop's, and is excluded from "tick".
#include <benchmark/benchmark.h>

#include "control/controller_factory.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/session_setup.hpp"
#include "pipeline/push_session.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/vision_tracker.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

void BM_PushLoop(benchmark::State& st) {
  const Scene scene = loadScene(defaultScenePath());
  const double ticks = static_cast<double>(st.range(0));
  std::vector<StageTimes> all;
  for (auto _ : st) {
    st.PauseTiming();
    auto room = makeSimulatedRoom(scene, true);
    planning::Planner planner(room->map, scene.planner);
    SessionOverrides overrides;
    overrides.time_limit = ticks / scene.sim.control_rate;
    overrides.settle_time = 0.0;
    const SessionSetup setup = sessionSetup(scene, overrides);
    auto controller = control::makeController(setup.skill.type, setup.skill);
    auto driver = worldDriver(*room->world);
    robot_io::SafetyLayer safety(*driver, setup.safety);
    auto tracker = makeVisionTracker(scene);
    tracker->setBackground(room->renderer->renderBackground());
    SimStateSource source(*room->world, 1.0 / scene.sim.control_rate, *room->renderer, *tracker);
    PushSession session(setup.session, planOnMap(room->map, planner, scene.robot_radius, scene.corridor), *controller, safety);
    struct Times : SessionObserver {
      std::vector<StageTimes>* out;
      void onTick(const TickRecord& t) override {
        if (t.out) out->push_back(t.state.times);
      }
    } times;
    times.out = &all;
    session.addObserver(&times);
    st.ResumeTiming();
    benchmark::DoNotOptimize(session.run(source));
  }
  std::vector<StageTimes> whole = all;
  for (auto& t : whole) t.detect_ms = t.detect_ms + t.estimate_ms + t.skill_ms + t.send_ms;
  StageTimes med, p99, tick_med, tick_p99;
  summariseTimes(all, med, p99);
  summariseTimes(whole, tick_med, tick_p99);
  st.counters["detect_p50_ms"] = med.detect_ms;
  st.counters["detect_p99_ms"] = p99.detect_ms;
  st.counters["estimate_p50_ms"] = med.estimate_ms;
  st.counters["skill_p50_ms"] = med.skill_ms;
  st.counters["send_p50_ms"] = med.send_ms;
  st.counters["tick_p50_ms"] = tick_med.detect_ms;
  st.counters["tick_p99_ms"] = tick_p99.detect_ms;
  st.counters["ticks"] = static_cast<double>(all.size());
}

}  // namespace

BENCHMARK(BM_PushLoop)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_MAIN();
