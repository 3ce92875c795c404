#include "pipeline/tidy_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "control/controller_factory.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "pipeline/console.hpp"
#include "pipeline/map_plan.hpp"
#include "pipeline/mover_replan.hpp"
#include "pipeline/push_legs.hpp"
#include "pipeline/push_outputs.hpp"
#include "pipeline/receptacle_slots.hpp"
#include "pipeline/robot_backout.hpp"
#include "pipeline/robot_travel.hpp"
#include "pipeline/room_range_filter.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/static_contact.hpp"
#include "pipeline/tidy_console.hpp"
#include "pipeline/tidy_figure.hpp"
#include "pipeline/tidy_obstacles.hpp"
#include "pipeline/tidy_order.hpp"
#include "pipeline/tidy_outputs.hpp"
#include "pipeline/tidy_sensing.hpp"
#include "pipeline/tidy_tracks.hpp"
#include "planning/errors.hpp"
#include "robot_io/safety_layer.hpp"
#include "robot_io/stop_guard.hpp"
#include "sim/random.hpp"

namespace cp::pipeline {

namespace {

enum class Status { Pending, Delivered, GivenUp };

// Distance from `p` to the nearest edge of the receptacle.
double edgeDistance(const Receptacle& r, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.polygon.size(); ++i)
    d = std::min(d, distanceToSegment(p, r.polygon[i], r.polygon[(i + 1) % r.polygon.size()]));
  return d;
}

std::string folderName(int k, const std::string& name) {
  std::string safe = name;
  for (char& c : safe)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return "push_" + std::to_string(k) + "_" + safe;
}

// Everything one tidy run shares between its pushes.
class Tidy {
 public:
  Tidy(const Scene& scene, const TidyRoom& room, const TidyOptions& opts, const std::filesystem::path& out)
      : scene_(scene), room_(room), opts_(opts), out_(out) {
    const std::string sensing = opts.sensing.empty() ? scene.sim.sensing : opts.sensing;
    checkTidySensing(sensing);
    for (std::size_t i = 0; i < room.objects.size(); ++i)
      if (!room.objects[i].goal && !room.receptacle)
        throw InputError("tidy: object '" + room.objects[i].name + "' has no goal and the room no receptacle");
    world_ = makeTidyWorld(room, scene.sim.world, scene.sim.seed);
    sensing_ = makeTidySensing(sensing, scene, room, *world_);
    if (!opts.run.console.address.empty()) console_ = std::make_unique<Console>(opts.run.console, scene, room.map);
    const std::size_t n = room.objects.size();
    status_.assign(n, Status::Pending);
    clearings_.assign(n, 0);
    legs_.assign(n, 0);
    result_.objects.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      ObjectOutcome& o = result_.objects[i];
      o.name = room.objects[i].name;
      o.tag = room.objects[i].tag;
      o.mass_kg = room.objects[i].spec.mass;
      o.delivered_at_s = kNaN;
    }
    if (room.receptacle && !room.receptacle->takes_away) {
      double r = 0.0;
      for (const TidyObject& o : room.objects)
        if (!o.goal) r = std::max(r, o.radius());
      slots_ = receptacleSlots(*room.receptacle, r, opts.slot_gap);
      slot_taken_.assign(slots_.size(), false);
    }
    room_centre_ = room.map.origin.transformToWorld(Vec2(0.5 * room.map.widthMetres(), 0.5 * room.map.heightMetres()));
  }

  TidyResult run() {
    const double t0 = world_->time();
    while (!result_.runtime_fault && !result_.stopped_by_operator) {
      const int i = pick();
      if (i < 0) break;
      pushOne(i);
    }
    for (std::size_t i = 0; i < room_.objects.size(); ++i) {
      ObjectOutcome& o = result_.objects[i];
      o.path_m = world_->objectPath(static_cast<int>(i));
      o.final_position = world_->objectCentre(static_cast<int>(i));
      if (!o.delivered && o.reason.empty()) o.reason = result_.runtime_fault ? "run ended by a fault" : "not tried";
    }
    result_.time_s = world_->time() - t0;
    result_.robot_path_m = world_->robotPath();
    result_.robot_mass_kg = scene_.sim.world.robot_mass;
    result_.effort = interactionEffort(result_.robot_mass_kg, result_.robot_path_m, result_.objects);
    if (console_) {
      std::vector<Vec2> at;
      for (const ObjectOutcome& o : result_.objects) at.push_back(o.final_position);
      console_->showRoom(queueView(-1, at));
      console_->endRoom(tidySummaryJson(result_));
    }
    return result_;
  }

