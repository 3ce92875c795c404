#include "sim/robotino_world_backend.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "core/angles.hpp"
#include "core/clock.hpp"
#include "core/errors.hpp"
#include "sim/frame_ring.hpp"
#include "sim/mover_contacts.hpp"

namespace cp::sim {

namespace {

/// One camera's frames: the ring they wait in until they arrive, and when
/// (wall clock) the last one was exposed, which bounds the render rate.
struct CameraLine {
  FrameRing ring;
  double last_render = -1e9;
};

}  // namespace

struct RobotinoWorldBackend::Impl {
  World& world;
  WorldBackendParams params;
  OverheadRenderer* renderer;
  std::mutex mutex;  // the world and the camera lines (held while rendering)
  // What the server's threads read and write, so that a slow render (which
  // holds `mutex`) never delays a command or an odometry read.
  std::mutex state_mutex;
  cp::Twist2 pending;
  bool pending_dirty = false;
  std::array<double, 7> odom{};
  bool bump = false;
  std::vector<double> ranges;  // the distance sensors, m (World::rangeReadings)
  double sim_time = 0.0;                     // the world's time after its latest step
  MoverContactTally contacts;                // the movers' true contacts, under `mutex`
  MoverTruth mover_truth;                    // its copy for the server's threads
  std::vector<ObjectTruth> objects;          // every object, copied after each step
  std::condition_variable clock_advanced;    // with state_mutex: sim_time moved, or stepping stopped
  std::thread stepper;
  std::atomic<bool> running{false};
  CameraLine overhead;                 // under `mutex`
  OnboardRenderer* onboard = nullptr;  // under `mutex`
  CameraLine onboard_line;             // under `mutex`

  Impl(World& w, const WorldBackendParams& p, OverheadRenderer* r)
      : world(w), params(p), renderer(r), contacts(w.params().robot_radius, w.objectRadius()) {
    auto positive = [](double v, const char* name) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw InputError(std::string("world backend: ") + name + " must be > 0 (got " +
                         std::to_string(v) + ")");
    };
    positive(p.step_period, "step_period");
    positive(p.real_time_factor, "real_time_factor");
    positive(p.max_step, "max_step");
    positive(p.overhead_fps, "overhead_fps");
    positive(p.onboard_fps, "onboard_fps");
    if (p.onboard_effects) validate(*p.onboard_effects);
    positive(p.distance_range, "distance_range");
    auto latency = [](double v, const char* name) {
      if (!(v >= 0.0) || !std::isfinite(v))
        throw InputError(std::string("world backend: ") + name + " must be >= 0 s (got " + std::to_string(v) + ")");
      return FrameRing(v);
    };
    overhead.ring = latency(p.overhead_latency, "overhead_latency");
    onboard_line.ring = latency(p.onboard_latency, "onboard_latency");
    if (p.jpeg_quality < 1 || p.jpeg_quality > 100)
      throw InputError("world backend: jpeg_quality must be within 1..100");
    if (renderer && p.camera_effects) {
      CameraEffects e = *p.camera_effects;
      e.jpeg_quality = 0;  // the stream's own encoding is the JPEG step
      renderer->setEffects(e);  // InputError naming the field when out of range
    }
    publish();
  }

  /// A camera's frame as a viewer gets it (called without `mutex`): exposes
  /// a new one through `render()` (world `mutex` held, so the frame shows one
  /// consistent world state; an empty image: no camera) unless the last one
  /// is younger than 1 / fps, encodes it once into the line's ring, and
  /// returns what FrameRing::pick says, waiting on the simulated clock (not
  /// holding the world) for a frame that is still on its way: the one this
  /// call exposed when the latency is below a frame period.
  template <typename RenderFn>
  std::vector<unsigned char> servedFrame(CameraLine& line, double fps, const RenderFn& render) {
    // The rate bound is on the request's arrival (before the world lock,
    // which another camera's render may hold for a while), within 5%: a
    // stream polling at the render rate gets a new frame every tick.
    const double wall = monotonicNow();
    double until = 0.0;  // simulated time to wait for
    {
      std::lock_guard lock(mutex);
      const double now = world.time();
      if (wall - line.last_render >= 0.95 / fps) {
        line.last_render = wall;
        if (const cv::Mat frame = render(); !frame.empty()) {
          std::vector<unsigned char> jpeg;
          if (!cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, params.jpeg_quality}))
            spdlog::warn("world backend: JPEG encoding failed");
          else
            line.ring.push(now, std::move(jpeg));
        }
      }
      const FrameRing::Pick p = line.ring.pick(now, 1.0 / fps);
      if (!p.frame) return {};
      if (p.at <= now) return p.frame->jpeg;
      until = p.at;
    }
    waitForSimTime(until);
    std::lock_guard lock(mutex);
    if (const StampedJpeg* f = line.ring.servable(world.time())) return f->jpeg;
    // The clock did not get there: a world that is not stepped (its clock
    // stands still), or a stepper that gave no step for seconds.
    return line.ring.newest() ? line.ring.newest()->jpeg : std::vector<unsigned char>{};
  }

  /// Waits until the stepper has taken the world to `until` (s), bounded:
  /// not at all when the world is not stepped, at most the wall time that
  /// takes plus 2 s.
  void waitForSimTime(double until) {
    std::unique_lock lock(state_mutex);
    const double wall = std::max(0.0, until - sim_time) / params.real_time_factor + 2.0;
    clock_advanced.wait_for(lock, std::chrono::duration<double>(wall),
                            [&] { return sim_time >= until - 1e-6 || !running; });
  }

  /// Applies a pending command to the world (world `mutex` held).
  void applyPending() {
    std::lock_guard lock(state_mutex);
    if (pending_dirty) world.setCommand(pending);
    pending_dirty = false;
  }

  /// Copies what the server reads out of the world (world `mutex` held).
  void publish() {
    contacts.update(world);
    const MoverTruth truth{static_cast<int>(world.movers().size()), contacts.contacts(), contacts.minGap()};
    const auto o = world.odometry();
    const bool b = world.bumperPressed();
    std::vector<double> r;
    for (const cp::RangeReading& reading : world.rangeReadings())
      r.push_back(std::min(reading.distance, params.distance_range));
    std::vector<ObjectTruth> obj;
    for (int i = 0; i < world.objectCount(); ++i)
      obj.push_back({i, world.objectPose(i), world.objectCentre(i), world.objectRadius(i), world.objectRemoved(i)});
    {
      std::lock_guard lock(state_mutex);
      odom = o;
      bump = b;
      ranges = std::move(r);
      sim_time = world.time();
      mover_truth = truth;
      objects = std::move(obj);
    }
    clock_advanced.notify_all();
  }

  void stepLoop() {
    double last = monotonicNow();
    auto next = std::chrono::steady_clock::now();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(params.step_period));
    while (running) {
      next += period;
      std::this_thread::sleep_until(next);
      const double now = monotonicNow();
      double dt = (now - last) * params.real_time_factor;
      last = now;
      if (dt > params.max_step) dt = params.max_step;  // a stall is dropped, not replayed
      std::lock_guard lock(mutex);
      applyPending();
      world.step(dt);
      if (params.after_step) params.after_step(world);
      publish();
      if (std::chrono::steady_clock::now() > next + 10 * period)
        next = std::chrono::steady_clock::now();  // fell behind: do not burst
    }
  }
};

