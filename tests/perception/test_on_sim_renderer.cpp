// The whole overhead chain on the simulator's renderer (sim::OverheadRenderer,
// a different implementation from this folder's synthetic scenes): the
// demo room's camera, anchors and tags; every object of data/objects.yaml.
// Checks the conventions the two modules share (tag geometry, pixel centres,
// mounting) as much as the accuracy.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "fixtures/default_scene.hpp"
#include "perception/object_footprint.hpp"
#include "perception/pose_estimator.hpp"
#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::perception {
namespace {

TEST(OnSimRenderer, RobotObjectAndRadiusOfEveryObject) {
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  const CameraIntrinsics intr = test::defaultCamera(false);
  const CameraModel cam(intr);
  const Eigen::Isometry3d T_wc = sim::OverheadRenderer::lookDownFrom(3.0, 2.5, 3.0);
  TagLayout layout = test::defaultLayout();
  // A 0.10 m object tag (a small one) fits the tops of most of
  // the object set; 16 px wide, so quads are searched at full resolution.
  layout.object.size = 0.10;
  sim::RenderScene rs;
  rs.robot_tag = {layout.robot.id, layout.robot.size, layout.robot.height, 0.0, Vec2::Zero()};
  rs.object_tag = {layout.object.id, layout.object.size, 0.0, 0.0, Vec2::Zero()};  // on the object's top
  for (const auto& a : layout.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
  sim::RenderParams rp;
  sim::OverheadRenderer renderer(intr, T_wc, rs, rp);
  BackgroundModel bg;
  bg.setBackground(renderer.renderBackground());
  DetectorParams dp;
  dp.decimate = 1.0f;
  TagDetector detector(dp);
  const cp::Pose2 robot{1.6, 1.4, 0.4};
  const cp::Pose2 object{3.3, 3.1, -0.7};
  int checked_radius = 0, unseen = 0;
  for (const auto& spec : objects) {
    sim::World world(sim::WorldParams{}, spec, nullptr, robot, object, 1);
    const cv::Mat img = renderer.render(world);
    const auto dets = detector.detect(img);
    const FloorCalibration floor = estimateFloorFromAnchors(dets, layout, cam);
    layout.object.height = spec.height;
    const OverheadObservation obs = OverheadPoseEstimator(cam, layout, floor).estimate(dets, 0.0);
    ASSERT_TRUE(obs.robot_seen) << spec.name;
    const double r_true = world.objectRadius();
    if (!obs.object_seen) {
      // The renderer draws the tag only on the object's top: on a top narrower
      // than the tag with its white ring, the tag has no quiet zone and
      // cannot be detected. Such objects need a smaller tag in their scene.
      if (std::getenv("CP_DUMP")) cv::imwrite("/tmp/sim_" + spec.name + ".png", img);
      std::printf("%-20s object tag not seen (bounding radius %.3f m, %.2f m tag)\n",
                  spec.name.c_str(), r_true, layout.object.size);
      ++unseen;
      continue;
    }
    const double robot_err = (obs.robot.position() - robot.position()).norm();
    const double yaw_err = rad2deg(std::abs(angleDiff(obs.robot.yaw, robot.yaw)));
    const double tag_err = (obs.object_tag.tag_centre - world.objectPose().position()).norm();
    const ObjectFootprint f =
        estimateObjectFootprint(img, bg, cam, floor.T_world_camera, obs.object_tag.tag_centre, obs.object_tag.tag_yaw,
                                spec.height, {true, obs.robot.position(), 0.23, layout.robot.height}, 0.2);
    const double r_err = (f.radius - r_true) / r_true;
    const double c_err = (f.centre - world.objectCentre()).norm();
    std::printf("%-20s robot %.4f m %.3f deg, tag %.4f m; r %.3f (true %.3f, %+.1f %%) centre %.4f m %s\n",
                spec.name.c_str(), robot_err, yaw_err, tag_err, f.radius, r_true, 100 * r_err, c_err,
                f.reason.c_str());
    EXPECT_LT(robot_err, 0.01) << spec.name;
    EXPECT_LT(yaw_err, 1.0) << spec.name;
    EXPECT_LT(tag_err, 0.01) << spec.name;
    // The radius is only measurable when the object's top is clearly larger
    // than its tag with the white ring.
    if (r_true >= 0.12) {
      ++checked_radius;
      EXPECT_TRUE(f.trustworthy) << spec.name << ": " << f.reason;
      EXPECT_LT(std::abs(r_err), 0.10) << spec.name;
      EXPECT_LT(c_err, 0.01) << spec.name;
    }
  }
  EXPECT_GE(checked_radius, 4);
  EXPECT_LE(unseen, static_cast<int>(objects.size()) / 2);
}

// Far from the camera's nadir the side-wall test walks long segments across
// the top face; the grey edges inside the tag (foreground holes) used to cut
// them and drop most of the face: fill 0.26 for the embedded scene's box.
TEST(OnSimRenderer, TheTagsHolesDoNotCutTheTopFaceFarFromTheNadir) {
  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  const auto box = std::find_if(objects.begin(), objects.end(), [](const auto& o) { return o.name == "large_box"; });
  ASSERT_NE(box, objects.end());
  const CameraIntrinsics intr = test::defaultCamera(false);
  const CameraModel cam(intr);
  const Eigen::Isometry3d T_wc = sim::OverheadRenderer::lookDownFrom(3.0, 2.5, 4.0);
  TagLayout layout = test::defaultLayout();
  layout.object.size = 0.16;
  layout.object.height = box->height;
  sim::RenderScene rs;
  rs.robot_tag = {layout.robot.id, layout.robot.size, layout.robot.height, 0.0, Vec2::Zero()};
  rs.object_tag = {layout.object.id, layout.object.size, 0.0, 0.0, Vec2::Zero()};
  for (const auto& a : layout.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
  sim::OverheadRenderer renderer(intr, T_wc, rs, sim::RenderParams{});
  BackgroundModel bg;
  bg.setBackground(renderer.renderBackground());
  sim::World world(sim::WorldParams{}, *box, nullptr, {0.38, 1.0, 0.0}, {1.10, 1.0, 0.0}, 1);
  const cv::Mat img = renderer.render(world);
  DetectorParams dp;
  dp.decimate = 1.0f;
  const auto dets = TagDetector(dp).detect(img);
  const FloorCalibration floor = estimateFloorFromAnchors(dets, layout, cam);
  const OverheadObservation obs = OverheadPoseEstimator(cam, layout, floor).estimate(dets, 0.0);
  ASSERT_TRUE(obs.object_seen);
  const ObjectFootprint f =
      estimateObjectFootprint(img, bg, cam, floor.T_world_camera, obs.object_tag.tag_centre, obs.object_tag.tag_yaw,
                              box->height, {true, obs.robot.position(), 0.23, layout.robot.height}, 0.2);
  const double true_fill = 0.30 * 0.25 / (M_PI * world.objectRadius() * world.objectRadius());
  std::printf("[measured] box 2.4 m from the nadir: fill %.2f (top face %.2f), radius %.4f m (true %.4f), centre "
              "%.4f m off\n",
              f.fill, true_fill, f.radius, world.objectRadius(), (f.centre - world.objectCentre()).norm());
  ASSERT_TRUE(f.trustworthy) << f.reason;
  EXPECT_GT(f.fill, 0.85 * true_fill);
  EXPECT_LT(std::abs(f.radius - world.objectRadius()), 0.005);
  EXPECT_LT((f.centre - world.objectCentre()).norm(), 0.005);
}

TEST(ObjectFootprint, TheMedianOfSeveralViewsTakesEachComponentsMiddleValue) {
  std::vector<ObjectFootprint> views(3);
  const double radii[] = {0.20, 0.19, 0.30}, ox[] = {0.01, 0.05, 0.02}, oy[] = {-0.01, 0.00, 0.04};
  for (int i = 0; i < 3; ++i) {
    views[i].trustworthy = true;
    views[i].radius = radii[i];
    views[i].offset_tag = {ox[i], oy[i]};
  }
  const ObjectFootprint m = medianFootprint(views);
  EXPECT_TRUE(m.trustworthy);
  EXPECT_DOUBLE_EQ(m.radius, 0.20);
  EXPECT_DOUBLE_EQ(m.offset_tag.x(), 0.02);
  EXPECT_DOUBLE_EQ(m.offset_tag.y(), 0.00);
  EXPECT_THROW(medianFootprint({}), cp::InputError);
}

}  // namespace
}  // namespace cp::perception