 private:
  // Where object j lies as the room is looked at again (tidy_sensing.hpp).
  Vec2 sensed(int j) { return sensing_->sensed(j); }

  std::optional<Vec2> goalOf(int i, const Vec2& at) const {
    const TidyObject& o = room_.objects[static_cast<std::size_t>(i)];
    if (o.goal) return *o.goal;
    if (room_.receptacle->takes_away) return room_.receptacle->centre();
    (void)at;
    const std::optional<int> s = deepestFreeSlot(slots_, slot_taken_, room_centre_);
    if (!s) return std::nullopt;
    return slots_[static_cast<std::size_t>(*s)];
  }

  // The next object: first those not yet tried, then those tried once.
  int pick() {
    if (continuing_ >= 0) {
      const int i = continuing_;
      continuing_ = -1;
      if (status_[static_cast<std::size_t>(i)] == Status::Pending) return i;
    }
    for (int tries = 0; tries < opts_.attempts; ++tries) {
      std::vector<TidyCandidate> c;
      for (std::size_t i = 0; i < status_.size(); ++i) {
        if (status_[i] != Status::Pending || result_.objects[i].attempts != tries) continue;
        const Vec2 at = world_->objectCentre(static_cast<int>(i));
        if (const auto g = goalOf(static_cast<int>(i), at)) c.push_back({static_cast<int>(i), at, *g});
        else giveUp(static_cast<int>(i), "no free place left in the receptacle");
      }
      if (!c.empty()) return nextToDeliver(world_->robotPose().position(), c);
    }
    return -1;
  }

  void giveUp(int i, const std::string& why) {
    status_[static_cast<std::size_t>(i)] = Status::GivenUp;
    result_.objects[static_cast<std::size_t>(i)].reason = why;
    spdlog::warn("tidy: {} not delivered: {}", room_.objects[static_cast<std::size_t>(i)].name, why);
  }

  void failed(int i, const std::string& why) {
    ObjectOutcome& o = result_.objects[static_cast<std::size_t>(i)];
    o.reason = why;
    if (o.attempts >= opts_.attempts) giveUp(i, why);
    else spdlog::info("tidy: {} skipped for now ({}); tried again later", o.name, why);
  }

  bool delivered(int i, const SessionResult& r, const Vec2& goal) const {
    const TidyObject& o = room_.objects[static_cast<std::size_t>(i)];
    if (o.goal || !room_.receptacle) return r.delivered;
    const Vec2 c = world_->objectCentre(i);
    (void)goal;
    return room_.receptacle->contains(c);
  }

