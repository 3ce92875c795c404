#include "sim/overhead_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "camera_rays.hpp"
#include "mover_solids.hpp"
#include "ray_render.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "sim/world.hpp"
#include "tag_bitmap.hpp"

namespace cp::sim {

namespace {

using render::Colour;
using render::Cylinder;
using render::Face;
using render::Prism;
using render::RayHit;
using render::Sample;
using render::scaled;
using render::toColour;
using render::Vec3;

// A tag lying flat at a pose: which grey its bitmap shows at a world point.
struct PlacedTag {
  const TagBitmap* bitmap = nullptr;
  Pose2 pose;         // centre and top direction (+x of the pose)
  double cell = 0.0;  // m per bitmap cell
  // Returns true and the bitmap value (0 / 255) if p lies on the tag image.
  bool lookup(const Vec2& p, std::uint8_t& value) const {
    const Vec2 l = pose.transformToLocal(p);
    const double half = 0.5 * bitmap->total_width;
    // Row 0 is the top edge (towards +x), column 0 the left edge (towards +y).
    const double col = half - l.y() / cell;
    const double row = half - l.x() / cell;
    if (!(col >= 0.0 && row >= 0.0 && col < bitmap->total_width && row < bitmap->total_width)) return false;
    value = bitmap->at(static_cast<int>(row), static_cast<int>(col));
    return true;
  }
  // The tag image's corners (white border included), world frame.
  std::array<Vec2, 4> extent() const {
    const double h = 0.5 * bitmap->total_width * cell;
    return {pose.transformToWorld({h, h}), pose.transformToWorld({h, -h}), pose.transformToWorld({-h, -h}),
            pose.transformToWorld({-h, h})};
  }
};

}  // namespace

struct OverheadRenderer::Impl {
  CameraIntrinsics cam;
  CameraRays rays;
  Eigen::Matrix3d R;  // camera -> world rotation
  Vec3 C;             // camera centre, world
  RenderScene scene;
  RenderParams params;
  TagBitmap robot_bitmap, object_bitmap;
  std::vector<TagBitmap> room_bitmaps;  // scene.room_tag_ids' (by object index)
  std::vector<PlacedTag> anchors;  // bitmaps point into anchor_bitmaps
  std::vector<TagBitmap> anchor_bitmaps;
  const OccupancyGrid* map = nullptr;
  bool background_valid = false;
  const OccupancyGrid* background_map = nullptr;
  cv::Mat background;  // clean (no blur, no noise)
  render::FrameFinisher finisher;

  // Per render() call (per sub-frame): the dynamic scene.
  Cylinder robot_cyl;
  cv::Rect box_robot, box_object;
  PlacedTag robot_tag, object_tag;
  std::vector<Prism> object_prisms;
  std::vector<Cylinder> object_cylinders;
  Colour object_colour{0, 0, 0};
  std::vector<render::MoverSolid> mover_solids;
  std::vector<cv::Rect> mover_boxes;
  // The room's other objects (a world of several; not the pushed one, none
  // taken away): their solids in their colours, each with its tag when the
  // scene names the room's tags.
  struct OtherObject {
    std::vector<Prism> prisms;
    std::vector<Cylinder> cylinders;
    Colour colour{0, 0, 0};
    cv::Rect box;
    PlacedTag tag;  // no bitmap: none
  };
  std::vector<OtherObject> others;

  Impl(const CameraIntrinsics& c, const Eigen::Isometry3d& T) : cam(c), rays(c), R(T.rotation()), C(T.translation()) {}

  Vec3 ray(double u, double v) const {
    const Eigen::Vector2d n = rays.pixelToNormalised(u, v);
    return R * Vec3(n.x(), n.y(), 1.0);
  }

  Colour floorColour(const Vec2& p) const {
    for (const PlacedTag& t : anchors) {
      std::uint8_t value;
      if (t.lookup(p, value)) {
        const float g = static_cast<float>(value ? params.tag_white : params.tag_black);
        return {g, g, g};
      }
    }
    if (map != nullptr) {
      int cx, cy;
      map->worldToCell(p, cx, cy);
      if (map->inBounds(cx, cy) && map->at(cx, cy) != 0) return toColour(params.obstacle_bgr);
    }
    return render::tiledFloor(params, p);
  }

