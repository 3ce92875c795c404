#include "push_sequence.hpp"

#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::perception::test {

PushSequence renderPushSequence(const PushSequenceParams& p) {
  PushSequence seq;
  const double scale = p.width / 1280.0;
  seq.intrinsics.width = p.width;
  seq.intrinsics.height = static_cast<int>(720 * scale);
  seq.intrinsics.name = "overhead";
  seq.intrinsics.K = {448.0 * scale, 0.0, 640.0 * scale, 0.0, 448.0 * scale, 360.0 * scale, 0.0, 0.0, 1.0};
  seq.intrinsics.D = {-0.02, 0.004, 0.0, 0.0, 0.0};
  seq.T_world_camera = sim::OverheadRenderer::lookDownFrom(3.0, 2.5, p.camera_height);

  const auto objects = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml");
  const sim::ObjectSpec& box = sim::findObject(objects, "large_box");
  seq.layout.family = "tag36h11";
  seq.layout.robot = {0, p.robot_tag, 0.30, 0.0, cp::Vec2::Zero()};
  seq.layout.object = {1, p.object_tag, box.height, 0.0, cp::Vec2::Zero()};
  seq.layout.anchors = {{10, 0.20, 0.8, 1.2, 0.0}, {11, 0.20, 5.2, 1.2, 0.0}, {12, 0.20, 0.8, 3.8, 0.0},
                        {13, 0.20, 5.2, 3.8, 0.0}};

  sim::RenderScene rs;
  rs.robot_tag = {0, p.robot_tag, 0.30, 0.0, cp::Vec2::Zero()};
  rs.object_tag = {1, p.object_tag, 0.0, 0.0, cp::Vec2::Zero()};  // on the box's top
  for (const auto& a : seq.layout.anchors) rs.anchors.push_back({a.id, a.size, a.x, a.y, a.yaw});
  for (const auto& a : p.extra_floor_tags) rs.anchors.push_back(a);
  sim::RenderParams rp;
  rp.seed = p.seed;
  rp.effects = p.effects;
  sim::OverheadRenderer renderer(seq.intrinsics, seq.T_world_camera, rs, rp);

  // The robot starts just behind the box and pushes it on a gentle curve.
  const cp::Pose2 robot{1.4, 2.2, 0.2};
  const cp::Pose2 object{1.4 + 0.23 + 0.17 * std::cos(0.2), 2.2 + 0.17 * std::sin(0.2), 0.2};
  sim::World world(sim::WorldParams{}, box, nullptr, robot, object, p.seed);
  world.setCommand({p.speed, 0.0, p.turn});
  // Up to speed before the first frame, so every frame shows motion blur.
  world.step(0.5);
  auto truthOf = [&](int id, const cp::Vec2& c, double h, double size) {
    TagTruth t;
    t.id = id;
    cv::Point2d px, px2;
    renderer.project({c.x(), c.y(), h}, px);
    renderer.project({c.x() + size, c.y(), h}, px2);
    t.center = {px.x + kApriltagPixelOffset, px.y + kApriltagPixelOffset};
    t.size_px = cv::norm(px2 - px);
    return t;
  };
  for (int k = 0; k < p.frames; ++k) {
    seq.frames.push_back(renderer.render(world));
    seq.truth.push_back({truthOf(0, world.robotPose().position(), 0.30, p.robot_tag),
                         truthOf(1, world.objectPose().position(), box.height, p.object_tag)});
    world.step(1.0 / p.fps);
  }
  return seq;
}

bool found(const std::vector<TagDetection>& dets, const TagTruth& t) {
  const double tol = std::max(2.0, 0.15 * t.size_px);
  for (const TagDetection& d : dets)
    if (d.id == t.id && (d.center - t.center).norm() <= tol) return true;
  return false;
}

}  // namespace cp::perception::test
