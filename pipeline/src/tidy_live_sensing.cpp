#include "pipeline/tidy_live_sensing.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/errors.hpp"
#include "pipeline/battery_watch.hpp"
#include "pipeline/camera_state_source.hpp"
#include "pipeline/odometry_watch.hpp"
#include "pipeline/room_range_filter.hpp"
#include "pipeline/room_sighting.hpp"
#include "pipeline/tidy_room_camera.hpp"
#include "pipeline/tidy_take_away.hpp"
#include "pipeline/unseen_object.hpp"
#include "robot_io/odometry_plausibility.hpp"

namespace cp::pipeline {

namespace {

// s a look at the room may take before it gives up on what it has not seen
// (at the stream's 15-30 fps, 45-90 frames).
constexpr double kLookTime = 3.0;
// s: a sighting this old counts as one of now (a few frames of the stream,
// the camera's latency included).
constexpr double kFresh = 0.25;
// s between the looks at the other objects during a push: at V_max
// 0.15 m/s a shoved neighbour moves at most 0.15 m between two, the range
// filter's tolerance (collision monitor's object_tolerance).
constexpr double kGlance = 1.0;

// A state source whose every tick is watched: once `fault` names one, the
// robot is stopped, the fault logged, and the source ends with it (the
// session, the drive and the back-out then stop as on a dead input, and the
// session's result is a runtime fault: exit 3). `seen` gets every tick.
class WatchedSource : public StateSource {
 public:
  using Fault = std::function<std::optional<std::string>()>;
  using Seen = std::function<void(const TickState&)>;
  WatchedSource(StateSource& inner, robot_io::Driver& robot, Fault fault, Seen seen)
      : inner_(inner), robot_(robot), fault_(std::move(fault)), seen_(std::move(seen)) {}

  bool next(TickState& out) override {
    if (!reason_.empty()) return false;
    if (const auto f = fault_()) return fail(*f);
    if (!inner_.next(out)) return false;
    if (seen_) seen_(out);
    if (const auto f = fault_()) return fail(*f);
    return true;
  }
  std::string endReason() const override { return reason_.empty() ? inner_.endReason() : reason_; }
  std::optional<std::string> inputFault() const override {
    if (!reason_.empty()) return reason_;
    return inner_.inputFault();
  }
  std::optional<PerceptionCounts> perceptionCounts() const override { return inner_.perceptionCounts(); }

 private:
  bool fail(const std::string& why) {
    robot_.stop();  // first: the robot never waits for the report
    reason_ = why;
    spdlog::error("run: {}", why);
    return false;
  }

  StateSource& inner_;
  robot_io::Driver& robot_;
  Fault fault_;
  Seen seen_;
  std::string reason_;
};

// Every push's odometry plausibility (a fresh check per push: between two
// pushes the robot drives unobserved by any session) and the battery.
class LiveWatch : public SessionObserver {
 public:
  LiveWatch(robot_io::Driver& robot, const robot_io::PlausibilityParams& params)
      : robot_(robot), params_(params), battery_(robot) {}
  void restart() { odometry_ = std::make_unique<OdometryWatch>(params_, driverOdometryFeed(robot_)); }
  void onTick(const TickRecord& tick) override {
    if (odometry_) odometry_->onTick(tick);
    battery_.onTick(tick);
  }
  std::optional<std::string> fault() const {
    if (odometry_ && odometry_->fault()) return *odometry_->fault();
    return std::nullopt;
  }

 private:
  robot_io::Driver& robot_;
  robot_io::PlausibilityParams params_;
  BatteryWatch battery_;
  std::unique_ptr<OdometryWatch> odometry_;
};

}  // namespace

class LiveTidySensing::Impl {
 public:
  Impl(const Scene& scene, const TidyRoom& room, LiveTidyWorld& world, perception::FrameSource& frames,
       double wait_timeout, Recorder* recorder)
      : scene_(scene),
        room_(room),
        world_(world),
        frames_(frames),
        wait_timeout_(wait_timeout),
        recorder_(recorder),
        section_(roomOverheadCamera(scene, "run")),
        camera_(roomCameraSpec(section_)),
        sighting_(scene.tags, roomTagSpecs(room), camera_, scene.perception),
        watch_(world.robot(), robot_io::plausibilityFor(scene.robot.safety)) {}

