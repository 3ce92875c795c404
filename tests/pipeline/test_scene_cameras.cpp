// The camera keys of a scene (docs/formats.md): `camera.mount: onboard`
// with `on_robot`, a `cameras:` list (overhead and onboard), object face
// tags and wall anchors. Each bad value is refused naming the file and the
// key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/tag_mount.hpp"
#include "pipeline/scene.hpp"
#include "formats_table.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

std::string readFile(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// data/<base> with `from` replaced by `to`, written beside the data.
std::filesystem::path variant(const std::string& base, const std::string& name, const std::string& from,
                              const std::string& to) {
  std::string text = readFile(std::filesystem::path(CP_SOURCE_DIR) / "data" / base);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto file = std::filesystem::path(CP_SOURCE_DIR) / "data" / ("test_cam_" + name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

std::string loadError(const std::filesystem::path& file) {
  std::string what;
  try {
    loadScene(file);
  } catch (const InputError& e) {
    what = e.what();
  }
  std::filesystem::remove(file);
  return what;
}

const std::string kOverheadCamera =
    "camera:\n  source: sim\n  mount: overhead\n  intrinsics: camera_overhead.yaml\n"
    "  latency: 0.05             # s from exposure to arrival (simulated too: docs/formats.md)\n"
    "  # no floor.yaml: the camera pose over the floor comes from the anchor tags\n";

}  // namespace

TEST(SceneCameras, TheOnboardSceneHasOneCameraOnTheRobot) {
  const Scene s = loadScene(dataDir() / "scene_onboard.yaml");
  ASSERT_NE(s.onboardCamera(), nullptr);
  EXPECT_EQ(s.overheadCamera(), nullptr);
  EXPECT_EQ(s.cameras.size(), 1u);
  const OnRobotPose& o = s.cameras.front().on_robot;
  EXPECT_DOUBLE_EQ(o.x, 0.10);
  EXPECT_DOUBLE_EQ(o.z, 0.30);
  EXPECT_DOUBLE_EQ(o.pitch, 0.30);
  // T_robot_optical is core/tag_mount.hpp's, so the renderer and the
  // perception agree: the optical axis points forward and down by the pitch.
  const Eigen::Isometry3d T = s.cameras.front().robotToOptical();
  EXPECT_TRUE(T.isApprox(cameraOpticalPose(0.10, 0.0, 0.30, 0.0, 0.30, 0.0)));
  const Eigen::Vector3d axis = T.linear().col(2);
  EXPECT_NEAR(std::atan2(-axis.z(), axis.x()), 0.30, 1e-9);
  EXPECT_EQ(s.tags.object_faces.size(), 4u);
  ASSERT_NE(s.tags.findObjectFace(2), nullptr);
  EXPECT_TRUE(s.tags.findObjectFace(2)->T_parent_tag.isApprox(uprightTag(-0.152, 0.0, 0.17, 3.14159265)));
  const perception::AnchorTag* wall = s.tags.findAnchor(22);
  ASSERT_NE(wall, nullptr);
  EXPECT_EQ(wall->mount, perception::AnchorTag::Mount::Wall);
  EXPECT_TRUE(wall->pose().isApprox(uprightTag(5.89, 2.60, 0.38, 3.14159265)));
  EXPECT_EQ(s.tags.findAnchor(10)->mount, perception::AnchorTag::Mount::Floor);
  ASSERT_TRUE(s.object_radius.has_value());
  EXPECT_DOUBLE_EQ(*s.object_radius, 0.19);
}

TEST(SceneCameras, ACameraOnTheRobotBoundsTheSteeringTurnByItsView) {
  // The push's steering turn (control's push_yaw_window) keeps the object in
  // the onboard camera's view: half its half field of view (70 deg -> 0.31 rad).
  const Scene onboard = loadScene(dataDir() / "scene_onboard.yaml");
  EXPECT_NEAR(onboard.skill.push_yaw_window, 0.5 * std::atan(320.0 / 457.0), 0.005);
  EXPECT_NEAR(loadScene(dataDir() / "scene_fused.yaml").skill.push_yaw_window, onboard.skill.push_yaw_window, 1e-12);
  // Without one the heading is free; a scene's own value is kept.
  EXPECT_EQ(loadScene(dataDir() / "scene.yaml").skill.push_yaw_window, control::SkillParams{}.push_yaw_window);
  const auto file = variant("scene_onboard.yaml", "yaw_window", "controller: {}", "controller: {push_yaw_window: 0.2}");
  EXPECT_EQ(loadScene(file).skill.push_yaw_window, 0.2);
  std::filesystem::remove(file);
}

TEST(SceneCameras, OneCameraMappingKeepsWorkingAsBefore) {
  const Scene s = loadScene(dataDir() / "scene.yaml");
  ASSERT_NE(s.overheadCamera(), nullptr);
  EXPECT_EQ(s.onboardCamera(), nullptr);
  EXPECT_EQ(s.overheadCamera(), &s.cameras.front());
  EXPECT_EQ(s.cameras.front().name, "overhead");
  EXPECT_FALSE(s.cameras.front().floor.has_value());
}

TEST(SceneCameras, ACamerasListFusesOverheadAndOnboard) {
  const std::string list =
      "cameras:\n"
      "  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml}\n"
      "  - {source: sim, mount: onboard, intrinsics: camera_onboard.yaml, latency: 0.05,\n"
      "     on_robot: {x: 0.1, z: 0.3, pitch: 0.3}}\n";
  const auto file = variant("scene.yaml", "list", kOverheadCamera, list);
  const Scene s = loadScene(file);
  std::filesystem::remove(file);
  ASSERT_NE(s.overheadCamera(), nullptr);
  ASSERT_NE(s.onboardCamera(), nullptr);
  EXPECT_EQ(s.overheadCamera(), &s.cameras.front());
  EXPECT_EQ(s.onboardCamera(), &s.cameras[1]);
  EXPECT_EQ(s.fixedCameras().size(), 1u);
  EXPECT_DOUBLE_EQ(s.onboardCamera()->latency, 0.05);
  EXPECT_DOUBLE_EQ(s.onboardCamera()->on_robot.y, 0.0);
}

TEST(SceneCameras, CameraAndCamerasTogetherAreRefusedNamingTheFile) {
  const std::string both = kOverheadCamera + "cameras:\n  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml}\n";
  const std::string e = loadError(variant("scene.yaml", "both", kOverheadCamera, both));
  EXPECT_NE(e.find("test_cam_both.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("cameras"), std::string::npos) << e;
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
}

TEST(SceneCameras, TwoOnboardCamerasAreRefused) {
  const std::string two =
      "cameras:\n"
      "  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml}\n"
      "  - {source: sim, mount: onboard, intrinsics: camera_onboard.yaml, on_robot: {z: 0.3}}\n"
      "  - {source: sim, mount: onboard, intrinsics: camera_onboard.yaml, on_robot: {z: 0.4}}\n";
  const std::string e = loadError(variant("scene.yaml", "two", kOverheadCamera, two));
  EXPECT_NE(e.find("cameras[2].mount"), std::string::npos) << e;
  EXPECT_NE(e.find("second onboard camera"), std::string::npos) << e;
}

TEST(SceneCameras, AListTakesAnyNumberOfFixedCamerasEachNamedOnce) {
  const std::string list =
      "cameras:\n"
      "  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml}\n"
      "  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml, sim: {x: 1.0, height: 3.5, fps: 15}}\n"
      "  - {source: sim, mount: wall, intrinsics: camera_overhead.yaml, floor: sim,\n"
      "     sim: {x: 3.0, y: 0.1, z: 2.5, look_at_x: 3.0, look_at_y: 2.6}}\n";
  const auto file = variant("scene.yaml", "three", kOverheadCamera, list);
  const Scene s = loadScene(file);
  std::filesystem::remove(file);
  ASSERT_EQ(s.cameras.size(), 3u);
  EXPECT_EQ(s.cameras[0].name, "overhead");
  EXPECT_EQ(s.cameras[1].name, "overhead_2");
  EXPECT_EQ(s.cameras[2].name, "wall");
  EXPECT_EQ(s.fixedCameras().size(), 3u);
  EXPECT_EQ(s.onboardCamera(), nullptr);
  // The first overhead camera hangs where sim.camera says, the second where its own sim: does.
  EXPECT_DOUBLE_EQ(s.cameras[0].sim.x, s.sim.camera.x);
  EXPECT_DOUBLE_EQ(s.cameras[1].sim.x, 1.0);
  EXPECT_DOUBLE_EQ(s.cameras[1].sim.y, s.sim.camera.y);
  EXPECT_DOUBLE_EQ(s.cameras[1].sim.fps, 15.0);
  EXPECT_TRUE(s.cameras[2].floor_from_sim);
  EXPECT_FALSE(s.cameras[2].looksDown());
  // The wall camera at its position, its optical axis through the floor point, its image x axis level.
  const Eigen::Isometry3d T = s.cameras[2].simulatedPose();
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(3.0, 0.1, 2.5)));
  const Eigen::Vector3d axis = T.linear().col(2);
  const Eigen::Vector3d to_point = (Eigen::Vector3d(3.0, 2.6, 0.0) - T.translation()).normalized();
  EXPECT_GT(axis.dot(to_point), 1.0 - 1e-9);
  EXPECT_NEAR(T.linear().col(0).z(), 0.0, 1e-12);
  EXPECT_GT(T.linear().col(1).dot(-Eigen::Vector3d::UnitZ()), 0.0);  // image down is world down-ish
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9);
}

TEST(SceneCameras, BadWallCamerasAndNamesAreRefusedNamingTheKey) {
  const std::string base =
      "cameras:\n"
      "  - {source: sim, mount: overhead, intrinsics: camera_overhead.yaml}\n"
      "  - {intrinsics: camera_overhead.yaml, ";
  const auto error = [&](const std::string& name, const std::string& rest) {
    const std::string entry = rest.find("mount:") == std::string::npos ? "mount: wall, " + rest : rest;
    const std::string full = entry.find("source:") == std::string::npos ? "source: sim, " + entry : entry;
    return loadError(variant("scene.yaml", name, kOverheadCamera, base + full + "}\n"));
  };
  const std::string height = error("wheight", "sim: {x: 1, height: 3}");
  EXPECT_NE(height.find("cameras[1].sim.height"), std::string::npos) << height;
  EXPECT_NE(height.find("unknown key"), std::string::npos) << height;
  const std::string z = error("wz", "sim: {z: 40}");
  EXPECT_NE(z.find("cameras[1].sim.z"), std::string::npos) << z;
  EXPECT_NE(z.find("(got 40)"), std::string::npos) << z;
  const std::string flat = error("wflat", "sim: {x: 0, y: 0, z: 0.5, look_at_x: 20, look_at_y: 0}");
  EXPECT_NE(flat.find("cameras[1].sim.look_at_x"), std::string::npos) << flat;
  const std::string below = error("wbelow", "sim: {x: 3, y: 2.5, look_at_x: 3, look_at_y: 2.5}");
  EXPECT_NE(below.find("mount: overhead"), std::string::npos) << below;
  const std::string mount = error("wmount", "mount: ceiling");
  EXPECT_NE(mount.find("cameras[1].mount"), std::string::npos) << mount;
  const std::string floor = error("wfloor", "source: '0', floor: sim");
  EXPECT_NE(floor.find("cameras[1].floor"), std::string::npos) << floor;
  const std::string name = error("wname", "name: overhead");
  EXPECT_NE(name.find("cameras[1].name"), std::string::npos) << name;
  const std::string on_robot = error("wonrobot", "on_robot: {z: 0.3}");
  EXPECT_NE(on_robot.find("cameras[1].on_robot"), std::string::npos) << on_robot;
}

TEST(SceneCameras, TheCameraTablesInTheFormatsAreTheDeclarations) {
  for (const std::string what : {"camera", "camera.on_robot", "camera.sim.overhead", "camera.sim.wall"})
    test::expectFormatsTable(what, "cameraParamsMarkdownTable_" + what, cameraParamsMarkdownTable(what));
}

TEST(SceneCameras, TheThreeCameraSceneIsTheFusedOnePlusAWallCamera) {
  const Scene fused = loadScene(dataDir() / "scene_fused.yaml");
  const Scene three = loadScene(std::filesystem::path(CP_SOURCE_DIR) / "tests/pipeline/data/scene_three_cameras.yaml");
  const auto canonical = [](const std::filesystem::path& p) { return std::filesystem::weakly_canonical(p); };
  EXPECT_EQ(canonical(three.map), canonical(fused.map));
  ASSERT_TRUE(three.goal && fused.goal);
  EXPECT_TRUE(three.goal->isApprox(*fused.goal));
  ASSERT_EQ(three.cameras.size(), fused.cameras.size() + 1);
  for (std::size_t i = 0; i < fused.cameras.size(); ++i) {
    const CameraSection &a = three.cameras[i], &b = fused.cameras[i];
    EXPECT_EQ(a.mount, b.mount);
    EXPECT_EQ(canonical(a.intrinsics), canonical(b.intrinsics));
    EXPECT_DOUBLE_EQ(a.latency, b.latency);
    EXPECT_TRUE(a.robotToOptical().isApprox(b.robotToOptical()));
    if (a.fixed()) {
      EXPECT_TRUE(a.simulatedPose().isApprox(b.simulatedPose()));
    }
  }
  EXPECT_EQ(three.cameras.back().mount, "wall");
  EXPECT_EQ(three.tags.anchors.size(), fused.tags.anchors.size());
  EXPECT_EQ(three.tags.object_faces.size(), fused.tags.object_faces.size());
  EXPECT_EQ(three.object_radius, fused.object_radius);
  EXPECT_EQ(three.sim.object, fused.sim.object);
  EXPECT_TRUE(three.sim.robot_start.position().isApprox(fused.sim.robot_start.position()));
  EXPECT_TRUE(three.sim.object_start.position().isApprox(fused.sim.object_start.position()));
  EXPECT_EQ(three.sim.seed, fused.sim.seed);
  EXPECT_DOUBLE_EQ(three.sim.onboard_fps, fused.sim.onboard_fps);
  EXPECT_DOUBLE_EQ(three.sim.obstacle_height, fused.sim.obstacle_height);
}

TEST(SceneCameras, OnRobotValuesAreRangeChecked) {
  const std::string e = loadError(variant("scene_onboard.yaml", "pitch", "pitch: 0.30", "pitch: 2.5"));
  EXPECT_NE(e.find("camera.on_robot.pitch"), std::string::npos) << e;
  const std::string e2 = loadError(variant("scene_onboard.yaml", "z", "z: 0.30, roll", "z: -1, roll"));
  EXPECT_NE(e2.find("camera.on_robot.z"), std::string::npos) << e2;
  const std::string e3 = loadError(variant("scene_onboard.yaml", "typo", "roll: 0.0,", "rol: 0.0,"));
  EXPECT_NE(e3.find("rol"), std::string::npos) << e3;
}

TEST(SceneCameras, AnOnboardCameraNeedsItsPoseOnTheRobot) {
  const std::string e = loadError(variant("scene_onboard.yaml", "nopose",
                                          "  on_robot: {x: 0.10, y: 0.0, z: 0.30, roll: 0.0, pitch: 0.30, yaw: 0.0}\n", ""));
  EXPECT_NE(e.find("camera.on_robot"), std::string::npos) << e;
}

TEST(SceneCameras, AutoRadiusWithOnlyAnOnboardCameraIsRefused) {
  const std::string e = loadError(variant("scene_onboard.yaml", "auto", "radius: 0.19", "radius: auto"));
  EXPECT_NE(e.find("object.radius"), std::string::npos) << e;
  EXPECT_NE(e.find("overhead"), std::string::npos) << e;
}

TEST(SceneCameras, BadAnchorMountsAndFaceTagsAreRefused) {
  const std::string e = loadError(variant("scene_onboard.yaml", "mount", "mount: wall, x: 2.99, y: 1.50",
                                          "mount: ceiling, x: 2.99, y: 1.50"));
  EXPECT_NE(e.find("tags.anchors[4].mount"), std::string::npos) << e;
  const std::string e2 =
      loadError(variant("scene_onboard.yaml", "floorz", "{id: 10, size: 0.20, x: 0.45", "{id: 10, size: 0.20, z: 1, x: 0.45"));
  EXPECT_NE(e2.find("tags.anchors[0].z"), std::string::npos) << e2;
  const std::string e3 = loadError(variant("scene_onboard.yaml", "dup", "{id: 3, size: 0.12", "{id: 2, size: 0.12"));
  EXPECT_NE(e3.find("used twice"), std::string::npos) << e3;
  const std::string e4 = loadError(variant("scene_onboard.yaml", "facez", "y: 0.0,    z: 0.17, yaw: 0.0", "y: 0.0,    z: 0.01, yaw: 0.0"));
  EXPECT_NE(e4.find("tags.object_faces[1].z"), std::string::npos) << e4;
}

namespace {

void expectSameMount(const perception::TagMount& a, const perception::TagMount& b, const std::string& what) {
  EXPECT_EQ(a.id, b.id) << what;
  EXPECT_DOUBLE_EQ(a.size, b.size) << what;
  EXPECT_DOUBLE_EQ(a.height, b.height) << what;
  EXPECT_DOUBLE_EQ(a.yaw_offset, b.yaw_offset) << what;
  EXPECT_TRUE(a.offset.isApprox(b.offset)) << what;
}

void expectSameAnchor(const perception::AnchorTag& a, const perception::AnchorTag& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_DOUBLE_EQ(a.size, b.size) << "anchor " << a.id;
  EXPECT_EQ(a.mount, b.mount) << "anchor " << a.id;
  EXPECT_TRUE(a.pose().isApprox(b.pose())) << "anchor " << a.id;
}

void expectSameCamera(const CameraSection& a, const CameraSection& b) {
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.mount, b.mount);
  EXPECT_EQ(a.intrinsics, b.intrinsics);
  EXPECT_EQ(a.floor, b.floor);
  EXPECT_DOUBLE_EQ(a.latency, b.latency);
  EXPECT_TRUE(a.robotToOptical().isApprox(b.robotToOptical())) << a.mount;
}

// What makes two scenes one room, one robot and one push.
void expectSamePush(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.map, b.map);
  ASSERT_TRUE(a.goal && b.goal);
  EXPECT_TRUE(a.goal->isApprox(*b.goal));
  EXPECT_DOUBLE_EQ(a.goal_tolerance, b.goal_tolerance);
  EXPECT_EQ(a.tags.family, b.tags.family);
  expectSameMount(a.tags.robot, b.tags.robot, "robot tag");
  expectSameMount(a.tags.object, b.tags.object, "object tag");
  EXPECT_DOUBLE_EQ(a.robot_radius, b.robot_radius);
  EXPECT_DOUBLE_EQ(a.max_speed, b.max_speed);
  EXPECT_EQ(a.skill.type, b.skill.type);
  EXPECT_EQ(a.sim.object, b.sim.object);
  EXPECT_EQ(a.sim.objects, b.sim.objects);
  EXPECT_TRUE(a.sim.robot_start.position().isApprox(b.sim.robot_start.position()));
  EXPECT_DOUBLE_EQ(a.sim.robot_start.yaw, b.sim.robot_start.yaw);
  EXPECT_TRUE(a.sim.object_start.position().isApprox(b.sim.object_start.position()));
  EXPECT_DOUBLE_EQ(a.sim.object_start.yaw, b.sim.object_start.yaw);
  EXPECT_EQ(a.sim.sensing, b.sim.sensing);
  EXPECT_DOUBLE_EQ(a.sim.time_limit, b.sim.time_limit);
  EXPECT_DOUBLE_EQ(a.sim.control_rate, b.sim.control_rate);
  EXPECT_EQ(a.sim.seed, b.sim.seed);
}

}  // namespace