  Sample floorSample(double u, double v) const {
    const Vec3 d = ray(u, v);
    Sample s;
    s.key = 0;
    if (d.z() >= 0.0) return s;  // above the horizon: black
    const Vec3 p = C + (-C.z() / d.z()) * d;
    s.bgr = floorColour(p.head<2>());
    return s;
  }

  Sample dynamicSample(double u, double v) const {
    const Vec3 d = ray(u, v);
    Sample s;
    RayHit best = render::intersect(robot_cyl, C, d);
    int which = best.face == Face::None ? -1 : 1;
    for (const Prism& p : object_prisms) {
      const RayHit h = render::intersect(p, C, d);
      if (h.s < best.s) {
        best = h;
        which = 2;
      }
    }
    for (const Cylinder& c : object_cylinders) {
      const RayHit h = render::intersect(c, C, d);
      if (h.s < best.s) {
        best = h;
        which = 2;
      }
    }
    Colour mover_colour{0, 0, 0};
    int mover_part = -1;
    if (!mover_solids.empty()) {
      const RayHit h = render::intersectMovers(mover_solids, C, d, mover_colour, mover_part);
      if (h.s < best.s) {
        // Movers carry no tag: a top face or a shaded side.
        s.key = 1000 + 10 * mover_part + (h.face == Face::Side ? 1 : 0);
        s.bgr = h.face == Face::Side ? scaled(mover_colour, render::sideShade(h.normal)) : mover_colour;
        return s;
      }
    }
    for (std::size_t k = 0; k < others.size(); ++k) {
      RayHit h;  // no hit yet
      for (const Prism& p : others[k].prisms)
        if (const RayHit hp = render::intersect(p, C, d); hp.s < h.s) h = hp;
      for (const Cylinder& c : others[k].cylinders)
        if (const RayHit hc = render::intersect(c, C, d); hc.s < h.s) h = hc;
      if (h.s < best.s) {
        best = h;
        which = 3 + static_cast<int>(k);
      }
    }
    if (which >= 3) {
      // Another object of the room: its top face (with its tag) or a shaded side.
      const OtherObject& o = others[static_cast<std::size_t>(which - 3)];
      const Colour base = o.colour;
      const bool side = best.face == Face::Side;
      std::uint8_t value;
      if (!side && o.tag.bitmap != nullptr && o.tag.lookup(best.point.head<2>(), value)) {
        const float g = static_cast<float>(value ? params.tag_white : params.tag_black);
        s.key = 2000 + 10 * (which - 3) + 2;
        s.bgr = {g, g, g};
        return s;
      }
      s.key = 2000 + 10 * (which - 3) + (side ? 1 : 0);
      s.bgr = side ? scaled(base, render::sideShade(best.normal)) : base;
      return s;
    }
    if (which < 0) return s;
    const Colour base = which == 1 ? toColour(params.robot_bgr) : object_colour;
    if (best.face == Face::Side) {
      s.key = which * 10 + 1;
      s.bgr = scaled(base, render::sideShade(best.normal));
      return s;
    }
    std::uint8_t value;
    if ((which == 1 ? robot_tag : object_tag).lookup(best.point.head<2>(), value)) {
      const float g = static_cast<float>(value ? params.tag_white : params.tag_black);
      s.key = which * 10 + 2;
      s.bgr = {g, g, g};
      return s;
    }
    s.key = which * 10;
    s.bgr = base;
    return s;
  }

  template <typename SampleFn>
  void renderRegion(cv::Mat& img, const cv::Rect& roi, const SampleFn& sample) const {
    render::renderRegion(img, roi, sample, params);
  }

