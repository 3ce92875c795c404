#include "pipeline/tidy_session.hpp"

#include <spdlog/spdlog.h>

#include <memory>

#include "core/errors.hpp"
#include "pipeline/console.hpp"
#include "pipeline/tidy_book.hpp"
#include "pipeline/tidy_context.hpp"
#include "pipeline/tidy_figure.hpp"
#include "pipeline/tidy_outcomes.hpp"
#include "pipeline/tidy_outputs.hpp"
#include "pipeline/tidy_push.hpp"
#include "pipeline/tidy_sensing.hpp"
#include "pipeline/tidy_sim_world.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

void checkTidyGoals(const TidyRoom& room) {
  for (const TidyObject& o : room.objects)
    if (!o.goal && !room.receptacle)
      throw InputError("tidy: object '" + o.name + "' has no goal and the room no receptacle");
}

namespace {

// One tidy run: the books, the room's console, and the pushes one after
// another until no object is left, a fault, or the operator's stop.
class Tidy {
 public:
  Tidy(const Scene& scene, const TidyRoom& room, const TidyOptions& opts, const std::filesystem::path& out,
       TidyWorld& world, TidySensing& sensing)
      : scene_(scene), world_(world), book_(room, opts),
        context_{scene, room, opts, out, world, sensing, book_, nullptr, 0} {
    if (!opts.run.console.address.empty()) {
      console_ = std::make_unique<Console>(opts.run.console, scene, room.map);
      // The Robot panel: one driver of the world for the whole run (each
      // push's own lives only as long as the push).
      watched_robot_ = world.driver();
      console_->watchRobot(*watched_robot_, opts.robot_kind);
    }
    context_.console = console_.get();
  }

  TidyResult run() {
    const double t0 = world_.time();
    TidyResult& result = book_.result();
    while (!result.runtime_fault && !result.stopped_by_operator) {
      const int i = book_.pick(world_);
      if (i < 0) break;
      try {
        pushObject(context_, i);
      } catch (const RuntimeFault& e) {
        if (!context_.opts.look_faults_in_result) throw;
        world_.driver()->stop();  // first: the robot never waits for the report
        result.runtime_fault = true;
        result.fault = e.what();
        spdlog::error("{}", e.what());
      }
    }
    closeTidyResult(result, world_, t0, scene_.sim.world.robot_mass);
    if (console_) {
      std::vector<Vec2> at;
      for (const ObjectOutcome& o : result.objects) at.push_back(o.final_position);
      console_->showRoom(book_.queueView(-1, at));
      console_->endRoom(tidySummaryJson(result));
    }
    return result;
  }

 private:
  const Scene& scene_;
  TidyWorld& world_;
  TidyBook book_;
  // Ctrl-C is taken for the whole run, the console's review after the last
  // push included (each push's own guard stops its driver); destroyed after
  // the console.
  robot_io::StopGuard run_guard_;
  std::unique_ptr<robot_io::Driver> watched_robot_;  ///< the console's Robot panel's; outlives the console
  std::unique_ptr<Console> console_;  ///< with --ui: one for the whole room
  TidyContext context_;
};

}  // namespace

TidyResult runTidyIn(TidyWorld& world, TidySensing& sensing, const Scene& scene, const TidyRoom& room,
                     const TidyOptions& opts, const std::filesystem::path& out_dir) {
  checkTidyGoals(room);
  if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
  TidyResult r = Tidy(scene, room, opts, out_dir, world, sensing).run();
  if (!out_dir.empty()) {
    writeTidyOutputs(r, out_dir);
    writeTidyFigure(r, room, out_dir);
  }
  logTidyResult(r);
  return r;
}

TidyResult runTidy(const Scene& scene, const TidyRoom& room, const TidyOptions& opts,
                   const std::filesystem::path& out_dir) {
  const std::string sensing = opts.sensing.empty() ? scene.sim.sensing : opts.sensing;
  checkTidySensing(sensing);
  checkTidyGoals(room);
  SimTidyWorld world(room, scene.sim.world, scene.sim.seed);
  const std::unique_ptr<TidySensing> sensed = makeTidySensing(sensing, scene, room, world.world());
  return runTidyIn(world, *sensed, scene, room, opts, out_dir);
}

}  // namespace cp::pipeline
