// A room looked at through the overhead camera (RoomSighting): the
// embedded scene's camera (data/camera_overhead.yaml, 4 m up) and tags over
// the simulator's rendered view of three objects, each with its own tag on
// its own top; the camera's pose from the anchors of the first frame, or
// given; a frame it cannot use places nobody.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "core/camera_info.hpp"
#include "default_objects.hpp"
#include "perception/tag_layout.hpp"
#include "pipeline/room_sighting.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

perception::TagLayout sceneLayout() {
  perception::TagLayout l;
  l.family = "tag36h11";
  l.robot = {0, 0.24, 0.30, 0.0, Vec2::Zero()};
  l.object = {1, 0.16, 0.25, 0.0, Vec2::Zero()};
  l.anchors = {{10, 0.20, 0.45, 0.45, 0.0}, {11, 0.20, 5.55, 0.45, 0.0}, {12, 0.20, 2.50, 4.50, 0.0},
               {13, 0.20, 5.55, 4.55, 0.0}};
  return l;
}

struct Room {
  CameraIntrinsics intrinsics = loadCameraIntrinsics(std::string(CP_SOURCE_DIR) + "/data/camera_overhead.yaml");
  Eigen::Isometry3d T_world_camera = sim::OverheadRenderer::lookDownFrom(3.0, 2.5, 4.0);
  perception::TagLayout layout = sceneLayout();
  std::vector<int> tags{1, 2, 3};
  sim::World world{sim::WorldParams{}, test::defaultObject("large_box"), nullptr, {0.5, 1.0, 0.0}, {1.3, 1.1, 0.3}, 1};
  std::unique_ptr<sim::OverheadRenderer> renderer;

  Room() {
    world.addObject(test::defaultObject("heavy_box"), {2.6, 3.6, -0.8});
    world.addObject(test::defaultObject("large_box"), {4.9, 1.4, 2.2});
    sim::RenderScene rs;
    rs.robot_tag = {layout.robot.id, layout.robot.size, layout.robot.height, 0.0, Vec2::Zero()};
    rs.object_tag = {layout.object.id, layout.object.size, 0.0, 0.0, Vec2::Zero()};  // each on its own top
    for (const auto& a : layout.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
    rs.room_tag_ids = tags;
    renderer = std::make_unique<sim::OverheadRenderer>(intrinsics, T_world_camera, rs, sim::RenderParams{});
  }
  std::vector<perception::RoomTagSpec> specs() const {
    std::vector<perception::RoomTagSpec> s;
    for (int i = 0; i < world.objectCount(); ++i)
      s.push_back({tags[static_cast<std::size_t>(i)], world.object(i).height, world.objectRadius(i)});
    return s;
  }
};

void expectEveryObjectWhereItIs(const Room& room, const std::vector<perception::RoomObjectEstimate>& seen,
                                const char* what) {
  ASSERT_EQ(seen.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const perception::RoomObjectEstimate& e = seen[static_cast<std::size_t>(i)];
    ASSERT_TRUE(e.valid) << what << ": tag " << e.id;
    const double p_err = (e.position - room.world.objectCentre(i)).norm();
    const double y_err = std::abs(angleDiff(e.yaw, room.world.objectPose(i).yaw));
    std::printf("[measured] %s: object %d (tag %d): position error %.4f m, yaw error %.4f rad\n", what, i, e.id,
                p_err, y_err);
    EXPECT_LT(p_err, 0.01) << what << ": object " << i;
    EXPECT_LT(y_err, 0.02) << what << ": object " << i;
    EXPECT_NEAR(e.age, 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(e.radius, room.world.objectRadius(i));
  }
}

}  // namespace

TEST(RoomSighting, EveryObjectFromOneFrameWithTheCameraPoseFromTheAnchors) {
  Room room;
  RoomSighting sighting(room.layout, room.specs(), OverheadCameraSpec{room.intrinsics, std::nullopt});
  EXPECT_FALSE(sighting.floorKnown());
  ASSERT_TRUE(sighting.look(room.renderer->render(room.world), 2.0));
  ASSERT_TRUE(sighting.floorKnown());
  EXPECT_LT((sighting.floor().T_world_camera.translation() - room.T_world_camera.translation()).norm(), 0.02);
  expectEveryObjectWhereItIs(room, sighting.at(2.0), "anchors");
}

TEST(RoomSighting, EveryObjectWithTheCameraPoseGiven) {
  Room room;
  perception::FloorCalibration floor;
  floor.T_world_camera = room.T_world_camera;
  room.layout.anchors.clear();  // none needed
  RoomSighting sighting(room.layout, room.specs(), OverheadCameraSpec{room.intrinsics, floor});
  ASSERT_TRUE(sighting.look(room.renderer->render(room.world), 1.0));
  expectEveryObjectWhereItIs(room, sighting.at(1.0), "given");
  // The second object shoved 0.4 m: the next frame has it where it lies now.
  room.world.setPushedObject(1);
  room.world.setObjectPose({2.9, 3.3, -0.5});
  room.world.setPushedObject(0);
  ASSERT_TRUE(sighting.look(room.renderer->render(room.world), 1.5));
  expectEveryObjectWhereItIs(room, sighting.at(1.5), "moved");
}

TEST(RoomSighting, AFrameItCannotUsePlacesNobody) {
  Room room;
  RoomSighting sighting(room.layout, room.specs(), OverheadCameraSpec{room.intrinsics, std::nullopt});
  // A frame of the wrong size is refused; a blank one shows no anchors.
  EXPECT_FALSE(sighting.look(cv::Mat(8, 8, CV_8UC3, cv::Scalar(150, 150, 150)), 1.0));
  EXPECT_EQ(sighting.framesRefused(), 1);
  EXPECT_FALSE(sighting.look(cv::Mat(room.intrinsics.height, room.intrinsics.width, CV_8UC3, cv::Scalar(150, 150, 150)), 1.1));
  EXPECT_FALSE(sighting.floorKnown());
  for (const perception::RoomObjectEstimate& e : sighting.at(1.2)) EXPECT_FALSE(e.valid);
  // The view of the room then places every object.
  ASSERT_TRUE(sighting.look(room.renderer->render(room.world), 1.3));
  for (const perception::RoomObjectEstimate& e : sighting.at(1.3)) EXPECT_TRUE(e.valid) << "tag " << e.id;
}
