// Every object of a room by its tag on the simulator's overhead view
// (sim::RenderScene::room_tag_ids): three boxes, each with its own tag,
// found where the world has them (position and yaw), with the age of the
// frame; an object taken away keeps its last fix and ages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "fixtures/default_scene.hpp"
#include "perception/floor_pose.hpp"
#include "perception/room_tags.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::perception {
namespace {

sim::ObjectSpec box(const std::string& name) {
  sim::ObjectSpec o;
  o.name = name;
  o.parts = {sim::makeBoxPart(0.30, 0.26)};
  o.height = 0.2;
  sim::finalizeObjectSpec(o, name);
  return o;
}

TEST(RoomTags, EveryObjectIsFoundByItsTagWithItsYawAndAge) {
  const CameraIntrinsics intr = test::defaultCamera(false);
  const CameraModel cam(intr);
  const Eigen::Isometry3d T_wc = sim::OverheadRenderer::lookDownFrom(3.0, 2.5, 3.0);
  TagLayout layout = test::defaultLayout();
  layout.object.size = 0.10;
  const std::vector<int> ids{layout.object.id, 21, 22};
  sim::RenderScene rs;
  rs.robot_tag = {layout.robot.id, layout.robot.size, layout.robot.height, 0.0, Vec2::Zero()};
  rs.object_tag = {layout.object.id, layout.object.size, 0.0, 0.0, Vec2::Zero()};
  for (const auto& a : layout.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
  rs.room_tag_ids = ids;
  sim::OverheadRenderer renderer(intr, T_wc, rs, sim::RenderParams{});
  sim::World world(sim::WorldParams{}, box("a"), nullptr, {1.4, 1.4, 0.4}, {3.3, 3.1, -0.7}, 1);
  world.addObject(box("b"), {2.4, 3.4, 1.1});
  world.addObject(box("c"), {4.0, 1.9, 2.6});
  DetectorParams dp;
  dp.decimate = 1.0f;
  TagDetector detector(dp);
  const cv::Mat img = renderer.render(world);
  const auto dets = detector.detect(img);
  const FloorCalibration floor = estimateFloorFromAnchors(dets, layout, cam);
  std::vector<RoomTagSpec> specs;
  for (int i = 0; i < 3; ++i) specs.push_back({ids[static_cast<std::size_t>(i)], 0.2, world.objectRadius(i)});
  RoomTagTracker tracker(layout, specs);
  tracker.addFrame(dets, cam, floor.T_world_camera, 1.0);
  const std::vector<RoomObjectEstimate> room = tracker.at(1.25);
  ASSERT_EQ(room.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const RoomObjectEstimate& e = room[static_cast<std::size_t>(i)];
    const Pose2 truth = world.objectPose(i);
    const double p_err = (e.position - truth.position()).norm();
    const double y_err = std::abs(angleDiff(e.yaw, truth.yaw));
    std::printf("[measured] object %d (tag %d): position error %.4f m, yaw error %.4f rad\n", i, e.id, p_err, y_err);
    ASSERT_TRUE(e.valid) << "tag " << e.id;
    EXPECT_EQ(e.id, ids[static_cast<std::size_t>(i)]);
    EXPECT_LT(p_err, 0.01);
    EXPECT_LT(y_err, 0.02);
    EXPECT_NEAR(e.age, 0.25, 1e-9);
    EXPECT_DOUBLE_EQ(e.radius, world.objectRadius(i));
  }
  // c taken away: its last fix stays and ages; the others are seen afresh.
  world.removeObject(2);
  tracker.addFrame(detector.detect(renderer.render(world)), cam, floor.T_world_camera, 2.0);
  const std::vector<RoomObjectEstimate> later = tracker.at(2.0);
  EXPECT_NEAR(later[0].age, 0.0, 1e-9);
  EXPECT_NEAR(later[1].age, 0.0, 1e-9);
  EXPECT_TRUE(later[2].valid);
  EXPECT_NEAR(later[2].age, 1.0, 1e-9);
}

}  // namespace
}  // namespace cp::perception