  bool project(const Vec3& p, cv::Point2d& px) const {
    const Vec3 c = R.transpose() * (p - C);
    if (c.z() <= 1e-9) return false;
    const Eigen::Vector2d uv = rays.normalisedToPixel({c.x() / c.z(), c.y() / c.z()});
    px = {uv.x(), uv.y()};
    return true;
  }

  // Pixel box around world points (with a margin); the whole image if any is
  // behind the camera.
  cv::Rect boxAround(const std::vector<Vec3>& pts, int margin) const {
    double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
    for (const Vec3& p : pts) {
      cv::Point2d px;
      if (!project(p, px)) return {0, 0, cam.width, cam.height};
      u0 = std::min(u0, px.x);
      v0 = std::min(v0, px.y);
      u1 = std::max(u1, px.x);
      v1 = std::max(v1, px.y);
    }
    const cv::Rect r(static_cast<int>(std::floor(u0)) - margin, static_cast<int>(std::floor(v0)) - margin,
                     static_cast<int>(std::ceil(u1 - u0)) + 2 * margin + 1,
                     static_cast<int>(std::ceil(v1 - v0)) + 2 * margin + 1);
    return r & cv::Rect(0, 0, cam.width, cam.height);
  }

  std::vector<Vec3> circlePoints(const Vec2& c, double r, double h) const {
    std::vector<Vec3> pts;
    for (int k = 0; k < 32; ++k) {
      const double a = 2.0 * kPi * k / 32;
      const double rr = r / std::cos(kPi / 32);  // polygon around the circle
      for (double z : {0.0, h}) pts.emplace_back(c.x() + rr * std::cos(a), c.y() + rr * std::sin(a), z);
    }
    return pts;
  }

  void ensureBackground() {
    if (background_valid && background_map == map) return;
    background.create(cam.height, cam.width, CV_8UC3);
    background.setTo(cv::Scalar(0, 0, 0));
    auto floor = [this](double u, double v) { return floorSample(u, v); };
    // Everywhere one sample per pixel corner; edges (obstacles, tiles) and
    // anchors supersampled where the corners disagree.
    renderRegion(background, cv::Rect(0, 0, cam.width, cam.height), floor);
    background_valid = true;
    background_map = map;
  }

  // Sets the dynamic scene (robot, object, their tags) at the given poses,
  // the movers `mover_dt` seconds on at their velocity; returns the pixel
  // box that shows it.
  cv::Rect placeDynamic(const World& world, const Pose2& robot, const Pose2& obj, double mover_dt = 0.0) {
    robot_cyl = Cylinder{robot.position(), world.params().robot_radius, scene.robot_tag.height};
    const RenderTag& rt = scene.robot_tag;
    const Vec2 rt_centre = robot.transformToWorld(rt.offset);
    robot_tag = PlacedTag{&robot_bitmap, Pose2{rt_centre.x(), rt_centre.y(), robot.yaw + rt.yaw_offset},
                          rt.size / robot_bitmap.width_at_border};
    const ObjectSpec& spec = world.object();
    const RenderTag& ot = scene.object_tag;
    const double object_height = ot.height > 0.0 ? ot.height : spec.height;
    if (object_height >= C.z()) throw InputError("renderer: the camera must be above the object's top");
    const Vec2 ot_centre = obj.transformToWorld(ot.offset);
    const int pushed = world.pushedObject();
    const TagBitmap& pushed_bitmap = pushed >= 0 && pushed < static_cast<int>(room_bitmaps.size())
                                         ? room_bitmaps[static_cast<std::size_t>(pushed)]
                                         : object_bitmap;
    object_tag = PlacedTag{&pushed_bitmap, Pose2{ot_centre.x(), ot_centre.y(), obj.yaw + ot.yaw_offset},
                           ot.size / pushed_bitmap.width_at_border};
    render::placeObjectSolids(spec, obj, object_height, object_prisms, object_cylinders);
    const auto& rgb = spec.colour_rgb;
    object_colour = {static_cast<float>(rgb[2]), static_cast<float>(rgb[1]), static_cast<float>(rgb[0])};
    // The bounding circle turns with the body about its origin.
    const Vec2 obj_centre = obj.transformToWorld(spec.bounding_centre);
    box_robot = boxAround(circlePoints(robot.position(), world.params().robot_radius, rt.height), 3);
    box_object = boxAround(circlePoints(obj_centre, world.objectRadius(), object_height), 3);
    placeMovers(world, mover_dt);
    placeOthers(world);
    cv::Rect all = box_robot | box_object;
    for (const cv::Rect& b : mover_boxes) all |= b;
    for (const OtherObject& o : others) all |= o.box;
    return all;
  }