  Vec2 sensed(int j) {
    if (!looked_) look();
    if (world_.objectRemoved(j)) return world_.objectCentre(j);
    const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
    if (!e.valid || e.age > kFresh) {
      const TidyObject& o = room_.objects[static_cast<std::size_t>(j)];
      const UnseenVerdict v = judgeUnseen({o.name, o.tag, o.radius(), world_.objectCentre(j)},
                                          world_.robotPose().position(), scene_.robot_radius, frames_.describe(),
                                          kLookTime, world_.time());
      if (!v.kept) throw RuntimeFault(v.message);
      spdlog::warn("{}", v.message);
    }
    return world_.objectCentre(j);
  }

  ~Impl() { finishGlance(); }

  StateSource& pushSource(int pushed) {
    finishGlance();
    filter_.reset();
    source_.reset();
    camera_source_.reset();
    tracker_.reset();
    if (!looked_) look();
    looked_ = false;  // the robot moves from here on: the next plan looks again
    tracker_ = pushedObjectTracker(scene_, room_, pushed, camera_, sighting_);
    camera_source_ = std::make_unique<CameraStateSource>(frames_, *tracker_, &world_.robot(), recorder_, cameraParams());
    watch_.restart();
    glanced_at_ = -1e300;
    source_ = std::make_unique<WatchedSource>(
        *camera_source_, world_.robot(), [this] { return fault(); },
        [this, pushed](const TickState& st) { onPushTick(st, pushed); });
    filter_ = std::make_unique<RoomRangeFilter>(
        *source_, [this, pushed] { return othersThan(pushed); }, scene_.robot_radius,
        scene_.monitor.object_tolerance);
    firstSight();
    return *filter_;
  }

  SessionObserver& watch() { return watch_; }

 private:
  CameraSourceParams cameraParams() const {
    CameraSourceParams csp;
    csp.latency = section_.latency;
    return csp;
  }

  // The last push's glance, if one is under way, ended and taken.
  void finishGlance() {
    if (glance_.valid()) takeGlance();
  }

  std::optional<std::string> fault() {
    if (auto f = world_.robotFault()) return f;
    return watch_.fault();
  }

  // Frames of the stream until every object still in the room and the
  // robot were seen in the latest of them (at most kLookTime); what was
  // seen goes to the world. The robot's pose comes from a tracker of its
  // own tag fused with the odometry, made afresh for each look (between
  // looks the robot drove on other trackers).
  void look() {
    finishGlance();
    std::unique_ptr<VisionTracker> robot_tracker = pushedObjectTracker(scene_, room_, 0, camera_, sighting_);
    CameraStateSource camera(frames_, *robot_tracker, &world_.robot(), recorder_, cameraParams());
    WatchedSource source(camera, world_.robot(), [this] { return fault(); }, nullptr);
    TickState st;
    const double t0 = monotonicNow();
    int used = 0;
    bool robot_seen = false;
    for (;;) {
      if (!source.next(st)) throw RuntimeFault("run: looking at the room: " + source.endReason());
      if (!st.frame.empty() && sighting_.look(st.frame, st.t - section_.latency)) ++used;
      if (st.robot_ok && st.robot_age < kFresh) {
        world_.robotSeen(st.robot);
        robot_seen = true;
      }
      seen_ = sighting_.at(st.t);
      if (used >= 2 && robot_seen && everyObjectFresh()) break;
      if (st.t - t0 > kLookTime) break;
    }
    if (used == 0)
      throw RuntimeFault("run: the overhead camera's frames (" + frames_.describe() +
                         ") could not be used for " + fmt::format("{:.1f}", kLookTime) +
                         " s (no camera pose over the floor: no anchors seen)");
    std::string line;
    for (int j = 0; j < world_.objectCount(); ++j) {
      if (world_.objectRemoved(j)) continue;
      const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
      const std::string& name = room_.objects[static_cast<std::size_t>(j)].name;
      if (e.valid && e.age <= kFresh) {
        world_.objectSeen(j, e.position);
        line += fmt::format(" {} ({:.3f}, {:.3f})", name, e.position.x(), e.position.y());
      } else if (takenAwayWhenDelivered(room_, j) && e.valid && insideReceptacle(room_, j, e.position)) {
        // Last seen inside a receptacle that takes objects away: taken.
        world_.removeObject(j);
        line += fmt::format(" {} taken away", name);
      } else {
        line += fmt::format(" {} unseen", name);
      }
    }
    const Pose2 r = world_.robotPose();
    spdlog::info("run: the room seen at t={:.1f} s ({} frames):{}; robot {}({:.3f}, {:.3f})", world_.time(), used,
                 line, robot_seen ? "" : "not seen, last at ", r.x, r.y);
    looked_ = true;
  }

