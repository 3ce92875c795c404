#include "eval/vision_rig.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/camera_info.hpp"
#include "core/errors.hpp"
#include "pipeline/sim_scene.hpp"

namespace cp::eval {

VisionTrialSetup embeddedVisionSetup(const std::string& camera) {
  if (camera != "overhead" && camera != "onboard" && camera != "both")
    throw InputError("--camera: must be overhead, onboard or both (got '" + camera + "')");
  VisionTrialSetup v;
  v.camera = camera;
  const pipeline::Scene scene = pipeline::loadScene(pipeline::defaultScenePath());
  v.tags = scene.tags;
  v.perception = scene.perception;
  v.intrinsics = scene.cameras.front().intrinsics;
  const pipeline::Scene onboard = pipeline::loadScene(pipeline::dataDir() / "scene_onboard.yaml");
  const pipeline::CameraSection* c = onboard.onboardCamera();
  if (!c) throw InputError(onboard.file.string() + ": camera: no onboard camera");
  v.onboard_intrinsics = c->intrinsics;
  v.on_robot = c->on_robot;
  return v;
}

std::vector<perception::AnchorTag> protocolAnchors(const Path& path, const ProtocolAnchorParams& p) {
  Vec2 lo = path.front(), hi = path.front();
  for (const Vec2& q : path.points()) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  lo -= Vec2(p.margin, p.margin);
  hi += Vec2(p.margin, p.margin);
  // Each side from one corner to the next, counter-clockwise, with the
  // direction its tags face (into the box).
  struct Side {
    Vec2 a, b;
    double facing;
  };
  const Side sides[] = {{{lo.x(), lo.y()}, {hi.x(), lo.y()}, kPi / 2},
                        {{hi.x(), lo.y()}, {hi.x(), hi.y()}, kPi},
                        {{hi.x(), hi.y()}, {lo.x(), hi.y()}, -kPi / 2},
                        {{lo.x(), hi.y()}, {lo.x(), lo.y()}, 0.0}};
  std::vector<perception::AnchorTag> out;
  int id = p.first_id;
  for (const Side& s : sides) {
    const int n = std::max(1, static_cast<int>(std::lround((s.b - s.a).norm() / p.spacing)));
    for (int i = 0; i < n; ++i) {
      const Vec2 c = s.a + (i + 0.5) / n * (s.b - s.a);
      perception::AnchorTag t;
      t.id = id++;
      t.size = p.size;
      t.x = c.x();
      t.y = c.y();
      t.yaw = s.facing;
      t.mount = perception::AnchorTag::Mount::Wall;
      t.z = p.height;
      out.push_back(t);
    }
  }
  return out;
}

std::vector<TagMount3d> objectFaceTags(const sim::ObjectSpec& object, const ObjectFaceParams& p) {
  // A face point is on the outline when a point just outside it is outside
  // every part (an L's inner edges are not faces).
  const auto outside = [&](const Vec2& body, const Vec2& normal) { return !object.contains(body + 0.002 * normal); };
  std::vector<TagMount3d> out;
  // Stretches of the outline that already carry a tag: where two parts share
  // a side (an L made of two boxes), the side gets its tags once.
  struct Stretch {
    Vec2 a, b, normal;
  };
  std::vector<Stretch> claimed;
  const auto isClaimed = [&](const Vec2& q, const Vec2& normal) {
    for (const Stretch& s : claimed) {
      if (s.normal.dot(normal) < 0.999) continue;
      const Vec2 d = s.b - s.a;
      const double t = std::clamp((q - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      if ((s.a + t * d - q).norm() < 1e-3) return true;
    }
    return false;
  };
  const auto add = [&](const Vec2& body_centre, const Vec2& normal, double face_width) {
    const double size = std::min({p.max_size, 0.8 * face_width, 0.8 * object.height});
    if (size < p.min_size) return;
    const Vec2 c = body_centre - object.bounding_centre;  // object frame: origin at the bounding centre
    out.push_back({p.first_id + static_cast<int>(out.size()), size,
                   uprightTag(c.x(), c.y(), 0.9 * object.height - 0.5 * size, std::atan2(normal.y(), normal.x()))});
  };
  for (const sim::ObjectPart& part : object.parts) {
    if (part.kind == sim::ObjectPart::Kind::Circle) {
      // Four flat cards touching the round side (a tin's label).
      for (int k = 0; k < 4; ++k) {
        const Vec2 u(std::cos(k * kPi / 2), std::sin(k * kPi / 2));
        const Vec2 at = part.centre + part.radius * u;
        if (outside(at, u)) add(at, u, 2.0 * part.radius);
      }
      continue;
    }
    const std::size_t n = part.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = part.vertices[i], b = part.vertices[(i + 1) % n];
      const double len = (b - a).norm();
      if (len < 1e-9) continue;
      const Vec2 normal = Vec2((b - a).y(), -(b - a).x()) / len;  // outward: the polygon is counter-clockwise
      // The longest stretch of the edge on the outline (sampled).
      constexpr int kSamples = 40;
      int best_from = 0, best_len = 0, run_from = 0, run_len = 0;
      for (int k = 0; k <= kSamples; ++k) {
        const Vec2 q = a + (static_cast<double>(k) / kSamples) * (b - a);
        if (outside(q, normal) && !isClaimed(q, normal)) {
          if (run_len++ == 0) run_from = k;
          if (run_len > best_len) best_len = run_len, best_from = run_from;
        } else {
          run_len = 0;
        }
      }
      if (best_len < 2) continue;
      const double t0 = static_cast<double>(best_from) / kSamples;
      const double t1 = static_cast<double>(best_from + best_len - 1) / kSamples;
      claimed.push_back({a + t0 * (b - a), a + t1 * (b - a), normal});
      add(a + 0.5 * (t0 + t1) * (b - a), normal, (t1 - t0) * len);
    }
  }
  return out;
}

namespace {

/// The overhead camera of a vision trial, straight down over the path's
/// middle, as low as the path and the start poses (a metre around it) allow:
/// the tags are then as large in the image as this camera can make them.
Eigen::Isometry3d overheadPose(const Path& path, const CameraIntrinsics& intrinsics, double camera_height) {
  Vec2 lo = path.front(), hi = path.front();
  for (const Vec2& p : path.points()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2 mid = 0.5 * (lo + hi);
  const Vec2 extent = (hi - lo) + Vec2(2.0, 2.0);
  const double fit = std::max(extent.x() * intrinsics.fx() / intrinsics.width,
                              extent.y() * intrinsics.fy() / intrinsics.height);
  const double height = camera_height > 0.0 ? camera_height : std::max(2.0, fit);
  return sim::OverheadRenderer::lookDownFrom(mid.x(), mid.y(), height);
}

/// The object's top tag, as large as the layout's (at most 1.2 times the
/// object's bounding radius) but no larger than fits on the object's top
/// around its centre: its black square, and its white border out to the
/// middle of each edge (10 cells of tag36h11 for the 8 of the black border;
/// a round top may cut the white corners). The renderers draw it on the top
/// face only, so an overhanging tag loses its border: the long box, 0.12 m
/// wide, was never seen with a 0.16 m tag.
double topTagSize(const sim::ObjectSpec& object, const perception::TagMount& tag) {
  constexpr double kImagePerBorder = 10.0 / 8.0;
  const Pose2 at{tag.offset.x(), tag.offset.y(), tag.yaw_offset};
  const auto inside = [&](double x, double y) { return object.contains(at.transformToWorld(Vec2(x, y))); };
  const auto fits = [&](double size) {
    const double h = 0.5 * size, w = 0.5 * kImagePerBorder * size;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        if (!inside(h * i / 4.0, h * j / 4.0)) return false;
    return inside(w, 0) && inside(-w, 0) && inside(0, w) && inside(0, -w);
  };
  double size = std::min(tag.size, 1.2 * object.bounding_radius);
  while (size > 0.02 && !fits(size)) size -= 0.002;
  return size;
}

void requireFreeIds(const perception::TagLayout& tags) {
  std::vector<int> ids{tags.robot.id, tags.object.id};
  for (const auto& f : tags.object_faces) ids.push_back(f.id);
  for (const auto& a : tags.anchors) ids.push_back(a.id);
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end())
    throw InputError("eval --camera: tag id " + std::to_string(*dup) +
                     " is used twice (robot, object, the object's faces or the protocol's anchors)");
}

}  // namespace

VisionRig makeVisionRig(const Path& path, const sim::ObjectSpec& object, const VisionTrialSetup& v,
                        const pipeline::CameraTiming& timing, double robot_radius, std::uint64_t seed) {
  const bool overhead = v.camera == "overhead" || v.camera == "both";
  const bool onboard = v.camera == "onboard" || v.camera == "both";
  if (!overhead && !onboard) throw InputError("--camera: must be overhead, onboard or both (got '" + v.camera + "')");
  VisionRig rig;
  rig.timing = timing;
  rig.tags = v.tags;
  // The object's top tag lies on its top face and must fit on it (a tin of
  // r = 6 cm carries a smaller tag than a box).
  rig.tags.object.height = object.height;
  rig.tags.object.size = topTagSize(object, rig.tags.object);
  if (onboard) {
    rig.tags.anchors = protocolAnchors(path, v.anchors);
    rig.tags.object_faces = objectFaceTags(object, v.faces);
    requireFreeIds(rig.tags);
  }
  sim::RenderParams rp = v.render;
  rp.seed = seed;
  pipeline::VisionParams vp;
  vp.perception = v.perception;
  vp.robot_radius = robot_radius;
  // The onboard view shows no footprint: the object's radius is configured
  // (the overhead camera, when there is one, measures it).
  if (!overhead) vp.configured_object_radius = object.bounding_radius;

  std::optional<pipeline::OverheadCameraSpec> overhead_spec;
  if (overhead) {
    const CameraIntrinsics intrinsics =
        loadCameraIntrinsics(v.intrinsics.empty() ? pipeline::dataDir() / "camera_overhead.yaml" : v.intrinsics);
    const Eigen::Isometry3d pose = overheadPose(path, intrinsics, v.camera_height);
    rig.overhead = std::make_unique<sim::OverheadRenderer>(intrinsics, pose, pipeline::renderSceneOf(rig.tags), rp);
    perception::FloorCalibration floor;
    floor.T_world_camera = pose;  // the camera's pose is known here: no anchors needed
    overhead_spec = pipeline::OverheadCameraSpec{intrinsics, floor};
  }
  std::optional<pipeline::OnboardCameraSpec> onboard_spec;
  if (onboard) {
    const CameraIntrinsics intrinsics = loadCameraIntrinsics(
        v.onboard_intrinsics.empty() ? pipeline::dataDir() / "camera_onboard.yaml" : v.onboard_intrinsics);
    const pipeline::OnRobotPose& c = v.on_robot;
    const Eigen::Isometry3d T_robot_optical = cameraOpticalPose(c.x, c.y, c.z, c.roll, c.pitch, c.yaw);
    // No map: no walls to draw (the obstacle height is unused).
    rig.onboard = std::make_unique<sim::OnboardRenderer>(intrinsics, T_robot_optical,
                                                         pipeline::onboardSceneOf(rig.tags, 0.5), rp);
    onboard_spec = pipeline::OnboardCameraSpec{intrinsics, T_robot_optical};
  }
  rig.tracker = std::make_unique<pipeline::VisionTracker>(rig.tags, vp, std::move(overhead_spec), std::move(onboard_spec));
  if (rig.overhead) rig.tracker->setBackground(rig.overhead->renderBackground());
  return rig;
}

}  // namespace cp::eval
