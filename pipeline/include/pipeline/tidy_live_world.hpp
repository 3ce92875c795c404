#pragma once
// The live room a tidy run tidies (`run` on a scene with `objects:`): the
// robot over REST and the objects as the overhead camera sees them, behind
// the TidyWorld interface (the simulated room is tidy_sim_world.hpp).
//
// One link to the robot and one dead-man switch for the whole run, as `run`
// has for one push: each push's driver() forwards to that link; the robot
// is stopped when the world is destroyed (every exit path, a thrown fault
// included), the switch disarmed only once a zero was delivered, and should
// the process die its supervisor sends the robot zeros. The clock is the
// monotonic one. Where the objects and the robot lie is what the live
// sensing (tidy_live_sensing.hpp) last saw of them: the world holds no
// truth, and never asks the simulator for any.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/scene.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_world.hpp"
#include "robot_io/dead_man_switch.hpp"
#include "robot_io/stop_guard.hpp"

namespace cp::pipeline {

class LiveTidyWorld : public TidyWorld {
 public:
  /// The scene's robot (robot.driver robotino_rest, else InputError naming
  /// robot.driver) with its link and dead-man switch; `room` must outlive it.
  LiveTidyWorld(const Scene& scene, const TidyRoom& room);
  /// Stops the robot and waits for the zero to be delivered; disarms the
  /// switch only then (otherwise its supervisor sends zeros too).
  ~LiveTidyWorld() override;
  LiveTidyWorld(const LiveTidyWorld&) = delete;
  LiveTidyWorld& operator=(const LiveTidyWorld&) = delete;

  double time() const override;  ///< s on the monotonic clock since the world was made
  int objectCount() const override;
  double objectRadius(int i) const override;  ///< the room's
  Vec2 objectCentre(int i) const override;    ///< where it was last seen (its start before that)
  double objectPath(int i) const override;    ///< m between its sightings, steps under 1 cm left out
  bool objectRemoved(int i) const override;
  void removeObject(int i) override;  ///< only marks it: the receptacle at the robot's end takes it away
  void setPushedObject(int i) override;
  Pose2 robotPose() const override;   ///< the camera and odometry's last estimate (its start before that)
  double robotPath() const override;  ///< m between those estimates, steps under 1 cm left out
  std::unique_ptr<robot_io::Driver> driver() override;  ///< forwards to the one link

  /// What the sensing saw: object i at `centre`, the robot at `pose`.
  void objectSeen(int i, const Vec2& centre);
  void robotSeen(const Pose2& pose);
  int pushedObject() const { return pushed_; }
  /// The one link (the sensing's odometry, distance sensors and bumper).
  robot_io::Driver& robot() { return *link_; }
  /// A fault of the robot's side, checked every tick: the link failed
  /// (robot unreachable), or the dead-man switch's supervisor was lost.
  std::optional<std::string> robotFault();

 private:
  // A path summed over sightings: a step counts once it reaches kStep from
  // the last point counted, so that a sighting's jitter (about 1 mm,
  // measured on the rendered camera) adds nothing while the thing rests.
  struct Track {
    Vec2 at = Vec2::Zero(), counted = Vec2::Zero();
    double path = 0.0;
    void seen(const Vec2& p);
  };
  static constexpr double kStep = 0.01;  // m

  const Scene& scene_;
  const TidyRoom& room_;
  double t0_ = 0.0;
  std::unique_ptr<robot_io::DeadManSwitch> deadman_;
  std::unique_ptr<robot_io::Driver> link_;
  std::unique_ptr<robot_io::StopGuard> guard_;  ///< Ctrl-C, SIGTERM, std::terminate stop the link
  std::vector<Track> objects_;
  std::vector<bool> removed_;
  Track robot_;
  double robot_yaw_ = 0.0;
  int pushed_ = 0;
};

}  // namespace cp::pipeline
