#pragma once
// The scene file (docs/formats.md, scene.yaml) read once into the parameters
// of every module. Each module loads and validates its own section
// (control: controller, planning: planner and corridor, perception:
// perception and tags, robot_io: robot, sim: sim); this file only routes the
// sections and, at the end, refuses any key that no loader asked for, so a
// typo ("planer:") is an error naming the file and the key instead of a
// silently ignored setting.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "control/params.hpp"
#include "core/camera_info.hpp"
#include "core/config.hpp"
#include "core/geometry.hpp"
#include "perception/perception_config.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/camera_section.hpp"
#include "pipeline/skill_defaults.hpp"
#include "pipeline/room_objects.hpp"
#include "planning/corridor_builder.hpp"
#include "planning/planner.hpp"
#include "robot_io/collision_monitor.hpp"
#include "robot_io/robot_config.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/sensing.hpp"
#include "sim/world.hpp"

namespace cp::pipeline {

/// What the simulated world holds (our extension of scene.yaml).
struct SimSection {
  /// Name in the object set, or `random`: one object drawn from the
  /// documented distributions (sim/README.md, "Random objects"), object 0
  /// of `object_seed`, checked against this world's drive force.
  std::string object = "large_box";
  std::filesystem::path objects;              ///< object set YAML (default data/objects.yaml)
  Pose2 robot_start{0.4, 1.0, 0.0};
  Pose2 object_start{0.8, 1.0, 0.0};          ///< the object's bounding-circle centre and yaw
  /// sim.camera: where the simulated overhead camera hangs (straight down
  /// from (x, y, height), its image x axis turned by yaw) when its camera
  /// entry has no `sim:` of its own.
  FixedCameraSim camera = overheadSimDefaults();
  /// m: the onboard view draws the map's obstacles as walls this high.
  double obstacle_height = 0.5;
  /// Hz: frames of the camera on the robot (a Robotino's /cam0 webcam gives
  /// about 10); the estimates are predicted between them.
  double onboard_fps = 10.0;
  std::string sensing = "vision";             ///< vision | noisy | perfect
  double time_limit = 300.0;                  ///< s of simulated time
  double control_rate = 30.0;                 ///< Hz (one camera frame per tick)
  std::uint64_t seed = 1;
  std::uint64_t object_seed = 1;              ///< object: random only (default: seed)
  sim::WorldParams world;                     ///< sim.world: physics (robot radius from robot.radius)
  sim::NoiseParams noise;                     ///< sim.noise: the noisy sensing model
  sim::RenderParams render;                   ///< sim.render: the rendered camera
  std::vector<sim::MoverSpec> movers;         ///< sim.movers: people and robots walking routes
};

struct Scene {
  std::filesystem::path file;
  std::filesystem::path map;          ///< ROS map_server YAML
  std::optional<Vec2> goal;
  /// m: delivered when the object's centre ends this close to the goal. The
  /// skill stops at its own controller.goal_tolerance, by default
  /// kSkillStopFraction of this.
  double goal_tolerance = 0.1;
  /// `camera:` (one), or every entry of a `cameras:` list in its order:
  /// fixed cameras (overhead, wall) and at most one onboard camera. Never
  /// empty for a push.
  std::vector<CameraSection> cameras;
  perception::TagLayout tags;
  perception::PerceptionConfig perception;
  double robot_radius = 0.23;
  robot_io::RobotConfig robot;
  double max_speed = 0.15;            ///< V_max
  std::optional<double> object_radius;  ///< nullopt = auto (estimated from the image)
  control::SkillParams skill;
  planning::PlannerParams planner;
  planning::CorridorOptions corridor;
  /// collision_monitor: (docs/formats.md); its deceleration is robot.safety.max_linear_accel.
  robot_io::CollisionMonitorParams monitor;
  SimSection sim;
  /// A room to tidy (`corridor_push tidy`): its objects, each by its tag, and
  /// the receptacle for those without a goal of their own. Empty: one object.
  std::vector<RoomObject> objects;
  std::optional<Receptacle> receptacle;

  /// The cameras with a pose over the floor (overhead and wall), in the list's order.
  std::vector<const CameraSection*> fixedCameras() const;
  /// The first overhead camera / the onboard camera, or nullptr when the
  /// scene has none (for callers that want "the" camera of a mount).
  const CameraSection* overheadCamera() const;
  const CameraSection* onboardCamera() const;
  CameraSection* overheadCamera();
  CameraSection* onboardCamera();
};

/// What a command needs of its scene. A push (run, sim, replay, demo,
/// sim-server, eval) needs it whole: the map, a camera and the tags, and the
/// files they name. The tools that help put a scene together (plan, tags,
/// detect, robot, calibrate) take it as far as it goes: `map:`, `camera:` /
/// `cameras:` and `tags:` may be absent and the map and camera files may not
/// exist yet (calibrate writes them), but every key that is there is read and
/// checked exactly as for a push (types, ranges, a misspelt key refused with
/// the nearest known one).
enum class SceneUse { Push, Tool };

/// Reads a section of the scene file that a layer above the pipeline owns
/// (eval's `eval:`), from the file's root, before the unknown keys are refused.
using SceneSectionReader = std::function<void(const YamlReader& root)>;

/// Reads and validates a scene; InputError naming the file and key. The
/// skill's scene defaults (applySceneSkillDefaults) are applied, and with an
/// onboard camera applyOnboardSkillDefault (Tool: when its file exists). `more` reads the
/// sections of the file that only its caller knows; every other key must be
/// one of the scene's.
Scene loadScene(const std::filesystem::path& file, SceneUse use = SceneUse::Push,
                const SceneSectionReader& more = {});

/// A goal must lie on the map's grid (a goal beyond it has no path): an
/// InputError "<where>: (x, y) is outside the map <file> (...)" otherwise,
/// and for a goal that is not finite. `where` names the key or the option
/// the goal came from ("scene.yaml: goal", "--goal"). loadScene checks the
/// scene's goal; a command overriding it checks its option.
void requireGoalOnMap(const Vec2& goal, const std::filesystem::path& map_file, const std::string& where);

/// One camera entry of a scene, unread (for `calibrate`, which runs before
/// the scene is complete): `camera:` whatever its mount, or the entry of
/// `cameras:` whose mount is `mount` (overhead | onboard). InputError naming
/// the file when the list has no such entry.
YamlReader sceneCameraEntry(const YamlReader& scene, const std::string& mount);

/// The embedded data folder (data/ of the source tree, or ./data).
std::filesystem::path dataDir();
/// The embedded demo scene (data/scene.yaml).
std::filesystem::path defaultScenePath();

}  // namespace cp::pipeline
