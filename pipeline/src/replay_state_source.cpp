#include "pipeline/replay_state_source.hpp"

#include <spdlog/spdlog.h>

#include "core/errors.hpp"

namespace cp::pipeline {

namespace fs = std::filesystem;

namespace {
/// A frame and the odometry sample of its tick print the same stamp (%.6f,
/// recorder.cpp); half a microsecond keeps equal stamps equal.
constexpr double kSameStamp = 5e-7;

/// The recording's layout, when `video` is (in) a recording that has one.
std::optional<RecordingLayout> layoutOf(const fs::path& video, fs::path& dir) {
  const bool whole = fs::is_directory(video);
  dir = whole ? video : video.parent_path();
  if (!fs::exists(dir / kRecordingFile)) {
    if (whole) throw InputError("--video: " + video.string() + ": a directory without " + kRecordingFile);
    return std::nullopt;
  }
  RecordingLayout layout = loadRecordingYaml(dir);
  if (whole) return layout;
  for (const RecordedCamera& c : layout.cameras)
    if (c.video == video.filename()) return layout;
  return std::nullopt;  // a video beside a recording, not of it: on its own
}
}  // namespace

RecordingInput openRecording(const Scene& scene, const fs::path& video, const fs::path& odometry) {
  if (!fs::exists(video)) throw InputError("--video: " + video.string() + ": no such file");
  RecordingInput in;
  const std::optional<RecordingLayout> layout = layoutOf(video, in.dir);
  if (layout) in.clock = layout->clock;
  // Every file first: a recording with a hole is refused before any work.
  if (layout) {
    for (const RecordedCamera& c : layout->cameras) {
      const fs::path file = in.dir / c.video, stamps = in.dir / c.timestamps();
      const std::string what = "the " + c.mount + " camera's";
      if (!fs::exists(file)) throw InputError(file.string() + ": missing (" + kRecordingFile + " names it as " + what + " video)");
      if (!fs::exists(stamps)) throw InputError(stamps.string() + ": missing (" + what + " frame timestamps)");
    }
  }
  in.odometry_file = odometry;
  const fs::path own = in.dir / (layout ? layout->odometry : fs::path("odometry.csv"));
  if (in.odometry_file.empty() && (fs::exists(own) || in.clock == RecordingClock::Odometry)) in.odometry_file = own;
  if (!in.odometry_file.empty() && !fs::exists(in.odometry_file))
    throw InputError(in.odometry_file.string() + ": missing (the recording's odometry" +
                     (in.clock == RecordingClock::Odometry ? ", which paces its replay)" : ")"));
  // A live recording of a robot without odometry (robot.driver: none) holds
  // the header alone: no odometry, as the recording was. Given by --odometry,
  // or pacing the replay, such a file is refused below.
  if (odometry.empty() && in.clock == RecordingClock::Camera && !in.odometry_file.empty() &&
      odometryCsvHasNoSample(in.odometry_file)) {
    spdlog::warn("replay: {} holds no sample (the recorded robot sent no odometry): replayed without", own.string());
    in.odometry_file.clear();
  }
  // Read (and checked: sorted, finite, whole) before any video is opened.
  if (!in.odometry_file.empty()) in.odometry = loadOdometryCsv(in.odometry_file);

  if (layout) {
    for (const RecordedCamera& c : layout->cameras) {
      const fs::path file = in.dir / c.video;
      const bool onboard = c.mount == "onboard";
      // A fixed camera's recording is the scene's first fixed camera's.
      if (!(onboard ? scene.onboardCamera() != nullptr : !scene.fixedCameras().empty())) {
        spdlog::warn("replay: {} holds the {} camera, which {} has not: left out", file.string(), c.mount,
                     scene.file.string());
        continue;
      }
      perception::FrameSourceOptions fo;
      fo.timestamps = in.dir / c.timestamps();
      in.cameras.push_back({perception::openVideoFile(file, fo), onboard, c.latency});
      in.describe += (in.describe.empty() ? "" : ", ") + file.string() + " (" + c.mount + ")";
    }
    if (in.cameras.empty())
      throw InputError((in.dir / kRecordingFile).string() + ": none of its cameras is a camera of " + scene.file.string());
  } else {
    // Any video, or a recording from before recording.yaml: the scene's first
    // camera (the overhead one, or the camera on the robot when it is the
    // only one), paced by its frames.
    const CameraSection& first = scene.fixedCameras().empty() ? scene.cameras.front() : *scene.fixedCameras().front();
    in.cameras.push_back({perception::openVideoFile(video), first.onboard(), first.latency});
    in.describe = video.string() + " (" + first.mount + ")";
  }
  if (in.clock == RecordingClock::Odometry && in.odometry.empty())
    throw InputError(in.odometry_file.string() + ": no sample (the recording's replay is paced by its odometry)");
  if (in.odometry_file.empty() && scene.onboardCamera())
    spdlog::warn("replay: no odometry beside {}: the camera on the robot places the object from the robot's pose, "
                 "known only where anchors are in view",
                 video.string());
  return in;
}

ReplayStateSource::ReplayStateSource(std::vector<ReplayCamera> cameras, VisionTracker& tracker,
                                     std::vector<std::pair<double, std::array<double, 7>>> odometry,
                                     RecordingClock clock)
    : tracker_(tracker), odometry_(std::move(odometry)), clock_(clock) {
  for (ReplayCamera& c : cameras) streams_.push_back(Stream{std::move(c), std::nullopt, {}, false});
  for (Stream& s : streams_) peek(s);
}

void ReplayStateSource::peek(Stream& s) {
  if (s.pending || s.ended) return;
  perception::Frame f;
  if (s.camera.frames->read(f)) s.pending = std::move(f);
  else s.ended = true;
}

std::optional<double> ReplayStateSource::nextTick() {
  if (clock_ == RecordingClock::Odometry) {
    // Every sample up to the last tick was taken by it.
    if (next_odometry_ < odometry_.size()) return odometry_[next_odometry_].first;
    reason_ = "end of the recorded odometry";
    return std::nullopt;
  }
  if (!streams_.empty() && streams_.front().pending) return streams_.front().pending->stamp;
  reason_ = streams_.empty() ? "no camera recorded" : "end of " + streams_.front().camera.frames->describe();
  return std::nullopt;
}

bool ReplayStateSource::next(TickState& out) {
  const std::optional<double> tick = nextTick();
  if (!tick) return false;
  const double now = *tick;
  out.t = now;
  out.frame.release();
  out.times = StageTimes{};
  for (; next_odometry_ < odometry_.size() && odometry_[next_odometry_].first <= now + kSameStamp; ++next_odometry_)
    tracker_.addOdometry(odometry_[next_odometry_].first, odometry_[next_odometry_].second);
  // The frames up to this tick, oldest first; at one stamp, in the cameras' order.
  bool fed = false;
  for (;;) {
    Stream* oldest = nullptr;
    for (Stream& s : streams_)
      if (s.pending && s.pending->stamp <= now + kSameStamp &&
          (!oldest || s.pending->stamp < oldest->pending->stamp - kSameStamp))
        oldest = &s;
    if (!oldest) break;
    const perception::Frame frame = std::move(*oldest->pending);
    oldest->pending.reset();
    peek(*oldest);
    const double stamp = frame.stamp - oldest->camera.latency;
    if (oldest->camera.onboard) tracker_.updateOnboard(frame.image, stamp, now, out);
    else tracker_.update(frame.image, stamp, now, out);
    oldest->last = frame.image;
    fed = true;
  }
  if (!fed) tracker_.refresh(now, out);  // between frames: predicted, the ages grow
  // The tick's picture: the first camera's, held between its frames (as the
  // recorded loop's overlay video held the last view).
  if (!streams_.empty() && !streams_.front().last.empty())
    out.frame = streams_.front().last;  // shared: PushSession copies before it draws
  return true;
}

std::optional<PerceptionCounts> ReplayStateSource::perceptionCounts() const {
  long dropped = 0;
  for (const Stream& s : streams_) dropped += s.camera.frames->droppedFrames();
  return tracker_.counts(dropped);
}

}  // namespace cp::pipeline
