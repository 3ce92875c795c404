#include "pipeline/tidy_vision_sensing.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "pipeline/room_range_filter.hpp"
#include "pipeline/room_sighting.hpp"
#include "pipeline/sim_scene.hpp"
#include "pipeline/sim_state_source.hpp"
#include "pipeline/tidy_room_camera.hpp"
#include "pipeline/vision_tracker.hpp"
#include "sim/overhead_renderer.hpp"

namespace cp::pipeline {

namespace {

// The room's tags as the renderer draws them: each object's own tag
// (by its index in the world), every one on its object's own top face, the
// pushed one's too (so an object's tag plane does not change height when it
// becomes the pushed one).
sim::RenderScene roomRenderScene(const Scene& scene, const TidyRoom& room) {
  sim::RenderScene rs = renderSceneOf(scene.tags);
  rs.object_tag.height = 0.0;  // <= 0: the object's own height
  for (const TidyObject& o : room.objects) rs.room_tag_ids.push_back(o.tag);
  return rs;
}

class VisionSensing : public TidySensing {
 public:
  VisionSensing(const Scene& scene, const TidyRoom& room, sim::World& world)
      : scene_(scene),
        room_(room),
        world_(world),
        camera_section_(roomOverheadCamera(scene, "--sensing: vision")),
        camera_(roomCameraSpec(camera_section_)),
        renderer_(camera_.intrinsics, camera_section_.simulatedPose(), roomRenderScene(scene, room), scene.sim.render),
        sighting_(scene.tags, roomTagSpecs(room), camera_, scene.perception) {
    renderer_.setMap(world.map());
    checkInView();
  }

  Vec2 sensed(int j) override {
    look();
    const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
    // Seen in this very frame, or not at all: an old fix is where the
    // object was, not where it is.
    if (!e.valid || e.age > 1e-9)
      throw RuntimeFault("tidy: object '" + room_.objects[static_cast<std::size_t>(j)].name + "' (tag " +
                         std::to_string(room_.objects[static_cast<std::size_t>(j)].tag) +
                         ") not seen by the overhead camera at t=" + fmtTime(world_.time()));
    return e.position;
  }

  StateSource& pushSource(int k, int pushed) override {
    (void)k;
    filter_.reset();
    source_.reset();
    tracker_.reset();
    look();
    // The push's tracker follows the pushed object's own tag on its top.
    tracker_ = pushedObjectTracker(scene_, room_, pushed, camera_, sighting_);
    // Its background (footprint, movers): the room without the robot and the
    // pushed object, every other object in it, so that they are not taken
    // for movers.
    tracker_->setBackground(backgroundWithout(pushed));
    const double dt = 1.0 / scene_.sim.control_rate;
    source_ = std::make_unique<SimStateSource>(world_, dt, &renderer_, nullptr, *tracker_);
    // The overhead camera's own latency and rate (the scene's first fixed
    // camera may be another).
    source_->setFixedTiming(0, camera_section_.latency, camera_section_.sim.fps);
    // The other objects where the camera sees them: as before the push's
    // plan, looked at again every kGlance s of the push (a shoved neighbour
    // moves; the noise model's discs follow the truth every tick).
    filter_ = std::make_unique<RoomRangeFilter>(
        *source_,
        [this, pushed] {
          if (world_.time() - looked_at_ >= kGlance - 1e-9) see(world_.time());
          return othersThan(pushed);
        },
        scene_.robot_radius, scene_.monitor.object_tolerance);
    firstSight();
    return *filter_;
  }

 private:
  static std::string fmtTime(double t) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f s", t);
    return b;
  }

  // Every object must start where the camera sees it (its tag's centre at
  // least a tag's width inside the image): else the first look would fail
  // at run time for what the scene says (the benchmark's 10 m room under the
  // embedded scene's camera, which sees about 9 x 5 m of it).
  void checkInView() const {
    const double w = camera_.intrinsics.width, h = camera_.intrinsics.height;
    for (const TidyObject& o : room_.objects) {
      const Eigen::Vector3d top(o.start.x, o.start.y, o.spec.height);
      cv::Point2d px;
      bool seen = renderer_.project(top, px);
      if (seen) {
        // A tag's width in pixels there, from a point beside it.
        cv::Point2d beside;
        const bool b = renderer_.project(top + Eigen::Vector3d(scene_.tags.object.size, 0.0, 0.0), beside);
        const double margin = b ? std::hypot(beside.x - px.x, beside.y - px.y) : 0.0;
        seen = b && px.x >= margin && px.y >= margin && px.x < w - margin && px.y < h - margin;
      }
      if (!seen)
        throw InputError("--sensing: vision: object '" + o.name + "' starts at (" + fmtMetres(o.start.x) + ", " +
                         fmtMetres(o.start.y) + ") outside the view of " + scene_.file.string() +
                         "'s overhead camera");
    }
  }

  static std::string fmtMetres(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
  }