  // The room's other objects where the world has them now.
  void placeOthers(const World& world) {
    others.clear();
    for (int i = 0; i < world.objectCount(); ++i) {
      if (i == world.pushedObject() || world.objectRemoved(i)) continue;
      const ObjectSpec& spec = world.object(i);
      const double height = std::min(spec.height, 0.8 * C.z());
      OtherObject o;
      render::placeObjectSolids(spec, world.objectPose(i), height, o.prisms, o.cylinders);
      const auto& rgb = spec.colour_rgb;
      o.colour = {static_cast<float>(rgb[2]), static_cast<float>(rgb[1]), static_cast<float>(rgb[0])};
      o.box = boxAround(circlePoints(world.objectCentre(i), world.objectRadius(i), height), 3);
      if (i < static_cast<int>(room_bitmaps.size())) {
        const RenderTag& ot = scene.object_tag;
        const Pose2 pose = world.objectPose(i);
        const Vec2 c = pose.transformToWorld(ot.offset);
        const TagBitmap& b = room_bitmaps[static_cast<std::size_t>(i)];
        o.tag = PlacedTag{&b, Pose2{c.x(), c.y(), pose.yaw + ot.yaw_offset}, ot.size / b.width_at_border};
      }
      others.push_back(std::move(o));
    }
  }

  // The movers' solids and pixel boxes (kept below the camera).
  void placeMovers(const World& world, double dt) {
    std::vector<MoverState> movers = world.movers();
    for (MoverState& m : movers) m.position += dt * m.velocity;
    mover_solids = render::placeMoverSolids(movers, toColour(params.robot_bgr), 0.8 * C.z());
    mover_boxes.clear();
    for (const render::MoverSolid& m : mover_solids)
      mover_boxes.push_back(boxAround(circlePoints(m.centre, m.radius, std::max(m.top.height, m.shoulders.height)), 3));
  }

  // The pixel boxes to render, none overlapping another (a pixel rendered
  // twice would blend its edge samples with itself): the robot's and the
  // object's (their union when they overlap, as ever) and the movers'.
  std::vector<cv::Rect> dynamicBoxes() const {
    std::vector<cv::Rect> boxes;
    if ((box_robot & box_object).area() > 0) {
      boxes.push_back(box_robot | box_object);
    } else {
      boxes.push_back(box_robot);
      boxes.push_back(box_object);
    }
    for (const cv::Rect& b : mover_boxes)
      if (b.area() > 0) boxes.push_back(b);
    for (const OtherObject& o : others)
      if (o.box.area() > 0) boxes.push_back(o.box);
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
        for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j)
          if ((boxes[i] & boxes[j]).area() > 0) {
            boxes[i] |= boxes[j];
            boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
            merged = true;
          }
    }
    return boxes;
  }

  // Renders the dynamic scene at the given poses into `img`.
  void renderDynamic(cv::Mat& img, const World& world, const Pose2& robot, const Pose2& obj, double mover_dt = 0.0) {
    placeDynamic(world, robot, obj, mover_dt);
    auto dyn = [this](double u, double v) { return dynamicSample(u, v); };
    // Overlapping boxes are rendered once: the union when they overlap.
    for (const cv::Rect& b : dynamicBoxes()) renderRegion(img, b, dyn);
  }

  // Sub-frames for the motion blur: enough that a body's fastest point
  // moves about half a pixel between two (1 = no blur).
  int subframesFor(const World& world) const {
    const double T = params.effects.exposure_time;
    if (!(T > 0.0) || params.effects.max_subframes <= 1) return 1;
    const Twist2 vr = world.robotVelocity();
    const Twist2 vo = world.objectVelocityWorld();
    const double r_obj = world.objectRadius() + (world.objectCentre() - world.objectPose().position()).norm();
    double speed = std::max(std::hypot(vr.vx, vr.vy) + std::abs(vr.wz) * world.params().robot_radius,
                            std::hypot(vo.vx, vo.vy) + std::abs(vo.wz) * r_obj);  // m/s
    for (const MoverState& m : world.movers()) speed = std::max(speed, m.velocity.norm());
    const double top = std::max(scene.robot_tag.height, world.object().height);
    const double px_per_m = std::max(cam.fx(), cam.fy()) / std::max(0.1, C.z() - top);
    const double motion_px = speed * T * px_per_m;
    if (motion_px < 0.25) return 1;
    return std::clamp(static_cast<int>(std::ceil(motion_px / 0.5)) + 1, 2, params.effects.max_subframes);
  }

  cv::Mat finish(const cv::Mat& clean) { return finisher.finish(clean, params); }
};