  // Pushes object i to its goal, or (`aside`) out of another's way: then
  // it is no attempt of its own and never counts as delivered.
  void pushOne(int i, std::optional<Vec2> aside = std::nullopt) {
    const auto ui = static_cast<std::size_t>(i);
    const TidyObject& obj = room_.objects[ui];
    ObjectOutcome& out = result_.objects[ui];
    if (!aside) ++out.attempts;
    const Vec2 at = sensed(i);
    const std::optional<int> slot = aside || obj.goal || room_.receptacle->takes_away
                                        ? std::nullopt
                                        : deepestFreeSlot(slots_, slot_taken_, room_centre_);
    const Vec2 goal = aside ? *aside : *goalOf(i, at);
    if (!aside) out.goal = goal;

    // Every other object still in the room is an obstacle where it lies now.
    std::vector<MovingObstacle> others;
    for (int j = 0; j < world_->objectCount(); ++j)
      if (j != i && !world_->objectRemoved(j)) {
        MovingObstacle m;
        m.id = j;
        m.position = sensed(j);
        m.radius = world_->objectRadius(j);
        others.push_back(m);
      }
    const double clearance = 2.0 * scene_.planner.collision_margin;
    auto blocked = std::make_shared<OccupancyGrid>(
        mapWithObjects(room_.map, others, at, obj.radius(), opts_.obstacle_margin, clearance));
    std::optional<PlanInfo> plan;
    Vec2 target = goal;  // the goal, or the end of the push's first leg
    try {
      planning::Planner planner(*blocked, scene_.planner);
      planning::PlanResult whole = planner.plan(at, goal, obj.radius());
      const std::optional<std::size_t> leg =
          aside || legs_[ui] >= kMostLegs ? std::nullopt : firstLegEnd(whole.path, LegParams{});
      if (leg) {
        target = whole.path[*leg];
        whole = planUpTo(whole, *leg);
      }
      plan = planInfoOnMap(*blocked, std::move(whole), target, scene_.robot_radius, obj.radius(), scene_.corridor);
    } catch (const planning::Unreachable& e) {
      if (aside) return;
      // Other objects in the way: push the first of them aside, then choose again.
      if (clearings_[ui] < kMostClearings && clearWay(i, at, goal, others)) {
        ++clearings_[ui];
        --out.attempts;
        return;
      }
      failed(i, std::string("no corridor: ") + e.what());
      return;
    } catch (const InputError& e) {
      if (aside) return;
      failed(i, std::string("no corridor: ") + e.what());
      return;
    }
    const bool is_leg = (target - goal).norm() > 1e-9;
    const int k = pushes_++;
    spdlog::info("tidy: push {}: {}{} from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f}), {:.2f} m, around {} object(s)", k,
                 obj.name, aside ? " aside" : is_leg ? " (a leg)" : "", at.x(), at.y(), target.x(), target.y(),
                 plan->plan->path.length(), others.size());

    world_->setPushedObject(i);
    SessionParams sp;
    sp.goal = target;
    sp.robot_radius = scene_.robot_radius;
    sp.object_radius = obj.radius();
    sp.goal_tolerance = scene_.goal_tolerance;
    control::SkillParams skill = scene_.skill;
    if (is_leg) {
      // A leg's end is a waypoint, not a place: near it is enough.
      sp.goal_tolerance = std::max(sp.goal_tolerance, kLegTolerance);
      skill.goal_tolerance = kSkillStopFraction * sp.goal_tolerance;
    } else if (!aside && !obj.goal && room_.receptacle->takes_away) {
      // Anywhere well inside the receptacle counts: stop once the object's
      // centre is half-way from the centre to the nearest edge.
      sp.goal_tolerance = std::max(sp.goal_tolerance, 0.5 * edgeDistance(*room_.receptacle, goal));
      skill.goal_tolerance = kSkillStopFraction * sp.goal_tolerance;
    }
    // The skill's watchdog counts the object's progress along the path from
    // the first tick; in a room the robot first crosses it to the object:
    // twice that drive's time more before "no progress" or a timeout.
    const double travel_s = 2.0 * (world_->robotPose().position() - at).norm() / std::max(0.01, skill.v_max);
    skill.no_progress_window += travel_s;
    skill.timeout += travel_s;
    sp.stale_timeout = scene_.robot.safety.state_timeout;
    sp.monitor = scene_.monitor;
    sp.time_limit = scene_.sim.time_limit + travel_s;
    sp.log_states = false;
    const std::string controller_name = controllerName(scene_, opts_.run);
    auto controller = control::makeController(controller_name, skill);
    auto driver = worldDriver(*world_);
    robot_io::StopGuard guard({driver.get()});
    robot_io::SafetyLayer safety(*driver, scene_.robot.safety);
    StaticContactWatch contact(room_.map, scene_.robot_radius, obj.radius());
    const PlanInfo first = *plan;
    PushSession session(sp, [first](const Vec2&, const Vec2&, double) { return first; }, *controller, safety);
    TidyTrackRecorder tracks(result_.robot_track, out.track);
    session.addObserver(&tracks);
    if (console_) {
      // The room as this plan saw it; the one console watches every push.
      std::vector<Vec2> seen(room_.objects.size(), Vec2(kNaN, kNaN));
      seen[ui] = at;
      for (const MovingObstacle& m : others) seen[static_cast<std::size_t>(m.id)] = m.position;
      for (std::size_t j = 0; j < seen.size(); ++j)
        if (!isFinite(seen[j])) seen[j] = result_.objects[j].delivered ? result_.objects[j].goal : room_.objects[j].start.position();
      console_->showRoom(queueView(i, seen));
      session.addObserver(console_.get());
    }
    session.setReplan(replanOnMap(*blocked, scene_.planner, scene_.robot_radius, scene_.corridor,
                                  scene_.monitor.replan_inflation));
    std::unique_ptr<PushRun> run;
    RunOptions ro = opts_.run;
    ro.overlay_video = false;
    ro.console = {};  // the room's console_ instead, one for every push
    if (console_) {
      ro.customise = [this, &safety, previous = opts_.run.customise](SessionControl& c) {
        console_->bind(c, safety);
        if (previous) previous(c);
      };
    }
    if (opts_.push_outputs) {
      const std::filesystem::path dir = out_.string().empty() ? std::filesystem::path() : out_ / folderName(k, obj.name);
      std::filesystem::create_directories(dir);
      clearPushOutputs(dir);
      run = std::make_unique<PushRun>(ro, scene_, dir, scene_.sim.control_rate, WhenBehind::Wait);
      run->attach(session, safety, nullptr);
      session.addObserver(&contact);
    } else {
      for (SessionObserver* o : opts_.run.observers) session.addObserver(o);
      session.addObserver(&contact);
      SessionControl control;
      control.stop_requested = [] { return robot_io::StopGuard::stopRequested(); };
      if (console_) console_->bind(control, safety);
      session.setControl(control);
    }
    StateSource& source = sensing_->pushSource(k, i);
    travel(source, *driver, safety, *blocked, i, at, plan->plan->path, skill.v_max);
    const SessionResult r = session.run(source);
    out.push_time_s += r.time_s;
    out.corridor_violated = out.corridor_violated || r.corridor_violated;
    result_.corridor_violated = result_.corridor_violated || r.corridor_violated;
    if (contact.touched()) {
      ++out.static_violations;
      ++result_.static_violations;
      spdlog::info("tidy: push {} reached {:.3f} m into a wall or obstacle", k, contact.deepest());
    } else if (r.corridor_violated) {
      ++result_.edge_violations;
    }
    if (r.runtime_fault) {
      result_.runtime_fault = true;
      result_.fault = r.reason;
      return;
    }
    if (r.stopped_by_operator) {
      result_.stopped_by_operator = true;
      return;
    }
    if (aside) {
      spdlog::info("tidy: {} pushed aside ({}, {:.2f} m from the spot)", obj.name, r.end_state, r.final_error_m);
      return;
    }
    if (is_leg) {
      if (!r.delivered) {
        failed(i, "leg " + r.end_state + ": " + r.reason + fmt::format(" ({:.2f} m from its end)", r.final_error_m));
        return;
      }
      // At the leg's end: the next leg (planned from where it now lies) at once.
      --out.attempts;
      ++legs_[ui];
      continuing_ = i;
      return;
    }
    if (!delivered(i, r, goal)) {
      failed(i, "push " + r.end_state + ": " + r.reason + fmt::format(" ({:.2f} m from the goal)", r.final_error_m));
      return;
    }
    status_[ui] = Status::Delivered;
    out.delivered = true;
    out.reason.clear();
    out.order = result_.delivered++;
    out.delivered_at_s = world_->time();
    if (slot) slot_taken_[static_cast<std::size_t>(*slot)] = true;
    if (!obj.goal && room_.receptacle->takes_away) world_->removeObject(i);
    spdlog::info("tidy: {} delivered ({} of {}) at t={:.1f} s", obj.name, result_.delivered, status_.size(),
                 world_->time());
  }

