// corridor_push tidy: deliver every object of a room, one after another
// (a scene's objects:, or the Box-Delivery benchmark's generated room).
#include <spdlog/spdlog.h>

#include "command_registry.hpp"
#include "common_options.hpp"
#include "core/errors.hpp"
#include "pipeline/box_delivery.hpp"
#include "pipeline/tidy_session.hpp"
#include "pipeline/wall_clock_pacer.hpp"

namespace cp::app {
namespace {

constexpr double kBenchmarkLengthSlack = 0.5;

struct TidyCliOptions {
  CommonOptions common;
  pipeline::TidyOptions tidy;
  std::string benchmark;
  std::string layout = "empty";
  bool large = false;
  std::uint64_t seed = 1;
  bool no_push_outputs = false;
  double speed = -1.0;  ///< --speed; negative: not given (1 with --ui, else 0)
};

int runTidyCommand(const TidyCliOptions& o, const std::vector<std::string>& given) {
  auto has = [&](const std::string& opt) { return std::find(given.begin(), given.end(), opt) != given.end(); };
  if (o.benchmark.empty()) {
    for (const char* opt : {"--layout", "--large", "--seed"})
      if (has(opt)) throw InputError(std::string(opt) + ": only with --benchmark box-delivery");
    if (o.common.config.empty()) throw InputError("--config: missing (a scene with objects:), or give --benchmark");
  } else if (o.benchmark != "box-delivery") {
    throw InputError("--benchmark: must be box-delivery (got '" + o.benchmark + "')");
  }
  const pipeline::ConsoleSetup& console = o.tidy.run.console;
  if (console.hold && console.address.empty()) throw InputError("--hold: needs --ui");
  if (console.linger_s >= 0.0 && console.address.empty()) throw InputError("--ui-linger: needs --ui");
  const auto out = prepareOutput(o.common, "tidy");
  // The benchmark's robot, controller and planner are the embedded scene's
  // (or --config's); its room replaces the scene's.
  pipeline::Scene scene = pipeline::loadScene(o.common.config.empty() ? defaultScenePath()
                                                                      : std::filesystem::path(o.common.config));
  pipeline::TidyOptions tidy = o.tidy;
  tidy.push_outputs = !o.no_push_outputs;
  tidy.run.headless = true;
  // An operator at the console watches the room at the robot's pace.
  pipeline::WallClockPacer pacer(o.speed >= 0.0 ? o.speed : console.address.empty() ? 0.0 : 1.0);
  tidy.run.observers.push_back(&pacer);
  if (o.benchmark.empty()) {
    const pipeline::TidyRoom room = pipeline::tidyRoomOfScene(scene);
    return pipeline::exitCodeOf(pipeline::runTidy(scene, room, tidy, out));
  }
  const auto layout = pipeline::parseBoxDeliveryLayout(o.layout, "--layout");
  const pipeline::BoxDeliveryRoom bench = pipeline::makeBoxDelivery(layout, o.large, o.seed);
  scene.sim.seed = o.seed;
  scene.planner.seed = o.seed;
  // Between the benchmark's columns a box through a gap barely wider than
  // itself snags on a column's corner: a way up to half as long again is
  // worth its clearance.
  scene.planner.length_slack = std::max(scene.planner.length_slack, kBenchmarkLengthSlack);
  if (tidy.sensing.empty()) tidy.sensing = "noisy";
  spdlog::info("tidy: {} ({} boxes, {} obstacle(s))", bench.room.map_name, bench.room.objects.size(),
               bench.obstacles.size());
  for (const pipeline::Rect& r : bench.obstacles)
    spdlog::info("tidy: obstacle ({:.2f}, {:.2f}) to ({:.2f}, {:.2f})", r.lo.x(), r.lo.y(), r.hi.x(), r.hi.y());
  return pipeline::exitCodeOf(pipeline::runTidy(scene, bench.room, tidy, out));
}

Registration tidy_reg{"tidy", [](CLI::App& parent) -> Runner {
  auto o = std::make_shared<TidyCliOptions>();
  auto* cmd = parent.add_subcommand("tidy", "deliver every object of a room, one after another (simulated)");
  addCommonOptions(*cmd, o->common, kConfigOption | kOutOption);
  cmd->add_option("--benchmark", o->benchmark, "box-delivery: the Bench-Push task's room, generated");
  cmd->add_option("--layout", o->layout, "empty | small_columns | large_columns | divider (with --benchmark)");
  cmd->add_flag("--large", o->large, "the large room: 10 x 10 m with 20 boxes (with --benchmark)");
  cmd->add_option("--seed", o->seed, "the room's seed (with --benchmark; also the simulation's)");
  cmd->add_option("--sensing", o->tidy.sensing,
                  "noisy | perfect | vision (the rendered camera and the real perception; default: the scene's, noisy "
                  "for --benchmark)");
  cmd->add_option("--controller", o->tidy.run.controller, "default: the scene's controller.type (ours)");
  cmd->add_option("--attempts", o->tidy.attempts, "tries per object (the later ones after every other object)")
      ->check(CLI::Range(1, 5));
  cmd->add_option("--speed", o->speed,
                  "simulated seconds per wall second during the pushes: 1 = real time (the default with --ui), 0 = "
                  "as fast as possible (the default without)")
      ->check(finiteInRange(0.0, 1000.0));
  addConsoleOptions(*cmd, o->tidy.run.console);
  cmd->add_flag("--no-push-outputs", o->no_push_outputs, "only the room's summary.json and tidy.csv, no push_<k>_<name>/");
  return [o, cmd]() {
    std::vector<std::string> given;
    for (const CLI::Option* opt : cmd->get_options())
      if (opt->count() > 0) given.push_back(opt->get_name());
    return runTidyCommand(*o, given);
  };
}};

}  // namespace
}  // namespace cp::app