OverheadRenderer::OverheadRenderer(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_world_camera,
                                   const RenderScene& scene, const RenderParams& params) {
  if (intrinsics.width <= 0 || intrinsics.height <= 0 || intrinsics.width > 16384 || intrinsics.height > 16384)
    throw InputError("renderer: image size " + std::to_string(intrinsics.width) + "x" +
                     std::to_string(intrinsics.height) + " is not valid");
  if (!(intrinsics.fx() > 0.0) || !(intrinsics.fy() > 0.0)) throw InputError("renderer: focal lengths must be > 0");
  if (!T_world_camera.matrix().allFinite()) throw InputError("renderer: T_world_camera is not finite");
  if (!(T_world_camera.translation().z() > 0.0)) throw InputError("renderer: the camera must be above the floor (z > 0)");
  if (!(params.noise_sigma >= 0.0) || !(params.blur_sigma >= 0.0))
    throw InputError("renderer: noise_sigma and blur_sigma must be >= 0");
  if (params.supersampling < 1 || params.supersampling > 8) throw InputError("renderer: supersampling must be in 1..8");
  validate(params.effects);
  for (const RenderTag* t : {&scene.robot_tag, &scene.object_tag})
    if (!(t->size > 0.0)) throw InputError("renderer: tag " + std::to_string(t->id) + " size must be > 0");
  if (!(scene.robot_tag.height > 0.0)) throw InputError("renderer: robot tag height must be > 0");
  if (!(scene.robot_tag.height < T_world_camera.translation().z()))
    throw InputError("renderer: the camera must be above the robot's tag");

  impl_ = std::make_unique<Impl>(intrinsics, T_world_camera);
  Impl& r = *impl_;
  r.scene = scene;
  r.params = params;
  std::vector<int> ids{scene.robot_tag.id, scene.object_tag.id};
  for (const RenderAnchor& a : scene.anchors) {
    if (!(a.size > 0.0)) throw InputError("renderer: anchor " + std::to_string(a.id) + " size must be > 0");
    ids.push_back(a.id);
  }
  std::vector<TagBitmap> bitmaps = loadTagBitmaps(scene.family, ids);
  r.robot_bitmap = bitmaps[0];
  r.object_bitmap = bitmaps[1];
  r.anchor_bitmaps.assign(bitmaps.begin() + 2, bitmaps.end());
  if (!scene.room_tag_ids.empty()) r.room_bitmaps = loadTagBitmaps(scene.family, scene.room_tag_ids);
  for (std::size_t i = 0; i < scene.anchors.size(); ++i) {
    const RenderAnchor& a = scene.anchors[i];
    PlacedTag t;
    t.bitmap = &r.anchor_bitmaps[i];
    t.pose = Pose2{a.x, a.y, a.yaw};
    t.cell = a.size / t.bitmap->width_at_border;
    r.anchors.push_back(t);
  }
}

