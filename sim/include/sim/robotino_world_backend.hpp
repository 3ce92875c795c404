#pragma once
// sim::World in real time as the backend of the simulated Robotino server: a
// thread steps the world at the wall-clock rate. The server's threads never
// wait for the world: commands go through a small slot the stepper applies
// (at once when the world is free), odometry / bumper (walls and movers) /
// distances come from a copy published after every step. Overhead frames are rendered on demand
// (at most overhead_fps) through an OverheadRenderer when one is given, and
// onboard frames (/cam0, at most onboard_fps) through an OnboardRenderer when
// setOnboardCamera() gave one; a render holds the world (the stepper waits),
// never a command. Each camera's frames arrive its latency after their
// exposure, on the simulated clock (a FrameRing per camera, frame_ring.hpp).
#include <functional>
#include <memory>
#include <optional>

#include "sim/onboard_renderer.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/robotino_server.hpp"
#include "sim/world.hpp"

namespace cp::sim {

struct WorldBackendParams {
  /// s, wall-clock period of the stepping thread (each step advances the
  /// world by the wall time elapsed, times real_time_factor).
  double step_period = 0.005;
  /// Simulated seconds per wall-clock second (1 = real time).
  double real_time_factor = 1.0;
  /// s of simulated time, most one step may advance; a longer stall (e.g. a
  /// slow render) is dropped rather than replayed in one big jump.
  double max_step = 0.1;
  /// Hz, most overhead frames rendered per second; requests in between get
  /// the cached JPEG.
  double overhead_fps = 10.0;
  /// 1..100, JPEG quality of the camera frames: 70, a cheap IP camera's.
  int jpeg_quality = 70;
  /// What the stream's camera does besides JPEG (motion blur over the
  /// exposure, photon noise, uneven light): set on the renderer when the
  /// backend is made (its own effects are replaced; the JPEG step is this
  /// backend's encoding at jpeg_quality, never a second round trip).
  /// A cheap IP camera by default; nullopt keeps the renderer's effects.
  std::optional<CameraEffects> camera_effects = CameraEffects::cheapIpCamera();
  /// Hz, most onboard (/cam0) frames rendered per second; requests in
  /// between get the cached JPEG. A 640x480 onboard frame costs ~50-100 ms
  /// of one core (bench/sim), all of it holding the world.
  double onboard_fps = 10.0;
  /// What the onboard camera does besides JPEG, set on its renderer by
  /// setOnboardCamera() (its JPEG step is this backend's encoding). nullopt
  /// (the default) keeps the renderer's own effects. Motion blur
  /// (exposure_time) renders whole frames several times: costly.
  std::optional<CameraEffects> onboard_effects;
  /// s (>= 0) from exposure to arrival of the overhead / onboard frames, on
  /// the simulated clock (the scene camera's `latency`): a frame exposed at t
  /// is served from t + latency on; a viewer gets the newest frame that has
  /// arrived, or waits for one that arrives within a frame period
  /// (FrameRing::pick). 0: the frame just rendered, as before.
  double overhead_latency = 0.0;
  double onboard_latency = 0.0;
  /// m, most the served distance sensors report (the world's readings,
  /// World::rangeReadings, are capped at it; the world's own
  /// distance_sensor_range, 0.30 m like the Robotino's, applies first).
  double distance_range = 0.3;
  /// Run on the world (locked) after every step, before what the server
  /// reads is published: what the room does by itself (a receptacle taking
  /// delivered objects away, ServedRoom::after_step). Empty: nothing.
  std::function<void(World&)> after_step;
};

class RobotinoWorldBackend : public RobotBackend {
 public:
  /// `world` (and `renderer`, when not null) must outlive the backend.
  /// Throws cp::InputError naming the parameter on bad params.
  RobotinoWorldBackend(World& world, const WorldBackendParams& params,
                       OverheadRenderer* renderer = nullptr);
  ~RobotinoWorldBackend() override;  ///< stops the stepping thread
  RobotinoWorldBackend(const RobotinoWorldBackend&) = delete;
  RobotinoWorldBackend& operator=(const RobotinoWorldBackend&) = delete;

  void start();  ///< starts stepping (idempotent)
  void stop();   ///< stops stepping; the world keeps its state

  void setVelocity(const cp::Twist2& robot_frame) override;
  std::array<double, 7> odometry() override;
  bool bumper() override;
  /// 9 sensors at 40 degree steps from the robot's front, counter-clockwise:
  /// World::rangeReadings() after the latest step (rays from the robot's rim
  /// against walls, the object's footprint and the movers), capped at
  /// distance_range.
  std::vector<double> distances() override;
  /// Gives the robot its onboard camera (GET /cam0, /cam0.mjpg): frames of
  /// `renderer` at the robot's pose, JPEG at jpeg_quality. nullptr removes
  /// it (/cam0 is a 404 again). `renderer` must outlive the backend (or the
  /// next call); thread-safe, may be called while serving. Throws
  /// cp::InputError when onboard_effects is out of range.
  void setOnboardCamera(OnboardRenderer* renderer);
  /// The onboard camera's frame: a new one is exposed at most onboard_fps
  /// times a second (wall clock), and what is served is the newest frame
  /// whose exposure + onboard_latency has passed on the simulated clock (a
  /// request waits for one arriving within a frame period). Empty when there is no
  /// onboard camera. A world that is not stepped (before start(), after
  /// stop()) has a clock that stands still: its frames are served at once.
  std::vector<unsigned char> cameraJpeg() override;
  /// The overhead camera's frame, as cameraJpeg() at overhead_fps and
  /// overhead_latency; empty without an overhead renderer.
  std::vector<unsigned char> overheadJpeg() override;
  /// s, the world's simulated time after its latest step (GET /sim/time).
  std::optional<double> simTime() override;
  /// The world's movers and their true contacts since start (sim/mover_contacts.hpp).
  std::optional<MoverTruth> moverTruth() override;
  /// Every object of the world after the latest step.
  std::optional<std::vector<ObjectTruth>> objectTruth() override;
  /// Whether setOnboardCamera() gave a camera / an overhead renderer was
  /// given (GET /sim/cameras), without rendering a frame.
  bool hasOnboardCamera() override;
  bool hasOverheadCamera() override;

  /// Runs `f` with the world locked, after applying a pending command (tests, telemetry).
  void withWorld(const std::function<void(const World&)>& f);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cp::sim
