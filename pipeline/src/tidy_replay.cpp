#include "pipeline/tidy_replay.hpp"

#include <spdlog/spdlog.h>

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "pipeline/replay_state_source.hpp"
#include "pipeline/room_sighting.hpp"
#include "pipeline/tidy_room.hpp"
#include "pipeline/tidy_room_camera.hpp"

namespace cp::pipeline {

namespace {

// s of the recording between two looks at every object: the live run's
// glance during a push (tidy_live_sensing.cpp); a look searches the whole
// frame at full resolution, too slow for every frame.
constexpr double kLookEvery = 1.0;
// s: a sighting this old counts as one of the look's moment (the live run's).
constexpr double kFresh = 0.25;

// What replay saw of one object over the recording.
struct ObjectSeen {
  int looks = 0;  ///< looks at the room that saw it
  Vec2 first = Vec2::Zero(), last = Vec2::Zero();
};

}  // namespace

int runRoomReplay(const Scene& scene, const ReplayOptions& opts, const std::filesystem::path& out_dir) {
  const TidyRoom room = tidyRoomOfScene(scene);
  const CameraSection& section = roomOverheadCamera(scene, "replay");
  const OverheadCameraSpec camera = roomCameraSpec(section);
  RecordingInput input = openRecording(scene, opts.video, opts.odometry);
  RoomSighting sighting(scene.tags, roomTagSpecs(room), camera, scene.perception);
  // The robot's tag fused with the odometry, as each look of the live run had it.
  std::unique_ptr<VisionTracker> tracker = pushedObjectTracker(scene, room, 0, camera, sighting);
  const std::string what = input.describe;
  ReplayStateSource source(std::move(input.cameras), *tracker, std::move(input.odometry), input.clock);
  spdlog::info("replay: a room of {} object(s): {} (odometry: {}); the room's perception only: the pushes are "
               "not replayed (a room recording holds no push's plan; each push's outputs are the run's "
               "push_<k>_<name>/)",
               room.objects.size(), what, input.odometry_file.empty() ? "none" : input.odometry_file.string());

  std::ostringstream csv;
  csv << std::fixed << std::setprecision(6);  // t as the recording's stamps (monotonic, large), metres to the micron
  csv << "t,robot_seen,robot_x,robot_y,robot_yaw";
  for (const TidyObject& o : room.objects) csv << ',' << o.name << "_x," << o.name << "_y";
  csv << '\n';
  std::vector<ObjectSeen> seen(room.objects.size());
  int looks = 0;
  // A look at the room in the tick's frame: a row of room_replay.csv.
  auto lookAt = [&](const TickState& at, bool robot) {
    if (!sighting.look(at.frame, at.t - section.latency)) return;
    ++looks;
    csv << at.t << ',' << (robot ? 1 : 0) << ',';
    if (robot) csv << at.robot.x << ',' << at.robot.y << ',' << at.robot.yaw;
    else csv << ",,";
    const std::vector<perception::RoomObjectEstimate> objects = sighting.at(at.t);
    for (std::size_t j = 0; j < room.objects.size(); ++j) {
      const perception::RoomObjectEstimate& e = objects.at(j);
      if (!e.valid || e.age > kFresh) {
        csv << ",,";
        continue;
      }
      csv << ',' << e.position.x() << ',' << e.position.y();
      if (seen[j].looks++ == 0) seen[j].first = e.position;
      seen[j].last = e.position;
    }
    csv << '\n';
  };
  TickState st, last;
  int ticks = 0, robot_seen = 0;
  bool last_robot = false;
  double t0 = 0.0, looked_at = -1e300;
  while (source.next(st)) {
    if (ticks++ == 0) t0 = st.t;
    const bool robot = st.robot_ok && st.robot_age < kFresh;
    if (robot) ++robot_seen;
    if (st.frame.empty()) continue;
    last = st, last_robot = robot;
    last.frame = st.frame.clone();  // its own pixels: the source's next frame may reuse the buffer
    if (st.t - looked_at < kLookEvery) continue;
    looked_at = st.t;
    lookAt(st, robot);
  }
  // The recording's last frame too: the room as the run left it (the last
  // push ends up to kLookEvery after the look before).
  if (!last.frame.empty() && last.t > looked_at) lookAt(last, last_robot);
  writeFileAtomically(out_dir / "room_replay.csv", csv.str());
  for (std::size_t j = 0; j < room.objects.size(); ++j) {
    const ObjectSeen& s = seen[j];
    if (s.looks == 0) spdlog::warn("replay: object '{}' (tag {}) never seen", room.objects[j].name, room.objects[j].tag);
    else
      spdlog::info("replay: object '{}' seen in {} of {} looks, first at ({:.3f}, {:.3f}), last at ({:.3f}, {:.3f})",
                   room.objects[j].name, s.looks, looks, s.first.x(), s.first.y(), s.last.x(), s.last.y());
  }
  spdlog::info("replay: {} ticks over {:.1f} s of the recording ({}), the robot seen in {}, {} looks at the room; "
               "outputs in {}",
               ticks, last.t - t0, source.endReason(), robot_seen, looks, out_dir.string());
  return 0;
}

}  // namespace cp::pipeline
