#include "pipeline/tidy_push.hpp"

#include <spdlog/spdlog.h>

#include <cctype>
#include <memory>

#include "control/controller_factory.hpp"
#include "core/errors.hpp"
#include "core/telemetry.hpp"
#include "pipeline/mover_replan.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/push_run.hpp"
#include "pipeline/static_contact.hpp"
#include "pipeline/tidy_clear_way.hpp"
#include "pipeline/tidy_drive.hpp"
#include "pipeline/tidy_push_outcome.hpp"
#include "pipeline/tidy_push_plan.hpp"
#include "pipeline/tidy_push_settings.hpp"
#include "pipeline/tidy_tracks.hpp"
#include "planning/errors.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

namespace {

constexpr int kMostClearings = 2;  // ways cleared per object before it is skipped
// m: within this of a wall, a column or the divider the skill's command
// slides along it (robot_io/wall_slide.hpp); the distance sensors stop the
// robot within 8 cm of travel into it, and a turn of 10 degrees towards a
// face 1 cm off reaches it in 6 cm.
constexpr double kWallSlideBand = 0.03;

std::string folderName(int k, const std::string& name) {
  std::string safe = name;
  for (char& ch : safe)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
  return "push_" + std::to_string(k) + "_" + safe;
}

// The room as this plan saw it, for the one console that watches every push.
void showQueue(TidyContext& c, int i, const Vec2& at, const std::vector<MovingObstacle>& others) {
  std::vector<Vec2> seen(c.room.objects.size(), Vec2(kNaN, kNaN));
  seen[static_cast<std::size_t>(i)] = at;
  for (const MovingObstacle& m : others) seen[static_cast<std::size_t>(m.id)] = m.position;
  for (std::size_t j = 0; j < seen.size(); ++j)
    if (!isFinite(seen[j]))
      seen[j] = c.book.result().objects[j].delivered ? c.book.result().objects[j].goal
                                                      : c.room.objects[j].start.position();
  c.console->showRoom(c.book.queueView(i, seen));
}

}  // namespace

void pushObject(TidyContext& c, int i, std::optional<Vec2> aside) {
  const TidyObject& obj = c.room.objects[static_cast<std::size_t>(i)];
  ObjectOutcome& out = c.book.outcome(i);
  const Vec2 at = c.sensing.sensed(i);
  if (c.book.takenAwayMeanwhile(c.world, i)) return;  // the look found it taken away after a shove
  if (!aside) ++out.attempts;
  const std::optional<int> slot = aside ? std::nullopt : c.book.slotOf(i);
  const Vec2 goal = aside ? *aside : *c.book.goalOf(i);
  if (!aside) out.goal = goal;

  // Every other object still in the room is an obstacle where it lies now.
  const std::vector<MovingObstacle> others = otherObjects(c, i);
  const std::shared_ptr<OccupancyGrid> blocked = mapAmongOthers(c, others, i, at);
  std::optional<TidyPushPlan> planned;
  try {
    planned = planPush(c, *blocked, i, at, goal, aside.has_value());
  } catch (const planning::Unreachable& e) {
    if (aside) return;
    // Other objects in the way: push the first of them aside, then choose again.
    if (c.book.clearings(i) < kMostClearings && clearWay(c, i, at, goal, others)) {
      c.book.wayCleared(i);
      return;
    }
    c.book.failed(i, std::string("no corridor: ") + e.what());
    return;
  } catch (const InputError& e) {
    if (aside) return;
    c.book.failed(i, std::string("no corridor: ") + e.what());
    return;
  }
  const PlanInfo& plan = planned->plan;
  const Vec2 target = planned->target;
  const bool is_leg = (target - goal).norm() > 1e-9;
  const TidyPushKind kind = aside ? TidyPushKind::Aside : is_leg ? TidyPushKind::Leg : TidyPushKind::Deliver;
  const int k = c.pushes++;
  spdlog::info("tidy: push {}: {}{} from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f}), {:.2f} m, around {} object(s)", k,
               obj.name, aside ? " aside" : is_leg ? " (a leg)" : "", at.x(), at.y(), target.x(), target.y(),
               plan.plan->path.length(), others.size());

  c.world.setPushedObject(i);
  const TidyPushSettings settings = tidyPushSettings(c, i, kind, at, target, goal);
  const std::string controller_name = controllerName(c.scene, c.opts.run);
  auto controller = control::makeController(controller_name, settings.skill);
  auto driver = c.world.driver();
  robot_io::StopGuard guard({driver.get()});
  robot_io::SafetyLayer safety(*driver, c.scene.robot.safety);
  StaticContactWatch contact(c.room.map, c.scene.robot_radius, obj.spec);
  const PlanInfo first = plan;
  PushSession session(settings.session, [first](const Vec2&, const Vec2&, double) { return first; }, *controller,
                      safety);
  TidyTrackRecorder tracks(c.book.result().robot_track, out.track);
  session.addObserver(&tracks);
  if (c.console) {
    showQueue(c, i, at, others);
    session.addObserver(c.console);
  }
  session.setReplan(replanOnMap(*blocked, c.scene.planner, c.scene.robot_radius, c.scene.corridor,
                                c.scene.monitor.replan_inflation));
  session.setStaticRoom(std::make_shared<const planning::ClearanceField>(c.room.map), kWallSlideBand);
  std::unique_ptr<PushRun> run;
  RunOptions ro = c.opts.run;
  ro.overlay_video = false;
  ro.console = {};  // the room's console instead, one for every push
  if (c.console) {
    ro.customise = [console = c.console, &safety, previous = c.opts.run.customise](SessionControl& control) {
      console->bind(control, safety);
      if (previous) previous(control);
    };
  }
  if (c.opts.push_outputs) {
    const std::filesystem::path dir = c.out.string().empty() ? std::filesystem::path() : c.out / folderName(k, obj.name);
    std::filesystem::create_directories(dir);
    clearPushOutputs(dir);
    run = std::make_unique<PushRun>(ro, c.scene, dir, c.scene.sim.control_rate, WhenBehind::Wait);
    run->attach(session, safety, nullptr);
    session.addObserver(&contact);
  } else {
    for (SessionObserver* o : c.opts.run.observers) session.addObserver(o);
    session.addObserver(&contact);
    SessionControl control;
    control.stop_requested = [] { return robot_io::StopGuard::stopRequested(); };
    if (c.console) c.console->bind(control, safety);
    session.setControl(control);
  }
  StateSource& source = c.sensing.pushSource(k, i);
  driveToObject(c, source, *driver, safety, *blocked, i, at, plan.plan->path, settings.skill.v_max);
  const SessionResult r = session.run(source);
  recordTidyPush(c, i, k, kind, slot, r, contact);
}

}  // namespace cp::pipeline