  bool everyObjectFresh() const {
    for (int j = 0; j < world_.objectCount(); ++j) {
      if (world_.objectRemoved(j)) continue;
      const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
      if (!e.valid || e.age > kFresh) return false;
    }
    return true;
  }

  // A push's tick: the robot and the pushed object where its tracker has
  // them, and every kGlance s the other objects from that tick's frame. The
  // glance (the whole frame searched at full resolution) runs beside the
  // loop: on the loop it held the commands up past the REST driver's 0.5 s
  // command watchdog once a second (the shared 2-core machine, every push of
  // the three-object room); its result is taken at a later tick.
  void onPushTick(const TickState& st, int pushed) {
    if (st.robot_ok && st.robot_age < kFresh) world_.robotSeen(st.robot);
    if (st.object_ok && st.object_age < kFresh) world_.objectSeen(pushed, st.object);
    if (glance_.valid()) {
      if (glance_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
      takeGlance();
    }
    if (st.frame.empty() || st.t - glanced_at_ < kGlance) return;
    glanced_at_ = st.t;
    glance_pushed_ = pushed;
    glance_ = std::async(std::launch::async, [this, frame = st.frame.clone(), t = st.t] {
      std::optional<std::vector<perception::RoomObjectEstimate>> seen;
      if (sighting_.look(frame, t - section_.latency)) seen = sighting_.at(t);
      return seen;
    });
  }

  // The glance under way ends (waited for); what it saw of the objects
  // other than the one its push pushed goes to the world.
  void takeGlance() {
    const int pushed = glance_pushed_;
    if (!glance_.valid()) return;
    const auto seen = glance_.get();
    if (!seen) return;
    seen_ = *seen;
    for (int j = 0; j < world_.objectCount(); ++j) {
      const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
      if (j != pushed && !world_.objectRemoved(j) && e.valid && e.age <= kFresh) world_.objectSeen(j, e.position);
    }
  }

  // Every object still in the room but `pushed`, where it was last seen.
  std::vector<MovingObstacle> othersThan(int pushed) const {
    std::vector<MovingObstacle> discs;
    for (int j = 0; j < world_.objectCount(); ++j) {
      if (j == pushed || world_.objectRemoved(j)) continue;
      MovingObstacle m;
      m.id = j;
      m.position = world_.objectCentre(j);
      m.radius = world_.objectRadius(j);
      discs.push_back(m);
    }
    return discs;
  }

  // The push's tracker has seen nothing yet: the robot at rest, the stream
  // runs until it has a fix of the robot and the object (at most the run's
  // wait), so that the drive to the object starts from where the robot is.
  void firstSight() {
    TickState st;
    const double t0 = monotonicNow();
    while (monotonicNow() - t0 < wait_timeout_ && source_->next(st) && !(st.robot_ok && st.object_ok)) {
    }
  }

  const Scene& scene_;
  const TidyRoom& room_;
  LiveTidyWorld& world_;
  perception::FrameSource& frames_;
  double wait_timeout_;
  Recorder* recorder_;
  const CameraSection& section_;
  OverheadCameraSpec camera_;
  RoomSighting sighting_;
  LiveWatch watch_;
  bool looked_ = false;
  double glanced_at_ = -1e300;
  std::vector<perception::RoomObjectEstimate> seen_;
  std::future<std::optional<std::vector<perception::RoomObjectEstimate>>> glance_;
  int glance_pushed_ = -1;  ///< the object the push of the glance under way pushes
  std::unique_ptr<VisionTracker> tracker_;
  std::unique_ptr<CameraStateSource> camera_source_;
  std::unique_ptr<WatchedSource> source_;
  std::unique_ptr<RoomRangeFilter> filter_;
};

LiveTidySensing::LiveTidySensing(const Scene& scene, const TidyRoom& room, LiveTidyWorld& world,
                                 perception::FrameSource& frames, double wait_timeout, Recorder* recorder)
    : impl_(std::make_unique<Impl>(scene, room, world, frames, wait_timeout, recorder)) {}

LiveTidySensing::~LiveTidySensing() = default;

Vec2 LiveTidySensing::sensed(int j) { return impl_->sensed(j); }

StateSource& LiveTidySensing::pushSource(int k, int pushed) {
  (void)k;
  return impl_->pushSource(pushed);
}

SessionObserver& LiveTidySensing::watch() { return impl_->watch(); }

}  // namespace cp::pipeline
