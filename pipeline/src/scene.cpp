#include "pipeline/scene.hpp"

#include <cmath>
#include <sstream>
#include <utility>


#include "core/errors.hpp"
#include "robot_io/collision_monitor_params.hpp"
#include "planning/map_io.hpp"
#include "planning/planner_config.hpp"
#include "sim/mover_config.hpp"
#include "sim/sim_config.hpp"

namespace cp::pipeline {

namespace {

Pose2 readPose(const YamlReader& r, const std::string& key, const Pose2& fallback) {
  if (!r.has(key)) return fallback;
  const auto v = r.get<std::vector<double>>(key);
  if (v.size() != 2 && v.size() != 3) r.fail(key, "expected [x, y] or [x, y, yaw]");
  for (double x : v)
    if (!std::isfinite(x) || std::abs(x) > 1e4) r.fail(key, "must hold finite numbers within +-1e4");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

// The Robotino's own limits: no scene may ask for more, whatever a typo says.
constexpr double kRobotinoMaxSpeed = 1.0;  // m/s

void loadSim(const YamlReader& sim, SimSection& s, double robot_radius) {
  s.object = sim.get<std::string>("object", s.object);
  s.objects = sim.has("objects") ? sim.getPath("objects") : dataDir() / "objects.yaml";
  s.robot_start = readPose(sim, "robot_start", s.robot_start);
  s.object_start = readPose(sim, "object_start", s.object_start);
  s.camera = readDeclared(sim.childOrEmpty("camera"), overheadSimDecls(), s.camera);
  s.obstacle_height = sim.number("obstacle_height", s.obstacle_height, 0.01, 10.0);
  s.onboard_fps = sim.number("onboard_fps", s.onboard_fps, 0.5, 200.0);
  s.sensing = sim.get<std::string>("sensing", s.sensing);
  if (s.sensing != "vision" && s.sensing != "noisy" && s.sensing != "perfect")
    sim.fail("sensing", "must be vision, noisy or perfect (got '" + s.sensing + "')");
  s.time_limit = sim.number("time_limit", s.time_limit, 1.0, 86400.0);
  // One physics step per control tick is what the lockstep loop does: below
  // 1 Hz a step is longer than the physics can integrate, above 200 Hz the
  // camera renders faster than any real one.
  s.control_rate = sim.number("control_rate", s.control_rate, 1.0, 200.0);
  s.seed = sim.get<std::uint64_t>("seed", s.seed);
  if (sim.has("object_seed") && s.object != "random")
    sim.fail("object_seed", "only with object: random (got object: " + s.object + ")");
  s.object_seed = sim.get<std::uint64_t>("object_seed", s.seed);
  sim::WorldParams world;
  world.robot_radius = robot_radius;
  s.world = sim::readWorldParams(sim.childOrEmpty("world"), world);
  s.noise = sim::readNoiseParams(sim.childOrEmpty("noise"), s.noise);
  s.render = sim::readRenderParams(sim.childOrEmpty("render"), s.render);
  if (!sim.childOrEmpty("render").has("seed")) s.render.seed = s.seed;
  s.movers = sim::readMovers(sim);
}

}  // namespace

YamlReader sceneCameraEntry(const YamlReader& scene, const std::string& mount) {
  if (!scene.has("cameras")) return scene.child("camera");
  for (const YamlReader& cam : scene.sequence("cameras"))
    if (cam.get<std::string>("mount", "overhead") == mount) return cam;
  scene.fail("cameras", "no camera with mount: " + mount);
}

void requireGoalOnMap(const Vec2& goal, const std::filesystem::path& map_file, const std::string& where) {
  std::ostringstream msg;
  msg.precision(3);
  msg << std::fixed << where << ": (" << goal.x() << ", " << goal.y() << ")";
  if (!std::isfinite(goal.x()) || !std::isfinite(goal.y())) throw InputError(msg.str() + " is not finite");
  const OccupancyGrid map = planning::loadMap(map_file);
  int cx = 0, cy = 0;
  map.worldToCell(goal, cx, cy);
  if (map.inBounds(cx, cy)) return;
  msg << " is outside the map " << map_file.string() << " (" << map.widthMetres() << " x " << map.heightMetres()
      << " m from its corner (" << map.origin.x << ", " << map.origin.y << "))";
  throw InputError(msg.str());
}

Scene loadScene(const std::filesystem::path& file, SceneUse use, const SceneSectionReader& more) {
  const YamlReader r = YamlReader::fromFile(file);
  const bool push = use == SceneUse::Push;
  Scene s;
  s.file = file;
  if (push || r.has("map")) s.map = r.getPath("map");
  if (push && !std::filesystem::exists(s.map)) r.fail("map", "file not found: " + s.map.string());
  if (r.has("goal")) {
    const Pose2 g = readPose(r, "goal", {});
    s.goal = Vec2(g.x, g.y);
    if (push || std::filesystem::exists(s.map)) requireGoalOnMap(*s.goal, s.map, r.where("goal"));
  }
  s.goal_tolerance = r.number("goal_tolerance", s.goal_tolerance, 0.005, 2.0);

  // The overhead cameras without a `sim:` of their own hang where sim.camera says.
  const FixedCameraSim overhead_sim =
      readDeclared(r.childOrEmpty("sim").childOrEmpty("camera"), overheadSimDecls(), overheadSimDefaults());
  s.cameras = loadCameraList(r, push, push, overhead_sim);
  if (push || r.has("tags")) s.tags = perception::loadTagLayout(r.child("tags"));
  s.perception = perception::loadPerceptionConfig(r.childOrEmpty("perception"));

  const YamlReader robot = r.childOrEmpty("robot");
  s.robot_radius = robot.number("radius", s.robot_radius, 0.05, 1.0);
  s.robot = robot_io::loadRobotConfig(robot);
  s.max_speed = robot.number("max_speed", s.max_speed, 0.01, kRobotinoMaxSpeed);

  const YamlReader object = r.childOrEmpty("object");
  if (object.has("radius")) {
    const std::string v = object.get<std::string>("radius");
    if (v != "auto") s.object_radius = object.number("radius", 0.0, 0.01, 2.0);
  }
  // The footprint (the radius under `auto`) is segmented in the overhead
  // view; the onboard camera sees the object's sides, not its outline.
  const bool has_camera = push || r.has("camera") || r.has("cameras");
  if (!s.object_radius && has_camera && !s.overheadCamera())
    object.fail("radius", "'auto' needs an overhead camera (the onboard view does not show the object's "
                          "footprint): give the bounding radius in metres");

  const YamlReader controller = r.childOrEmpty("controller");
  s.skill = control::loadSkillParams(controller);
  applySceneSkillDefaults(s.skill, s.goal_tolerance, s.max_speed);
  if (const CameraSection* c = s.onboardCamera();
      c && !s.skill.isExplicit("push_yaw_window") && (push || std::filesystem::exists(c->intrinsics)))
    applyOnboardSkillDefault(s.skill, loadCameraIntrinsics(c->intrinsics));
  if (s.skill.v_max > s.max_speed)
    controller.fail("v_max", "must not exceed robot.max_speed (" + std::to_string(s.max_speed) + ")");

  s.planner = planning::plannerParamsFromYaml(r.childOrEmpty("planner"));
  s.corridor = planning::corridorOptionsFromYaml(r.childOrEmpty("corridor"));
  s.monitor = robot_io::loadCollisionMonitorParams(r.childOrEmpty("collision_monitor"));
  s.monitor.deceleration = s.robot.safety.max_linear_accel;
  loadSim(r.childOrEmpty("sim"), s.sim, s.robot_radius);
  if (!r.childOrEmpty("planner").has("seed")) s.planner.seed = s.sim.seed;
  loadRoomObjects(r, s.objects, s.receptacle);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const RoomObject& o = s.objects[i];
    const std::string key = "objects[" + std::to_string(i) + "]";
    if (o.tag == s.tags.robot.id) r.fail(key + ".tag", "is the robot's tag (" + std::to_string(o.tag) + ")");
    for (const auto& a : s.tags.anchors)
      if (a.id == o.tag) r.fail(key + ".tag", "is an anchor's tag (" + std::to_string(o.tag) + ")");
    if (o.goal) requireGoalOnMap(*o.goal, s.map, r.where(key + ".goal"));
  }

  if (more) more(r);
  r.rejectUnreadKeys();
  return s;
}

std::vector<const CameraSection*> Scene::fixedCameras() const {
  std::vector<const CameraSection*> fixed;
  for (const CameraSection& c : cameras)
    if (c.fixed()) fixed.push_back(&c);
  return fixed;
}

const CameraSection* Scene::overheadCamera() const {
  for (const CameraSection& c : cameras)
    if (c.looksDown()) return &c;
  return nullptr;
}

const CameraSection* Scene::onboardCamera() const {
  for (const CameraSection& c : cameras)
    if (c.onboard()) return &c;
  return nullptr;
}

CameraSection* Scene::overheadCamera() { return const_cast<CameraSection*>(std::as_const(*this).overheadCamera()); }
CameraSection* Scene::onboardCamera() { return const_cast<CameraSection*>(std::as_const(*this).onboardCamera()); }

std::filesystem::path dataDir() {
  if (std::filesystem::exists(CP_DATA_DIR)) return CP_DATA_DIR;
  return std::filesystem::path("data");
}

std::filesystem::path defaultScenePath() { return dataDir() / "scene.yaml"; }

}  // namespace cp::pipeline
