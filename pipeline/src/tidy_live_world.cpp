#include "pipeline/tidy_live_world.hpp"

#include <spdlog/spdlog.h>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "robot_io/robotino_rest.hpp"

namespace cp::pipeline {

namespace {

// A push's driver: the run's one link, which outlives it. Stopping it (the
// push's own stop guard, the safety layer) stops the robot; destroying it
// leaves the link up for the next push.
class ForwardingDriver : public robot_io::Driver {
 public:
  explicit ForwardingDriver(robot_io::Driver& link) : link_(link) {}
  void sendVelocity(const Twist2& cmd) override { link_.sendVelocity(cmd); }
  void stop() override { link_.stop(); }
  bool stopAndWait(double timeout_s) override { return link_.stopAndWait(timeout_s); }
  std::optional<robot_io::Odometry> odometry() override { return link_.odometry(); }
  bool bumper() override { return link_.bumper(); }
  robot_io::RangeScan rangeScan() override { return link_.rangeScan(); }
  std::optional<robot_io::PowerState> power() override { return link_.power(); }
  robot_io::ConnectionState state() const override { return link_.state(); }
  std::string lastError() const override { return link_.lastError(); }

 private:
  robot_io::Driver& link_;
};

}  // namespace

void LiveTidyWorld::Track::seen(const Vec2& p) {
  at = p;
  const double step = (p - counted).norm();
  if (step >= kStep) {
    path += step;
    counted = p;
  }
}

LiveTidyWorld::LiveTidyWorld(const Scene& scene, const TidyRoom& room)
    : scene_(scene), room_(room), t0_(monotonicNow()) {
  if (scene.robot.driver != "robotino_rest")
    throw InputError(scene.file.string() + ": robot.driver: '" + scene.robot.driver +
                     "': a room is tidied live over REST only (robotino_rest, or --robot-url URL)");
  for (const TidyObject& o : room.objects) {
    Track t;
    t.at = t.counted = o.start.position();
    objects_.push_back(t);
  }
  removed_.assign(room.objects.size(), false);
  robot_.at = robot_.counted = room.robot_start.position();
  robot_yaw_ = room.robot_start.yaw;
  // The dead-man switch before the link, and outliving it: should this
  // process die, its supervisor still sends the robot zeros.
  deadman_ = robot_io::armDeadManSwitch(scene.robot.rest);
  link_ = robot_io::makeRobotinoRest(scene.robot.rest);
  guard_ = std::make_unique<robot_io::StopGuard>(std::initializer_list<robot_io::Driver*>{link_.get()});
}

LiveTidyWorld::~LiveTidyWorld() {
  const bool stopped = link_->stopAndWait(scene_.robot.rest.request_timeout + 0.1);
  if (stopped) deadman_->disarm();
  else spdlog::error("run: no zero command acknowledged by the robot; its dead-man switch sends zeros");
  guard_.reset();
}

double LiveTidyWorld::time() const { return monotonicNow() - t0_; }
int LiveTidyWorld::objectCount() const { return static_cast<int>(room_.objects.size()); }
double LiveTidyWorld::objectRadius(int i) const { return room_.objects.at(static_cast<std::size_t>(i)).radius(); }
Vec2 LiveTidyWorld::objectCentre(int i) const { return objects_.at(static_cast<std::size_t>(i)).at; }
double LiveTidyWorld::objectPath(int i) const { return objects_.at(static_cast<std::size_t>(i)).path; }
bool LiveTidyWorld::objectRemoved(int i) const { return removed_.at(static_cast<std::size_t>(i)); }
void LiveTidyWorld::removeObject(int i) { removed_.at(static_cast<std::size_t>(i)) = true; }
void LiveTidyWorld::setPushedObject(int i) { pushed_ = i; }
Pose2 LiveTidyWorld::robotPose() const { return Pose2{robot_.at.x(), robot_.at.y(), robot_yaw_}; }
double LiveTidyWorld::robotPath() const { return robot_.path; }

std::unique_ptr<robot_io::Driver> LiveTidyWorld::driver() { return std::make_unique<ForwardingDriver>(*link_); }

void LiveTidyWorld::objectSeen(int i, const Vec2& centre) { objects_.at(static_cast<std::size_t>(i)).seen(centre); }

void LiveTidyWorld::robotSeen(const Pose2& pose) {
  robot_.seen(pose.position());
  robot_yaw_ = pose.yaw;
}

std::optional<std::string> LiveTidyWorld::robotFault() {
  if (link_->state() == robot_io::ConnectionState::Failed) return "robot unreachable: " + link_->lastError();
  // A lost supervisor could zero nothing should we die: stop now (exit 3).
  return deadman_->check();
}

}  // namespace cp::pipeline