OverheadRenderer::~OverheadRenderer() = default;
OverheadRenderer::OverheadRenderer(OverheadRenderer&&) noexcept = default;
OverheadRenderer& OverheadRenderer::operator=(OverheadRenderer&&) noexcept = default;

void OverheadRenderer::setMap(const OccupancyGrid* map) { impl_->map = map; }

cv::Mat OverheadRenderer::renderBackground() {
  impl_->ensureBackground();
  return impl_->finish(impl_->background);
}

cv::Mat OverheadRenderer::render(const World& world) {
  Impl& r = *impl_;
  r.map = world.map();
  r.ensureBackground();
  cv::Mat clean = r.background.clone();
  const Pose2 robot = world.robotPose();
  const Pose2 obj = world.objectPose();
  const int subframes = r.subframesFor(world);
  if (subframes <= 1) {
    r.renderDynamic(clean, world, robot, obj);
    return r.finish(clean);
  }
  // Motion blur: the bodies at poses spread over the exposure (centred on
  // now, moving at their current velocity), rendered over the background and
  // averaged. Only the box swept by the bodies is rendered K times.
  const Twist2 vr = world.robotVelocity();
  const Vec2 vr_world = robot.rotateToWorld(Vec2(vr.vx, vr.vy));
  const Twist2 vo = world.objectVelocityWorld();
  auto at = [](const Pose2& p, const Vec2& v, double w, double dt) {
    return Pose2{p.x + v.x() * dt, p.y + v.y() * dt, p.yaw + w * dt};
  };
  const double T = r.params.effects.exposure_time;
  cv::Rect swept;
  for (double f : {-0.5, 0.5}) {
    const cv::Rect b =
        r.placeDynamic(world, at(robot, vr_world, vr.wz, f * T), at(obj, Vec2(vo.vx, vo.vy), vo.wz, f * T), f * T);
    swept = swept.area() > 0 ? (swept | b) : b;
  }
  // A little room for the arc the bodies' bounding circles follow when turning.
  swept = cv::Rect(swept.x - 2, swept.y - 2, swept.width + 4, swept.height + 4) & cv::Rect(0, 0, clean.cols, clean.rows);
  if (swept.area() <= 0) return r.finish(clean);
  cv::Mat acc = cv::Mat::zeros(swept.size(), CV_32FC3);
  cv::Mat sub;
  for (int k = 0; k < subframes; ++k) {
    const double dt = (static_cast<double>(k) / (subframes - 1) - 0.5) * T;
    r.background.copyTo(sub);
    r.renderDynamic(sub, world, at(robot, vr_world, vr.wz, dt), at(obj, Vec2(vo.vx, vo.vy), vo.wz, dt), dt);
    cv::accumulate(sub(swept), acc);
  }
  acc.convertTo(clean(swept), CV_8UC3, 1.0 / subframes);
  return r.finish(clean);
}

void OverheadRenderer::setEffects(const CameraEffects& effects) {
  validate(effects);
  const bool relight = effects.light_gradient != impl_->params.effects.light_gradient ||
                       effects.light_direction != impl_->params.effects.light_direction ||
                       effects.vignetting != impl_->params.effects.vignetting;
  impl_->params.effects = effects;
  if (relight) impl_->background_valid = false;  // the cached background is lit
}

const CameraEffects& OverheadRenderer::effects() const { return impl_->params.effects; }

bool OverheadRenderer::project(const Eigen::Vector3d& p_world, cv::Point2d& pixel) const {
  return impl_->project(p_world, pixel);
}

Eigen::Isometry3d OverheadRenderer::lookDownFrom(double x, double y, double height, double yaw) {
  Eigen::Matrix3d R;
  const double c = std::cos(yaw), s = std::sin(yaw);
  // Columns: camera x (image right), y (image down), z (optical axis) in the world.
  R.col(0) = Vec3(c, s, 0.0);
  R.col(1) = Vec3(s, -c, 0.0);
  R.col(2) = Vec3(0.0, 0.0, -1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Vec3(x, y, height);
  return T;
}

}  // namespace cp::sim
