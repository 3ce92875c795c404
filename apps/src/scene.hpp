#pragma once
// The scene file (INTERFACES.md scene.yaml) read once into the parameters of
// every module, plus our `sim:` section: what the simulated world holds when
// `sim` / `demo` stand in for robot and camera.
#include <filesystem>
#include <optional>
#include <string>

#include "control/params.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/geometry.hpp"
#include "perception/tag_layout.hpp"
#include "robot_io/robot_config.hpp"

namespace cp::app {

struct CameraSection {
  std::string source = "sim";                 ///< device index | video file | MJPEG/HTTP URL | "sim"
  std::string mount = "overhead";             ///< overhead | onboard
  std::filesystem::path intrinsics;           ///< camera_info YAML
  std::optional<std::filesystem::path> floor; ///< floor.yaml; absent: from anchors
};

/// What the simulated world holds (our extension of scene.yaml).
struct SimSection {
  std::string object = "large_box";           ///< name in the object set
  std::filesystem::path objects;              ///< object set YAML (default data/objects.yaml)
  Pose2 robot_start{0.4, 1.0, 0.0};
  Pose2 object_start{0.8, 1.0, 0.0};          ///< the object's bounding-circle centre and yaw
  /// Where the simulated overhead camera hangs: straight down from
  /// (x, y, height) with its image x axis turned by yaw.
  double camera_x = 3.0, camera_y = 2.5, camera_height = 3.0, camera_yaw = 0.0;
  std::string sensing = "vision";             ///< vision | noisy | perfect
  double time_limit = 300.0;                  ///< s of simulated time
  double control_rate = 30.0;                 ///< Hz (one camera frame per tick)
  std::uint64_t seed = 1;
};

struct Scene {
  std::filesystem::path file;
  std::filesystem::path map;          ///< ROS map_server YAML
  std::optional<Vec2> goal;
  /// m: delivered when the object's centre ends this close to the goal. The
  /// skill stops at its own controller.goal_tolerance, by default
  /// eval::kSkillStopFraction of this,
  /// so that noise and latency do not turn its "done" into a near miss.
  double goal_tolerance = 0.1;
  CameraSection camera;
  perception::TagLayout tags;
  double robot_radius = 0.23;
  robot_io::RobotConfig robot;
  double max_speed = 0.15;            ///< V_max
  std::optional<double> object_radius;  ///< nullopt = auto (estimated from the image)
  control::SkillParams skill;
  SimSection sim;
};

/// Reads and validates a scene; InputError naming the file and key.
Scene loadScene(const std::filesystem::path& file);

/// The embedded demo scene (data/scene.yaml).
std::filesystem::path defaultScenePath();

}  // namespace cp::app
