#pragma once
// Tidying a room: every object delivered, one after another, each push an
// ordinary PushSession on the room's world (tidy_world.hpp; the simulated
// one in lockstep, tidy_sim_world.hpp). Before each push the next object is
// chosen (tidy_book.hpp, tidy_order.hpp) from where every object lies now,
// its goal assigned (its own, the receptacle's centre when delivered objects
// are taken away, else the receptacle's deepest free slot), and its corridor
// planned on the map with every other object drawn in as an obstacle
// (tidy_push_plan.hpp, tidy_obstacles.hpp); the push itself is
// tidy_push.hpp. An object without a corridor, or whose push fails, is
// skipped and tried once more after the others; what is still not
// delivered then is reported.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/push_run.hpp"
#include "pipeline/scene.hpp"
#include "pipeline/tidy_room.hpp"

namespace cp::pipeline {

struct TidyOptions {
  RunOptions run;            ///< controller and further observers (per push)
  std::string sensing;       ///< noisy | perfect; empty: the scene's sim.sensing
  /// m added to every other object's radius on the planning map: the
  /// corridor keeps this far off them.
  double obstacle_margin = 0.05;
  double slot_gap = 0.06;    ///< m between neighbouring slots of a receptacle that keeps its objects
  int attempts = 2;          ///< tries per object (the second after every other object had its turn)
  /// Each push's own outputs (telemetry.csv, summary.json, figures) in
  /// push_<k>_<name>/ of the output folder; off: only the room's.
  bool push_outputs = true;
  /// A RuntimeFault thrown during an object's turn (a look at the room
  /// that misses an object) stops the robot and ends the run as a runtime
  /// fault with its outputs written (live: the room's summary.json says
  /// what was delivered before); off: it propagates out of the run.
  bool look_faults_in_result = false;
  /// The robot's driver as the console's Robot panel names it (live: the
  /// scene's robot.driver); the panel shows the link of the whole run.
  std::string robot_kind = "simulated";
};

struct ObjectOutcome {
  std::string name;
  int tag = 0;
  bool delivered = false;
  int attempts = 0;
  int order = -1;              ///< 0-based position in the delivery order; -1 undelivered
  double delivered_at_s = 0.0; ///< s since the tidy run began (NaN undelivered)
  double push_time_s = 0.0;    ///< s of push over every attempt
  double path_m = 0.0;         ///< m the object travelled (the effort's l_i)
  double mass_kg = 0.0;
  Vec2 goal = Vec2::Zero();    ///< the last goal it was pushed to
  Vec2 final_position = Vec2::Zero();
  bool corridor_violated = false;
  /// Its pushes whose robot disc or footprint reached into a wall, a
  /// column or the divider (static_contact.hpp), and the same judged on
  /// its bounding circle instead of its footprint.
  int static_violations = 0, static_violations_circle = 0;
  /// Delivered by another's push: shoved into a receptacle that takes
  /// objects away and taken there (no push of its own; tidy_book.hpp).
  bool shoved_in = false;
  std::string reason;          ///< why it was not delivered
  /// Where it was seen during its pushes (tidy_tracks.hpp; NaN between pushes).
  std::vector<Vec2> track;
};

struct TidyResult {
  std::vector<ObjectOutcome> objects;  ///< in the room's order
  int delivered = 0;
  double time_s = 0.0;         ///< s of simulated time, the whole run
  double robot_path_m = 0.0;
  /// Where the robot was seen during the pushes (NaN between pushes).
  std::vector<Vec2> robot_track;
  double robot_mass_kg = 0.0;
  /// m0 l0 / (m0 l0 + sum_i m_i l_i): robot mass x path over that plus
  /// every object's mass x path (1: nothing moved but the robot).
  double effort = 1.0;
  bool corridor_violated = false;
  /// Pushes whose robot disc or object footprint reached into a static
  /// obstacle (a wall, a column, the divider; static_contact.hpp), and
  /// pushes the judge found violated without that (a disc only past the
  /// corridor's edge in open floor, or against another object).
  int static_violations = 0, edge_violations = 0;
  /// The static violations judged on the object's bounding circle instead
  /// of its footprint (the circle exceeds a square by up to 0.21 x its side).
  int static_violations_circle = 0;
  int backouts = 0;            ///< times the robot backed out of a wedge (robot_backout.hpp)
  int ways_cleared = 0;        ///< objects pushed aside out of another's way
  bool runtime_fault = false;
  std::string fault;
  bool stopped_by_operator = false;
};

/// Tidies `room` in the simulator with the scene's robot, controller,
/// planner, corridor and simulation settings (the scene's own goal and
/// object are not used). Writes summary.json, tidy.csv and room.png into `out_dir`
/// (and each push's outputs unless turned off). The robot is stopped when
/// it returns or throws.
TidyResult runTidy(const Scene& scene, const TidyRoom& room, const TidyOptions& opts,
                   const std::filesystem::path& out_dir);

/// The same in any world: `world` (whose object i is the room's object i)
/// as `sensing` sees it; both must outlive the call. The scene's
/// sim.world.robot_mass is the effort's robot mass.
class TidyWorld;
class TidySensing;
TidyResult runTidyIn(TidyWorld& world, TidySensing& sensing, const Scene& scene, const TidyRoom& room,
                     const TidyOptions& opts, const std::filesystem::path& out_dir);

/// InputError naming the first object with no goal of its own in a room
/// without a receptacle.
void checkTidyGoals(const TidyRoom& room);

/// 0 every object delivered, 1 some not (the log names them), 3 runtime fault.
int exitCodeOf(const TidyResult& r);

}  // namespace cp::pipeline
