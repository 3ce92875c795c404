#include "pipeline/camera_section.hpp"

#include <cmath>
#include <set>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/tag_mount.hpp"

namespace cp::pipeline {

namespace {

const std::vector<std::string> kMounts{"overhead", "wall", "onboard"};

std::vector<ParamDecl<CameraSection>> declareCamera() {
  using C = CameraSection;
  return {
      {"name", &C::name, 0, 0, "", "unique in the scene; default the mount (`<mount>_2` for a mount's second camera)"},
      {"source", &C::source, 0, 0, "", "device index, video file, MJPEG/HTTP URL, or sim (the rendered camera)"},
      {"mount", &C::mount, 0, 0, "", "overhead: fixed, looking straight down; wall: fixed, oblique; onboard: on the robot",
       &kMounts},
      {"latency", &C::latency, 0.0, 1.0, "s", "from exposure to the frame's arrival (its stamp is arrival minus this)"},
  };
}

// The camera sits on the base: within a metre of its centre, below 2 m,
// and a pitch beyond straight down or up is a typo.
std::vector<ParamDecl<OnRobotPose>> declareOnRobot() {
  using P = OnRobotPose;
  return {
      {"x", &P::x, -1.0, 1.0, "m", "forward of the robot's centre"},
      {"y", &P::y, -1.0, 1.0, "m", "left of the robot's centre"},
      {"z", &P::z, 0.0, 2.0, "m", "above the floor"},
      {"roll", &P::roll, -kPi, kPi, "rad", "about the camera's forward axis"},
      {"pitch", &P::pitch, -kPi / 2, kPi / 2, "rad", "> 0 looks down"},
      {"yaw", &P::yaw, -kPi, kPi, "rad", "0 looks along the robot's x axis"},
  };
}

// A camera's frame rate in simulation: above 200 Hz it renders faster than any real one.
constexpr double kMaxFps = 200.0;

std::vector<ParamDecl<FixedCameraSim>> declareOverheadSim() {
  using S = FixedCameraSim;
  return {
      {"x", &S::x, -1e3, 1e3, "m", "the floor point straight below the camera"},
      {"y", &S::y, -1e3, 1e3, "m", "the floor point straight below the camera"},
      {"height", &S::height, 0.3, 30.0, "m", "above the floor"},
      {"yaw", &S::yaw, -10.0, 10.0, "rad", "the image x axis from world +x (0: a map view)"},
      {"fps", &S::fps, 0.0, kMaxFps, "Hz", "frames rendered; 0: one every control tick"},
  };
}

std::vector<ParamDecl<FixedCameraSim>> declareWallSim() {
  using S = FixedCameraSim;
  return {
      {"x", &S::x, -1e3, 1e3, "m", "the camera's position"},
      {"y", &S::y, -1e3, 1e3, "m", "the camera's position"},
      {"z", &S::z, 0.3, 30.0, "m", "the camera's height above the floor"},
      {"look_at_x", &S::look_at_x, -1e3, 1e3, "m", "the floor point on the optical axis"},
      {"look_at_y", &S::look_at_y, -1e3, 1e3, "m", "the floor point on the optical axis"},
      {"fps", &S::fps, 0.0, kMaxFps, "Hz", "frames rendered; 0: one every control tick"},
  };
}

// A camera too close above its floor point to look down at it, or looking
// almost horizontally: the renderer and the floor pose would degrade silently.
void checkWallSim(const YamlReader& sim, const FixedCameraSim& s) {
  const double reach = std::hypot(s.look_at_x - s.x, s.look_at_y - s.y);
  if (reach < 1e-3) sim.fail("look_at_x", "the floor point is straight below the camera: use mount: overhead");
  // Below 5 degrees under the horizon the floor is a sliver of the image.
  if (std::atan2(s.z, reach) < 5.0 * kPi / 180.0)
    sim.fail("look_at_x", "looks at the floor less than 5 degrees below the horizon (z " + declaredNumberText(s.z) +
                              " m, " + declaredNumberText(reach) + " m away)");
}

}  // namespace

FixedCameraSim overheadSimDefaults() { return FixedCameraSim{}; }

FixedCameraSim wallSimDefaults() {
  FixedCameraSim s;
  s.x = 0.0, s.y = 0.0, s.z = 2.5;
  s.look_at_x = 3.0, s.look_at_y = 2.5;
  return s;
}

const std::vector<ParamDecl<CameraSection>>& cameraDecls() {
  static const auto d = declareCamera();
  return d;
}
const std::vector<ParamDecl<OnRobotPose>>& onRobotDecls() {
  static const auto d = declareOnRobot();
  return d;
}
const std::vector<ParamDecl<FixedCameraSim>>& overheadSimDecls() {
  static const auto d = declareOverheadSim();
  return d;
}
const std::vector<ParamDecl<FixedCameraSim>>& wallSimDecls() {
  static const auto d = declareWallSim();
  return d;
}

std::string cameraParamsMarkdownTable(const std::string& what) {
  if (what == "camera") return declaredMarkdownTable(cameraDecls());
  if (what == "camera.on_robot") return declaredMarkdownTable(onRobotDecls());
  if (what == "camera.sim.overhead") return declaredMarkdownTable(overheadSimDecls(), overheadSimDefaults());
  if (what == "camera.sim.wall") return declaredMarkdownTable(wallSimDecls(), wallSimDefaults());
  throw InputError("no camera parameter table '" + what + "'");
}

Eigen::Isometry3d CameraSection::robotToOptical() const {
  return cameraOpticalPose(on_robot.x, on_robot.y, on_robot.z, on_robot.roll, on_robot.pitch, on_robot.yaw);
}

Eigen::Isometry3d CameraSection::simulatedPose() const {
  Eigen::Matrix3d R;
  Eigen::Vector3d at;
  if (mount == "wall") {
    // The optical axis through the floor point, the image's x axis level.
    at = Eigen::Vector3d(sim.x, sim.y, sim.z);
    const Eigen::Vector3d forward = (Eigen::Vector3d(sim.look_at_x, sim.look_at_y, 0.0) - at).normalized();
    const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    R.col(0) = right;
    R.col(1) = forward.cross(right);  // image down
    R.col(2) = forward;
  } else {
    // Straight down; with yaw 0 the image's right is world +x and its up world +y.
    const double c = std::cos(sim.yaw), s = std::sin(sim.yaw);
    at = Eigen::Vector3d(sim.x, sim.y, sim.height);
    R.col(0) = Eigen::Vector3d(c, s, 0.0);
    R.col(1) = Eigen::Vector3d(s, -c, 0.0);
    R.col(2) = Eigen::Vector3d(0.0, 0.0, -1.0);
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = at;
  return T;
}

void loadCameraSection(const YamlReader& cam, CameraSection& c, bool whole, const FixedCameraSim& overhead_sim) {
  c = readDeclaredKeys(cam, cameraDecls(), c);
  if (whole || cam.has("intrinsics")) c.intrinsics = cam.getPath("intrinsics");
  if (whole && !std::filesystem::exists(c.intrinsics))
    cam.fail("intrinsics", "file not found: " + c.intrinsics.string());
  if (c.onboard()) {
    if (cam.has("floor")) cam.fail("floor", "an onboard camera has no fixed pose over the floor (use on_robot)");
    if (cam.has("sim")) cam.fail("sim", "an onboard camera's simulated pose is its on_robot");
    // A tool's onboard camera may have no pose yet: `calibrate on-robot` measures it.
    const YamlReader p = whole ? cam.child("on_robot") : cam.childOrEmpty("on_robot");
    c.on_robot = readDeclared(p, onRobotDecls(), c.on_robot);
    return;
  }
  if (cam.has("on_robot")) cam.fail("on_robot", "only for mount: onboard");
  const bool wall = c.mount == "wall";
  const YamlReader sim = cam.childOrEmpty("sim");
  c.sim = readDeclared(sim, wall ? wallSimDecls() : overheadSimDecls(), wall ? wallSimDefaults() : overhead_sim);
  if (wall) checkWallSim(sim, c.sim);
  if (cam.has("floor")) {
    if (cam.get<std::string>("floor") == "sim") {
      if (c.source != "sim") cam.fail("floor", "'sim' (the simulated camera's pose) needs source: sim (got '" + c.source + "')");
      c.floor_from_sim = true;
    } else {
      c.floor = cam.getPath("floor");
      if (whole && !std::filesystem::exists(*c.floor)) cam.fail("floor", "file not found: " + c.floor->string());
    }
  }
}

std::vector<CameraSection> loadCameraList(const YamlReader& r, bool whole, bool required,
                                          const FixedCameraSim& overhead_sim) {
  if (r.has("camera") && r.has("cameras"))
    r.fail("cameras", "give either camera: (one camera) or cameras: (a list), not both");
  std::vector<CameraSection> cameras;
  if (!required && !r.has("camera") && !r.has("cameras")) return cameras;
  const std::vector<YamlReader> entries = r.has("cameras") ? r.sequence("cameras") : std::vector{r.child("camera")};
  if (entries.empty()) r.fail("cameras", "expected at least one camera (got an empty list)");
  std::set<std::string> names;
  int onboard = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    CameraSection c;
    loadCameraSection(entries[i], c, whole, overhead_sim);
    if (c.onboard() && ++onboard > 1)
      entries[i].fail("mount", "a second onboard camera: the robot has one camera view in the fusion");
    if (c.name.empty()) {
      c.name = c.mount;
      for (int k = 2; names.count(c.name); ++k) c.name = c.mount + "_" + std::to_string(k);
    } else if (names.count(c.name)) {
      entries[i].fail("name", "'" + c.name + "' names an earlier camera too");
    }
    names.insert(c.name);
    cameras.push_back(std::move(c));
  }
  return cameras;
}

}  // namespace cp::pipeline
