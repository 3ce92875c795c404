#pragma once
// One camera of a scene (an entry of `cameras:`, or `camera:`): its mount,
// source, intrinsics, latency and where it is. The mount says how a camera
// is posed, and that is all it says:
//   overhead: fixed, looking straight down (floor.yaml, the anchors, or in
//     simulation `sim: {x, y, height, yaw}`);
//   wall: fixed anywhere, looking at the floor obliquely (floor.yaml, the
//     anchors, or in simulation `sim: {x, y, z, look_at_x, look_at_y}`);
//   onboard: on the robot (`on_robot: {x, y, z, roll, pitch, yaw}`).
// Overhead and wall cameras are one kind downstream: a fixed camera with a
// pose over the floor (T_world_camera). Every key is declared once here,
// with its range and unit; the docs tables come from the declarations.
#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/declared_params.hpp"

namespace cp::pipeline {

/// camera.on_robot: the camera's body frame (REP-103: x forward, y left, z
/// up) in the robot frame (origin on the floor under the robot's centre).
struct OnRobotPose {
  double x = 0.0, y = 0.0, z = 0.5;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< rad; pitch > 0 looks down
};

/// Where the simulator hangs a fixed camera, and how often it renders (a
/// camera entry's `sim:`; an overhead camera without one takes `sim.camera`).
struct FixedCameraSim {
  /// overhead: the floor point straight below the camera; wall: the camera's position.
  double x = 3.0, y = 2.5;
  double height = 3.0;  ///< overhead: m above the floor
  double yaw = 0.0;     ///< overhead: the image x axis turned by this from world +x
  double z = 2.5;       ///< wall: m above the floor
  /// wall: the floor point on the optical axis (the image's horizon stays level).
  double look_at_x = 3.0, look_at_y = 2.5;
  /// Hz: frames rendered; 0: one every control tick.
  double fps = 0.0;
};

/// The simulated overhead camera of a scene that says nothing
/// (x 3, y 2.5, height 3, yaw 0), and a wall camera's (in the corner at the
/// origin, 2.5 m up, looking at (3, 2.5)).
FixedCameraSim overheadSimDefaults();
FixedCameraSim wallSimDefaults();

struct CameraSection {
  /// Unique in the scene (default: the mount; the second camera of a mount
  /// `<mount>_2`, ...): logs, shadow trackers and recordings name it.
  std::string name;
  std::string source = "sim";                 ///< device index | video file | MJPEG/HTTP URL | "sim"
  std::string mount = "overhead";             ///< overhead | wall | onboard
  std::filesystem::path intrinsics;           ///< camera_info YAML
  /// Fixed camera: floor.yaml; absent: from the anchors it sees.
  std::optional<std::filesystem::path> floor;
  /// `floor: sim` (simulation only): the pose the simulator gives the camera
  /// (sim:) is its pose over the floor, as an exact floor.yaml would be.
  bool floor_from_sim = false;
  OnRobotPose on_robot;                       ///< onboard: where the camera sits on the robot
  FixedCameraSim sim;                         ///< fixed: the simulated camera's pose and rate
  /// s from exposure to the frame's arrival: a frame's stamp is its arrival
  /// time minus this, so each camera's fixes land at their own time.
  double latency = 0.0;

  bool onboard() const { return mount == "onboard"; }
  /// Overhead or wall: a camera with a pose over the floor.
  bool fixed() const { return !onboard(); }
  /// Straight down: the views the object's footprint, the movers and the
  /// robot's occlusion of the object are measured in (each assumes a camera
  /// above them).
  bool looksDown() const { return mount == "overhead"; }
  /// onboard: T_robot_optical (core/tag_mount.hpp).
  Eigen::Isometry3d robotToOptical() const;
  /// fixed: T_world_camera of the simulated camera (OpenCV axes: x right,
  /// y down, z forward), from `sim`.
  Eigen::Isometry3d simulatedPose() const;
};

/// The declared keys of a camera entry (name, source, mount, latency), of
/// `on_robot`, and of `sim:` for each fixed mount.
const std::vector<ParamDecl<CameraSection>>& cameraDecls();
const std::vector<ParamDecl<OnRobotPose>>& onRobotDecls();
const std::vector<ParamDecl<FixedCameraSim>>& overheadSimDecls();
const std::vector<ParamDecl<FixedCameraSim>>& wallSimDecls();

/// The docs/formats.md table of `what`: camera, camera.on_robot,
/// camera.sim.overhead, camera.sim.wall. InputError for another name.
std::string cameraParamsMarkdownTable(const std::string& what);

/// Reads one camera entry over `c`. `whole` (a push): the intrinsics and
/// floor files must exist and an onboard camera needs on_robot; a tool's
/// scene may name files calibration has not written yet. `overhead_sim` is
/// the scene's sim.camera, for an overhead camera without a `sim:` of its own.
/// InputError naming the file and key.
void loadCameraSection(const YamlReader& cam, CameraSection& c, bool whole, const FixedCameraSim& overhead_sim);

/// `camera:` (one) or `cameras:` (a list of any length: fixed cameras, overhead
/// or wall, as many as wanted, and at most one onboard camera, since the robot
/// has one camera view in the fusion). Names are made unique as documented
/// above; a duplicate given name is refused. Empty when neither is there and
/// `required` is false.
std::vector<CameraSection> loadCameraList(const YamlReader& scene, bool whole, bool required,
                                          const FixedCameraSim& overhead_sim);

}  // namespace cp::pipeline
