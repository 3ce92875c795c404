#include "scene.hpp"

#include "common_options.hpp"
#include "core/errors.hpp"
#include "eval/trial_runner.hpp"

namespace cp::app {

namespace {
Pose2 readPose(const YamlReader& r, const std::string& key, const Pose2& fallback) {
  if (!r.has(key)) return fallback;
  const auto v = r.get<std::vector<double>>(key);
  if (v.size() != 2 && v.size() != 3) r.fail(key, "expected [x, y] or [x, y, yaw]");
  for (double x : v)
    if (!std::isfinite(x)) r.fail(key, "contains a non-finite number");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}
}  // namespace

Scene loadScene(const std::filesystem::path& file) {
  const YamlReader r = YamlReader::fromFile(file);
  Scene s;
  s.file = file;
  s.map = r.getPath("map");
  if (!std::filesystem::exists(s.map)) r.fail("map", "file not found: " + s.map.string());
  if (r.has("goal")) {
    const Pose2 g = readPose(r, "goal", {});
    s.goal = Vec2(g.x, g.y);
  }

  const YamlReader cam = r.child("camera");
  s.camera.source = cam.get<std::string>("source", s.camera.source);
  s.camera.mount = cam.get<std::string>("mount", s.camera.mount);
  if (s.camera.mount != "overhead" && s.camera.mount != "onboard")
    cam.fail("mount", "must be overhead or onboard (got '" + s.camera.mount + "')");
  s.camera.intrinsics = cam.getPath("intrinsics");
  if (!std::filesystem::exists(s.camera.intrinsics)) cam.fail("intrinsics", "file not found: " + s.camera.intrinsics.string());
  if (cam.has("floor")) s.camera.floor = cam.getPath("floor");

  s.tags = perception::loadTagLayout(r.child("tags"));

  const YamlReader robot = r.childOrEmpty("robot");
  s.robot_radius = requirePositive(robot.get<double>("radius", s.robot_radius), robot.where("radius"));
  s.robot = robot_io::loadRobotConfig(robot);
  s.max_speed = requirePositive(robot.get<double>("max_speed", s.max_speed), robot.where("max_speed"));

  const YamlReader object = r.childOrEmpty("object");
  if (object.has("radius")) {
    const std::string v = object.get<std::string>("radius");
    if (v != "auto") s.object_radius = requirePositive(object.get<double>("radius"), object.where("radius"));
  }

  s.goal_tolerance = requirePositive(r.get<double>("goal_tolerance", s.goal_tolerance), r.where("goal_tolerance"));
  const YamlReader controller = r.childOrEmpty("controller");
  s.skill = control::loadSkillParams(controller);
  if (!controller.has("goal_tolerance")) s.skill.goal_tolerance = eval::kSkillStopFraction * s.goal_tolerance;
  if (!controller.has("v_max")) s.skill.v_max = s.max_speed;

  const YamlReader sim = r.childOrEmpty("sim");
  s.sim.object = sim.get<std::string>("object", s.sim.object);
  s.sim.objects = sim.has("objects") ? sim.getPath("objects") : dataDir() / "objects.yaml";
  s.sim.robot_start = readPose(sim, "robot_start", s.sim.robot_start);
  s.sim.object_start = readPose(sim, "object_start", s.sim.object_start);
  const YamlReader simcam = sim.childOrEmpty("camera");
  s.sim.camera_x = simcam.get<double>("x", s.sim.camera_x);
  s.sim.camera_y = simcam.get<double>("y", s.sim.camera_y);
  s.sim.camera_height = requirePositive(simcam.get<double>("height", s.sim.camera_height), simcam.where("height"));
  s.sim.camera_yaw = simcam.get<double>("yaw", s.sim.camera_yaw);
  s.sim.sensing = sim.get<std::string>("sensing", s.sim.sensing);
  if (s.sim.sensing != "vision" && s.sim.sensing != "noisy" && s.sim.sensing != "perfect")
    sim.fail("sensing", "must be vision, noisy or perfect (got '" + s.sim.sensing + "')");
  s.sim.time_limit = requirePositive(sim.get<double>("time_limit", s.sim.time_limit), sim.where("time_limit"));
  s.sim.control_rate = requirePositive(sim.get<double>("control_rate", s.sim.control_rate), sim.where("control_rate"));
  s.sim.seed = sim.get<std::uint64_t>("seed", s.sim.seed);
  return s;
}

std::filesystem::path defaultScenePath() { return dataDir() / "scene.yaml"; }

}  // namespace cp::app