  // The push's tracker has seen nothing yet: the robot at rest, the camera
  // runs until it has a fix of the robot and the object (its first frame
  // arrives after the camera's latency), at most kFirstSight s, so that the
  // first tick the tidy run reads is one with estimates, as with the noise
  // model. Without it the robot's back-out out of a wedge read the robot at
  // the origin on its first tick and gave up at once (its 0.6 m exceeded).
  void firstSight() {
    world_.setCommand(Twist2{});
    TickState st;
    const double t0 = world_.time();
    while (source_->next(st) && !(st.robot_ok && st.object_ok) && world_.time() - t0 < kFirstSight) {
    }
  }

  // Renders the world as it is now and reads every object from that frame,
  // once per instant (a plan asks for every object at the same time).
  void look() {
    const double now = world_.time();
    if (now == looked_at_) return;
    if (!see(now))
      throw RuntimeFault("tidy: the overhead camera's frame at t=" + fmtTime(now) +
                         " could not be used (no camera pose over the floor: no anchors seen)");
    std::string line;
    for (int j = 0; j < world_.objectCount(); ++j) {
      if (world_.objectRemoved(j)) continue;
      const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
      char b[96];
      if (e.valid && e.age <= 1e-9)
        std::snprintf(b, sizeof b, " %s %.3f m", room_.objects[static_cast<std::size_t>(j)].name.c_str(),
                      (e.position - world_.objectCentre(j)).norm());
      else
        std::snprintf(b, sizeof b, " %s unseen", room_.objects[static_cast<std::size_t>(j)].name.c_str());
      line += b;
    }
    spdlog::info("tidy: the room seen at t={:.1f} s, off the truth by:{}", now, line);
  }

  // One frame of the world at `now` into the sighting; false when it placed
  // nobody (an object hidden in it keeps its last fix).
  bool see(double now) {
    looked_at_ = now;
    const bool used = sighting_.look(renderer_.render(world_), now);
    seen_ = sighting_.at(now);
    return used;
  }

  // Every object still in the room but `pushed`, where it was last seen.
  std::vector<MovingObstacle> othersThan(int pushed) const {
    std::vector<MovingObstacle> discs;
    for (int j = 0; j < world_.objectCount(); ++j) {
      const perception::RoomObjectEstimate& e = seen_.at(static_cast<std::size_t>(j));
      if (j == pushed || world_.objectRemoved(j) || !e.valid) continue;
      MovingObstacle m;
      m.id = j;
      m.position = e.position;
      m.radius = e.radius;
      discs.push_back(m);
    }
    return discs;
  }

  // The overhead view of the room with every object in it but `pushed` (and
  // those taken away), and no robot: a world of its own holding the others
  // where they lie now, rendered by the same camera.
  cv::Mat backgroundWithout(int pushed) {
    std::vector<int> others;
    for (int j = 0; j < world_.objectCount(); ++j)
      if (j != pushed && !world_.objectRemoved(j)) others.push_back(j);
    if (others.empty()) return renderer_.renderBackground();
    // Every object first far outside the room, apart (so none overlaps
    // another or the robot as they are added), then the others moved to
    // where they lie; the robot stays out there, out of the camera's view.
    const auto far = [](int j) { return Pose2{-1000.0 - 10.0 * j, -1000.0, 0.0}; };
    sim::World bg(world_.params(), world_.object(0), world_.map(), Pose2{-1000.0, -1100.0, 0.0}, far(0), 1);
    for (int j = 1; j < world_.objectCount(); ++j) bg.addObject(world_.object(j), far(j));
    for (const int j : others) {
      bg.setPushedObject(j);
      bg.setObjectPose(world_.objectPose(j));
    }
    for (int j = 0; j < world_.objectCount(); ++j)
      if (std::find(others.begin(), others.end(), j) == others.end()) bg.removeObject(j);
    // The renderer draws its world's pushed object whether taken away or
    // not: one of the others.
    bg.setPushedObject(others.back());
    return renderer_.render(bg);
  }

  const Scene& scene_;
  const TidyRoom& room_;
  sim::World& world_;
  const CameraSection& camera_section_;
  OverheadCameraSpec camera_;
  sim::OverheadRenderer renderer_;
  RoomSighting sighting_;
  double looked_at_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<perception::RoomObjectEstimate> seen_;
  std::unique_ptr<VisionTracker> tracker_;
  std::unique_ptr<SimStateSource> source_;
  std::unique_ptr<RoomRangeFilter> filter_;
  static constexpr double kFirstSight = 2.0;  // s
  // s between the looks at the room during a push: at V_max 0.15 m/s a
  // shoved neighbour moves at most 0.15 m between two, the range filter's
  // tolerance (collision monitor's object_tolerance).
  static constexpr double kGlance = 1.0;
};

}  // namespace

std::unique_ptr<TidySensing> makeVisionTidySensing(const Scene& scene, const TidyRoom& room, sim::World& world) {
  return std::make_unique<VisionSensing>(scene, room, world);
}

}  // namespace cp::pipeline