RobotinoWorldBackend::RobotinoWorldBackend(World& world, const WorldBackendParams& params,
                                           OverheadRenderer* renderer)
    : impl_(std::make_unique<Impl>(world, params, renderer)) {}

RobotinoWorldBackend::~RobotinoWorldBackend() { stop(); }

void RobotinoWorldBackend::start() {
  if (impl_->running.exchange(true)) return;
  impl_->stepper = std::thread([this] { impl_->stepLoop(); });
}

void RobotinoWorldBackend::stop() {
  {
    std::lock_guard lock(impl_->state_mutex);  // a viewer waiting for a frame sees it at once
    impl_->running = false;
  }
  impl_->clock_advanced.notify_all();
  if (impl_->stepper.joinable()) impl_->stepper.join();
}

void RobotinoWorldBackend::setVelocity(const cp::Twist2& v) {
  {
    std::lock_guard lock(impl_->state_mutex);
    impl_->pending = v;
    impl_->pending_dirty = true;
  }
  // Apply at once when the world is free; otherwise the stepper applies it
  // before its next step (a render is holding the world).
  std::unique_lock world_lock(impl_->mutex, std::try_to_lock);
  if (world_lock.owns_lock()) impl_->applyPending();
}

std::array<double, 7> RobotinoWorldBackend::odometry() {
  std::lock_guard lock(impl_->state_mutex);
  return impl_->odom;
}

bool RobotinoWorldBackend::bumper() {
  std::lock_guard lock(impl_->state_mutex);
  return impl_->bump;
}

std::vector<double> RobotinoWorldBackend::distances() {
  std::lock_guard lock(impl_->state_mutex);
  return impl_->ranges;
}

void RobotinoWorldBackend::setOnboardCamera(OnboardRenderer* renderer) {
  std::lock_guard lock(impl_->mutex);  // the renderer may be rendering a /cam0 frame
  if (renderer) {
    CameraEffects e = impl_->params.onboard_effects ? *impl_->params.onboard_effects : renderer->effects();
    e.jpeg_quality = 0;  // the backend's own encoding is the JPEG step
    renderer->setEffects(e);
  }
  impl_->onboard = renderer;
  impl_->onboard_line.ring.clear();
  impl_->onboard_line.last_render = -1e9;
}

std::vector<unsigned char> RobotinoWorldBackend::cameraJpeg() {
  // `onboard` is read under the world lock the render holds (it may be removed meanwhile).
  return impl_->servedFrame(impl_->onboard_line, impl_->params.onboard_fps, [&] {
    return impl_->onboard ? impl_->onboard->render(impl_->world) : cv::Mat();
  });
}

bool RobotinoWorldBackend::hasOnboardCamera() {
  std::lock_guard lock(impl_->mutex);
  return impl_->onboard != nullptr;
}

bool RobotinoWorldBackend::hasOverheadCamera() { return impl_->renderer != nullptr; }

std::vector<unsigned char> RobotinoWorldBackend::overheadJpeg() {
  if (!impl_->renderer) return {};
  return impl_->servedFrame(impl_->overhead, impl_->params.overhead_fps,
                            [&] { return impl_->renderer->render(impl_->world); });
}

std::optional<MoverTruth> RobotinoWorldBackend::moverTruth() {
  std::lock_guard lock(impl_->state_mutex);
  return impl_->mover_truth;
}

std::optional<std::vector<ObjectTruth>> RobotinoWorldBackend::objectTruth() {
  std::lock_guard lock(impl_->state_mutex);
  return impl_->objects;
}

std::optional<double> RobotinoWorldBackend::simTime() {
  std::lock_guard lock(impl_->state_mutex);
  return impl_->sim_time;
}

void RobotinoWorldBackend::withWorld(const std::function<void(const World&)>& f) {
  std::lock_guard lock(impl_->mutex);
  impl_->applyPending();
  f(impl_->world);
}

}  // namespace cp::sim