// The scene format has no include, so data/scene_fused.yaml repeats
// data/scene.yaml (the overhead camera and its placement) and
// data/scene_onboard.yaml (the camera on the robot, the face tags, the wall
// anchors, the walls' height): this fails as soon as one of the three drifts.
TEST(SceneCameras, TheFusedSceneIsTheOtherTwoTogether) {
  const Scene over = loadScene(dataDir() / "scene.yaml");
  const Scene on = loadScene(dataDir() / "scene_onboard.yaml");
  const Scene both = loadScene(dataDir() / "scene_fused.yaml");
  expectSamePush(both, over);
  expectSamePush(both, on);
  ASSERT_NE(both.overheadCamera(), nullptr);
  ASSERT_NE(both.onboardCamera(), nullptr);
  expectSameCamera(*both.overheadCamera(), *over.overheadCamera());
  expectSameCamera(*both.onboardCamera(), *on.onboardCamera());
  EXPECT_TRUE(both.overheadCamera()->simulatedPose().isApprox(over.overheadCamera()->simulatedPose()));
  EXPECT_DOUBLE_EQ(both.sim.obstacle_height, on.sim.obstacle_height);
  EXPECT_DOUBLE_EQ(both.sim.onboard_fps, on.sim.onboard_fps);
  // The radius as in the overhead scene (auto: the overhead footprint).
  EXPECT_EQ(both.object_radius, over.object_radius);
  // Every tag of the onboard scene, whose floor anchors are the overhead scene's.
  ASSERT_EQ(both.tags.object_faces.size(), on.tags.object_faces.size());
  for (std::size_t i = 0; i < on.tags.object_faces.size(); ++i) {
    EXPECT_EQ(both.tags.object_faces[i].id, on.tags.object_faces[i].id);
    EXPECT_DOUBLE_EQ(both.tags.object_faces[i].size, on.tags.object_faces[i].size);
    EXPECT_TRUE(both.tags.object_faces[i].T_parent_tag.isApprox(on.tags.object_faces[i].T_parent_tag));
  }
  ASSERT_EQ(both.tags.anchors.size(), on.tags.anchors.size());
  for (std::size_t i = 0; i < on.tags.anchors.size(); ++i) expectSameAnchor(both.tags.anchors[i], on.tags.anchors[i]);
  for (const perception::AnchorTag& a : over.tags.anchors) {
    const perception::AnchorTag* b = both.tags.findAnchor(a.id);
    ASSERT_NE(b, nullptr) << "anchor " << a.id;
    expectSameAnchor(*b, a);
  }
}