  // When object i has no corridor among the others but has one on the
  // static map: the first other object (along that way) whose disc stands
  // in it is pushed to a free spot beside the way, as far off it as both
  // radii and 0.35 m (further in steps of 0.25 m), on the side where a
  // corridor to it exists. False when the way is blocked by walls, or no
  // spot was found.
  bool clearWay(int i, const Vec2& at, const Vec2& goal, const std::vector<MovingObstacle>& others) {
    const double r_i = world_->objectRadius(i);
    Path way;
    try {
      planning::Planner planner(room_.map, scene_.planner);
      way = planner.plan(at, goal, r_i).path;
    } catch (const std::exception&) {
      return false;
    }
    auto nearest = [&way](const Vec2& p, std::size_t& index) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t n = 0; n < way.size(); ++n)
        if (const double d = (way[n] - p).norm(); d < best) best = d, index = n;
      return best;
    };
    const MovingObstacle* blocker = nullptr;
    std::size_t at_index = way.size();
    for (const MovingObstacle& o : others) {
      std::size_t n = 0;
      if (nearest(o.position, n) < o.radius + r_i + opts_.obstacle_margin && n < at_index) blocker = &o, at_index = n;
    }
    if (blocker == nullptr || way.size() < 2) return false;
    const std::size_t a = std::min(at_index, way.size() - 2);
    const Vec2 t = (way[a + 1] - way[a]).normalized();
    const Vec2 normal(-t.y(), t.x());
    const double keep = blocker->radius + r_i + 0.1;
    std::vector<MovingObstacle> rest;  // the room as the blocker's plan sees it: i included
    for (const MovingObstacle& o : others)
      if (o.id != blocker->id) rest.push_back(o);
    MovingObstacle self;
    self.id = i;
    self.position = at;
    self.radius = r_i;
    rest.push_back(self);
    const OccupancyGrid map = mapWithObjects(room_.map, rest, blocker->position, blocker->radius,
                                             opts_.obstacle_margin, 2.0 * scene_.planner.collision_margin);
    planning::Planner planner(map, scene_.planner);
    for (int step = 0; step < 5; ++step)
      for (const double side : {1.0, -1.0}) {
        const Vec2 spot = way[a] + side * (blocker->radius + r_i + 0.35 + 0.25 * step) * normal;
        std::size_t n = 0;
        if (nearest(spot, n) < keep) continue;
        try {
          planner.plan(blocker->position, spot, blocker->radius);
        } catch (const std::exception&) {
          continue;
        }
        spdlog::info("tidy: {} stands in the way of {}: pushed aside to ({:.2f}, {:.2f})",
                     room_.objects[static_cast<std::size_t>(blocker->id)].name,
                     room_.objects[static_cast<std::size_t>(i)].name, spot.x(), spot.y());
        pushOne(blocker->id, spot);
        ++result_.ways_cleared;
        return true;
      }
    return false;
  }

  // The robot's path from `from` to `to`; a robot that the last push left
  // closer to an obstacle (or a shoved object) than the planner admits
  // first steps straight out to the nearest point it admits (rings of
  // 0.1 m up to 0.5 m, 16 bearings each).
  static Path robotWay(planning::Planner& planner, const Vec2& from, const Vec2& to, double radius) {
    try {
      return planner.plan(from, to, radius).path;
    } catch (const InputError&) {
    }
    for (int ring = 1; ring <= 5; ++ring)
      for (int k = 0; k < 16; ++k) {
        const double a = k * kPi / 8.0;
        const Vec2 out = from + 0.1 * ring * Vec2(std::cos(a), std::sin(a));
        try {
          const Path rest = planner.plan(out, to, radius).path;
          std::vector<Vec2> pts{from};
          pts.insert(pts.end(), rest.points().begin(), rest.points().end());
          return Path(pts);
        } catch (const InputError&) {
        }
      }
    return planner.plan(from, to, radius).path;  // throws the planner's own reason
  }

  // The robot's way to a staging point behind object i (robot_travel.hpp),
  // planned for its disc on `blocked` with the object drawn in as well; no
  // travel when the robot is near already, or no such way exists (the
  // push's approach starts from wherever the robot is).
  void travel(StateSource& source, robot_io::Driver& driver, robot_io::SafetyLayer& safety,
              const OccupancyGrid& blocked, int i, const Vec2& at, const Path& object_path, double speed) {
    const double r_o = world_->objectRadius(i), r_r = scene_.robot_radius;
    MovingObstacle self;
    self.position = at;
    self.radius = r_o + 0.02;
    const OccupancyGrid map = withMoverDiscs(blocked, {self}, 0.0);
    if (!backOutIfWedged(source, driver, safety, map)) return;
    const Vec2 robot = world_->robotPose().position();
    if ((robot - at).norm() < r_o + r_r + 0.5 || object_path.size() < 2) return;
    Vec2 ahead = object_path.back();
    for (std::size_t k = 1; k < object_path.size(); ++k)
      if (object_path.arcLength(k) >= 0.3) {
        ahead = object_path[k];
        break;
      }
    const Vec2 u = (ahead - at).normalized();
    const Vec2 staging = at - (r_o + r_r + 0.15) * u;
    try {
      planning::Planner planner(map, scene_.planner);
      const Path way = robotWay(planner, robot, staging, r_r);
      TravelParams tp;
      tp.speed = speed;
      tp.stop_requested = [] { return robot_io::StopGuard::stopRequested(); };
      TickState st;
      const TravelResult t = travelAlong(source, safety, way, at, tp, st);
      if (!t.arrived) spdlog::info("tidy: the robot's way to {} ended early ({})", room_.objects[static_cast<std::size_t>(i)].name, t.reason);
      if (t.stopped) return;  // the latched stop stays: the session ends at once as stopped
      if (safety.stopped()) safety.clearStop();
    } catch (const planning::Unreachable& e) {
      spdlog::info("tidy: no way for the robot to {}: {}", room_.objects[static_cast<std::size_t>(i)].name, e.what());
    } catch (const InputError& e) {
      spdlog::info("tidy: no way for the robot to {}: {}", room_.objects[static_cast<std::size_t>(i)].name, e.what());
    }
  }

  // A robot the last push left wedged (bumper pressed, or closer to an
  // obstacle than the planner admits) backs out first (robot_backout.hpp);
  // without it every later push of the episode failed at once (box-delivery
  // divider seed 3: 1 of 10 delivered, each travel "stopped: bumper").
  // False when the operator's stop ended it (latched on `safety`).
  bool backOutIfWedged(StateSource& source, robot_io::Driver& driver, robot_io::SafetyLayer& safety,
                       const OccupancyGrid& map) {
    const BackoutParams bp = [] {
      BackoutParams p;
      p.stop_requested = [] { return robot_io::StopGuard::stopRequested(); };
      return p;
    }();
    const Vec2 robot = world_->robotPose().position();
    if (!robotWedged(map, robot, scene_.robot_radius, 0.5 * bp.clear, driver.bumper())) return true;
    TickState st;
    const BackoutResult b = backOut(source, driver, scene_.robot.safety, map, scene_.robot_radius, bp, st);
    ++result_.backouts;
    spdlog::info("tidy: the robot was wedged: backed out {:.2f} m{}", b.moved_m,
                 b.freed ? "" : " (" + b.reason + ")");
    if (b.stopped) {
      safety.stop("operator stop");
      return false;
    }
    if (safety.stopped()) safety.clearStop();
    return true;
  }

  const Scene& scene_;
  // The console's queue: every object where `at` says, `pushing` (or -1) now.
  std::vector<ui::RoomObjectView> queueView(int pushing, const std::vector<Vec2>& at) const {
    std::vector<TidyQueueEntry> entries;
    for (std::size_t j = 0; j < room_.objects.size(); ++j)
      entries.push_back({&result_.objects[j], room_.objects[j].radius(), at[j], status_[j] == Status::GivenUp});
    return tidyQueueView(entries, pushing);
  }

  const TidyRoom& room_;
  TidyOptions opts_;
  std::filesystem::path out_;
  std::unique_ptr<sim::World> world_;
  // Ctrl-C is taken for the whole run, the console's review after the last
  // push included (each push's own guard stops its driver); destroyed after
  // the console.
  robot_io::StopGuard run_guard_;
  std::unique_ptr<Console> console_;  ///< with --ui: one for the whole room
  std::unique_ptr<TidySensing> sensing_;  // after world_: it refers to the world
  static constexpr int kMostClearings = 2;  // ways cleared per object before it is skipped
  // Legs per object: a way round the divider has two or three turns; more
  // means the object goes round in circles.
  static constexpr int kMostLegs = 8;
  static constexpr double kLegTolerance = 0.25;  // m from a leg's end that ends it
  std::vector<int> legs_;
  int continuing_ = -1;  // the object whose next leg follows at once; -1 none
  std::vector<Status> status_;
  std::vector<int> clearings_;
  int pushes_ = 0;
  std::vector<Vec2> slots_;
  std::vector<bool> slot_taken_;
  Vec2 room_centre_ = Vec2::Zero();
  TidyResult result_;
};

}  // namespace

TidyResult runTidy(const Scene& scene, const TidyRoom& room, const TidyOptions& opts,
                   const std::filesystem::path& out_dir) {
  if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
  Tidy tidy(scene, room, opts, out_dir);
  TidyResult r = tidy.run();
  if (!out_dir.empty()) {
    writeTidyOutputs(r, out_dir);
    writeTidyFigure(r, room, out_dir);
  }
  std::string missing;
  for (const ObjectOutcome& o : r.objects)
    if (!o.delivered) missing += (missing.empty() ? "" : ", ") + o.name;
  spdlog::info("tidy: {} of {} delivered in {:.1f} s, robot path {:.1f} m, effort {:.3f}{}{}", r.delivered,
               r.objects.size(), r.time_s, r.robot_path_m, r.effort, missing.empty() ? "" : "; not delivered: ",
               missing);
  return r;
}

int exitCodeOf(const TidyResult& r) {
  if (r.runtime_fault) return kExitRuntimeFault;
  return r.delivered == static_cast<int>(r.objects.size()) ? kExitOk : kExitTaskFailed;
}

}  // namespace cp::pipeline
