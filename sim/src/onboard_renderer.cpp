#include "sim/onboard_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "camera_rays.hpp"
#include "core/errors.hpp"
#include "ray_render.hpp"
#include "sim/world.hpp"
#include "tag_bitmap.hpp"

namespace cp::sim {

namespace {

using render::Colour;
using render::Face;
using render::RayHit;
using render::Sample;
using render::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// m along the ray: a tag this close in front of (or behind) the surface the
/// ray hits is drawn on it (a tag is mounted on the floor, a wall or a face).
constexpr double kDecalTolerance = 2e-3;

// Sample keys: pixels whose corner samples share key and colour are uniform.
constexpr int kKeyBackground = 1;
constexpr int kKeyFloor = 2;
constexpr int kKeyWall = 10;    // + 0..3 (side, by orientation), + 4 (top)
constexpr int kKeyObject = 20;  // + 0 (top), 1 (side)
constexpr int kKeyTag = 100;    // + decal index

using render::floorInt;

// Brightness of a vertical face (wall or object side) with this outward
// world normal: a light from above and +x+y, so that each of the four
// orientations of a room's walls has its own shade.
double faceShade(const Vec2& n) { return 0.75 + 0.2 * n.x() + 0.1 * n.y(); }

Eigen::Isometry3d onFloor(const Pose2& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
  T.translation() = Vec3(p.x, p.y, 0.0);
  return T;
}

// A tag as a decal on a plane: which grey its bitmap shows where a ray meets it.
struct Decal {
  const TagBitmap* bitmap = nullptr;
  Eigen::Matrix3d R_tag_world = Eigen::Matrix3d::Identity();
  Vec3 origin = Vec3::Zero();  // world
  Vec3 normal = Vec3::UnitZ();  // world, out of the face
  double cell = 0.0;            // m per bitmap cell

  void place(const TagBitmap* b, const Eigen::Isometry3d& T_world_tag, double size) {
    bitmap = b;
    R_tag_world = T_world_tag.linear().transpose();
    origin = T_world_tag.translation();
    normal = T_world_tag.linear().col(2);
    cell = size / b->width_at_border;
  }

  // Front side only; true with the ray parameter and the bitmap value
  // (0 / 255) when the ray meets the tag image (white border included).
  bool hit(const Vec3& o, const Vec3& d, double& s, std::uint8_t& value) const {
    const double den = normal.dot(d);
    if (!(den < 0.0)) return false;
    s = normal.dot(origin - o) / den;
    if (!(s > 0.0)) return false;
    const Vec3 l = R_tag_world * (o + s * d - origin);
    const double half = 0.5 * bitmap->total_width;
    // x towards the image's right edge (columns), y towards its top (row 0).
    const double col = half + l.x() / cell;
    const double row = half - l.y() / cell;
    if (!(col >= 0.0 && row >= 0.0 && col < bitmap->total_width && row < bitmap->total_width)) return false;
    value = bitmap->at(static_cast<int>(row), static_cast<int>(col));
    return true;
  }
};

struct WallHit {
  double s = kInf;
  bool top = false;
  int side = 0;                // 0..3: the face's orientation in the map
  Vec2 normal = Vec2::Zero();  // world, side faces
};

}  // namespace

struct OnboardRenderer::Impl {
  CameraIntrinsics cam;
  CameraRays rays;
  Eigen::Isometry3d T_robot_optical;
  OnboardScene scene;
  RenderParams params;
  std::vector<TagBitmap> object_bitmaps, world_bitmaps;
  TagBitmap top_bitmap;
  std::vector<Decal> decals;  // world tags, then object tags, then the top tag
  std::size_t n_world = 0;
  render::FrameFinisher finisher;

  // Per map: the Chebyshev distance (in cells) of every cell to the nearest
  // blocked one, so the march skips open floor in jumps.
  const OccupancyGrid* field_map = nullptr;
  bool field_border = true;
  cv::Mat free_cells;  // CV_8U (saturated at 255; 0 = blocked), map->height rows x map->width columns
  double map_cos = 1.0, map_sin = 0.0;

  // Per (sub-)frame.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // optical -> world
  Vec3 C = Vec3::Zero();                            // camera centre, world
  const OccupancyGrid* map = nullptr;
  bool border_walls = true;
  std::vector<render::Prism> prisms;
  std::vector<render::Cylinder> cylinders;
  Colour object_colour{0, 0, 0};
  Vec2 object_centre = Vec2::Zero();
  double object_radius = 0.0, object_height = 0.0;

  Impl(const CameraIntrinsics& c, const Eigen::Isometry3d& T) : cam(c), rays(c), T_robot_optical(T) {}

  double topTagHeight(const ObjectSpec& spec) const {
    return scene.object_top_tag && scene.object_top_tag->height > 0.0 ? scene.object_top_tag->height : spec.height;
  }

  Eigen::Isometry3d objectFrame(const ObjectSpec& spec, const Pose2& body) const {
    const Vec2 c = body.transformToWorld(spec.bounding_centre);
    return onFloor(Pose2{c.x(), c.y(), body.yaw});
  }

  // Sets the camera and the object at these poses.
  void place(const World& world, const Pose2& robot, const Pose2& body) {
    const Eigen::Isometry3d T_world_optical = onFloor(robot) * T_robot_optical;
    R = T_world_optical.linear();
    C = T_world_optical.translation();
    map = world.map();
    border_walls = world.params().map_border_walls;
    updateFreeCells();
    const ObjectSpec& spec = world.object();
    object_height = topTagHeight(spec);
    render::placeObjectSolids(spec, body, object_height, prisms, cylinders);
    const auto& rgb = spec.colour_rgb;
    object_colour = {static_cast<float>(rgb[2]), static_cast<float>(rgb[1]), static_cast<float>(rgb[0])};
    object_centre = body.transformToWorld(spec.bounding_centre);
    object_radius = spec.bounding_radius;
    const Eigen::Isometry3d T_obj = objectFrame(spec, body);
    for (std::size_t i = 0; i < scene.object_tags.size(); ++i)
      decals[n_world + i].place(&object_bitmaps[i], T_obj * scene.object_tags[i].T_parent_tag,
                                scene.object_tags[i].size);
    if (scene.object_top_tag) {
      const RenderTag& t = *scene.object_top_tag;
      const Vec2 c = body.transformToWorld(t.offset);
      decals.back().place(&top_bitmap, faceUpTag(c.x(), c.y(), object_height, body.yaw + t.yaw_offset), t.size);
    }
  }

  void updateFreeCells() {
    if (map == field_map && border_walls == field_border) return;
    field_map = map;
    field_border = border_walls;
    free_cells.release();
    if (map == nullptr || map->width <= 0 || map->height <= 0) return;
    map_cos = std::cos(map->origin.yaw);
    map_sin = std::sin(map->origin.yaw);
    // Free cells non-zero, blocked zero; with border walls a blocked frame
    // around the map. DIST_C: the chessboard (L-infinity) distance, exact.
    cv::Mat open(map->height, map->width, CV_8U);
    for (int y = 0; y < map->height; ++y)
      for (int x = 0; x < map->width; ++x) open.at<std::uint8_t>(y, x) = map->at(x, y) == 0 ? 1 : 0;
    cv::Mat padded, dist;
    cv::copyMakeBorder(open, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(border_walls ? 0 : 1));
    cv::distanceTransform(padded, dist, cv::DIST_C, 3);
    // Bytes: a quarter of the memory the march reads at random.
    dist(cv::Rect(1, 1, map->width, map->height)).convertTo(free_cells, CV_8U);
  }

  Vec3 ray(double u, double v) const {
    const Eigen::Vector2d n = rays.pixelToNormalised(u, v);
    return (R * Vec3(n.x(), n.y(), 1.0)).normalized();
  }

  // The first wall face or top the ray o + s d meets before s_max: a march
  // through the occupancy grid's cells (Amanatides & Woo), each blocked cell
  // a block of obstacle_height; beyond the map's edge everything is blocked
  // when the world has border walls.
  bool marchWalls(const Vec3& o, const Vec3& d, double s_max, WallHit& hit) const {
    if (free_cells.empty()) return false;
    const double h = scene.obstacle_height;
    if (o.z() >= h && d.z() >= 0.0) return false;
    const double limit = std::min(s_max, d.z() > 0.0 ? (h - o.z()) / d.z() : kInf);
    const double inv_res = 1.0 / map->resolution;
    // Continuous cell coordinates of the ray: p(s) = lo + s ld.
    const Vec2 rel = o.head<2>() - map->origin.position();
    const Vec2 lo(inv_res * (map_cos * rel.x() + map_sin * rel.y()), inv_res * (-map_sin * rel.x() + map_cos * rel.y()));
    const Vec2 ld(inv_res * (map_cos * d.x() + map_sin * d.y()), inv_res * (-map_sin * d.x() + map_cos * d.y()));
    if (!(std::abs(lo.x()) < 1e9 && std::abs(lo.y()) < 1e9)) return false;
    int cx = floorInt(lo.x()), cy = floorInt(lo.y());
    if (!map->inBounds(cx, cy)) return false;  // a camera off the map sees no walls
    const int step_x = ld.x() > 0.0 ? 1 : -1, step_y = ld.y() > 0.0 ? 1 : -1;
    const double delta_x = ld.x() != 0.0 ? 1.0 / std::abs(ld.x()) : kInf;
    const double delta_y = ld.y() != 0.0 ? 1.0 / std::abs(ld.y()) : kInf;
    const double ld_inf = std::max(std::abs(ld.x()), std::abs(ld.y()));
    const double inv_ld_inf = ld_inf > 0.0 ? 1.0 / ld_inf : 0.0;
    double next_x = 0.0, next_y = 0.0;
    // The cell boundaries ahead of the point at parameter s in cell (cx, cy).
    auto restart = [&](double s) {
      const Vec2 p = lo + s * ld;
      cx = floorInt(p.x());
      cy = floorInt(p.y());
      next_x = ld.x() > 0.0 ? s + (cx + 1 - p.x()) * delta_x : (ld.x() < 0.0 ? s + (p.x() - cx) * delta_x : kInf);
      next_y = ld.y() > 0.0 ? s + (cy + 1 - p.y()) * delta_y : (ld.y() < 0.0 ? s + (p.y() - cy) * delta_y : kInf);
    };
    restart(0.0);
    double s_here = 0.0;  // where the ray is now (inside the free cell cx, cy)
    for (;;) {
      // Open floor around: every cell within D - 1 (L-infinity) of this one
      // is free, so the point may move D - 1.5 cells in L-infinity and stay
      // strictly inside free cells.
      const int D = map->inBounds(cx, cy) ? free_cells.at<std::uint8_t>(cy, cx) : 0;
      if (D >= 3 && ld_inf > 0.0) {
        const double s_jump = s_here + (D - 1.5) * inv_ld_inf;
        if (!(s_jump < limit)) return false;
        s_here = s_jump;
        restart(s_here);
        continue;
      }
      const double s_enter = std::min(next_x, next_y);
      if (!(s_enter < limit)) return false;
      int axis;
      if (next_x < next_y) {
        cx += step_x;
        next_x += delta_x;
        axis = 0;
      } else {
        cy += step_y;
        next_y += delta_y;
        axis = 1;
      }
      s_here = s_enter;
      const bool inside = map->inBounds(cx, cy);
      if (!inside && !border_walls) return false;  // nothing beyond the map
      if (inside && free_cells.at<std::uint8_t>(cy, cx) != 0) continue;
      const double z = o.z() + s_enter * d.z();
      if (z <= h) {
        hit.s = s_enter;
        hit.top = false;
        // The face crossed looks back along the step.
        const Vec2 local = axis == 0 ? Vec2(-step_x, 0.0) : Vec2(0.0, -step_y);
        hit.side = axis * 2 + ((axis == 0 ? step_x : step_y) > 0 ? 0 : 1);
        hit.normal = map->origin.rotateToWorld(local);
        return true;
      }
      if (d.z() < 0.0) {
        const double s_top = (h - o.z()) / d.z();
        if (s_top <= std::min(next_x, next_y) && s_top < s_max) {
          hit.s = s_top;
          hit.top = true;
          return true;
        }
      }
    }
  }

  // The object's first face along the ray (its bounding cylinder first).
  RayHit objectHit(const Vec3& o, const Vec3& d) const {
    const Vec2 rel = object_centre - o.head<2>();
    const Vec2 d2 = d.head<2>();
    const double dd = d2.squaredNorm();
    if (dd > 1e-18) {
      const double t = std::max(0.0, rel.dot(d2) / dd);
      if ((rel - t * d2).squaredNorm() > object_radius * object_radius * 1.0001 + 1e-6) return {};
    } else if (rel.squaredNorm() > object_radius * object_radius) {
      return {};
    }
    RayHit best;
    for (const render::Prism& p : prisms) {
      const RayHit h = render::intersect(p, o, d);
      if (h.s < best.s) best = h;
    }
    for (const render::Cylinder& c : cylinders) {
      const RayHit h = render::intersect(c, o, d);
      if (h.s < best.s) best = h;
    }
    return best;
  }

  Colour floorColour(const Vec2& p) const { return render::tiledFloor(params, p); }

  Sample sample(double u, double v) const {
    const Vec3 d = ray(u, v);
    Sample s;
    s.key = kKeyBackground;
    s.bgr = render::toColour(scene.background_bgr);
    double best = kInf;
    if (d.z() < 0.0) {
      best = -C.z() / d.z();
      s.key = kKeyFloor;
      s.bgr = floorColour((C + best * d).head<2>());
    }
    WallHit wall;
    if (marchWalls(C, d, best, wall) && wall.s < best) {
      best = wall.s;
      const Colour base = render::toColour(params.obstacle_bgr);
      s.key = kKeyWall + (wall.top ? 4 : wall.side);
      s.bgr = wall.top ? render::scaled(base, 1.15) : render::scaled(base, faceShade(wall.normal));
    }
    const RayHit obj = objectHit(C, d);
    if (obj.s < best) {
      best = obj.s;
      const bool top = obj.face == Face::Top;
      s.key = kKeyObject + (top ? 0 : 1);
      s.bgr = top ? object_colour : render::scaled(object_colour, faceShade(obj.normal));
    }
    // The nearest tag on (or in front of) that surface.
    double tag_s = best + kDecalTolerance;
    for (std::size_t i = 0; i < decals.size(); ++i) {
      double t;
      std::uint8_t value;
      if (decals[i].hit(C, d, t, value) && t <= tag_s) {
        tag_s = t;
        const float g = static_cast<float>(value ? params.tag_white : params.tag_black);
        s.key = kKeyTag + static_cast<int>(i);
        s.bgr = {g, g, g};
      }
    }
    return s;
  }

  void renderInto(cv::Mat& img) const {
    // Tags fully supersampled (sub-pixel corners); other edges (walls, the
    // object's outline, floor tiles) 2 x 2: half the cost of a frame.
    render::renderRegion(
        img, cv::Rect(0, 0, img.cols, img.rows), [this](double u, double v) { return sample(u, v); }, params,
        [](const Sample& s) { return s.key >= kKeyTag; });
  }

  // Sub-frames for the motion blur: enough that the image moves about half
  // a pixel between two (1 = no blur). The camera turning moves every pixel.
  int subframesFor(const World& world) const {
    const double T = params.effects.exposure_time;
    if (!(T > 0.0) || params.effects.max_subframes <= 1) return 1;
    const Twist2 vr = world.robotVelocity();
    const Twist2 vo = world.objectVelocityWorld();
    constexpr double kNear = 0.5;  // m, a near distance for the translations
    const double rad_per_s = std::abs(vr.wz) + std::hypot(vr.vx, vr.vy) / kNear +
                             (std::hypot(vo.vx, vo.vy) + std::abs(vo.wz) * world.objectRadius()) / kNear;
    const double motion_px = rad_per_s * T * std::max(cam.fx(), cam.fy());
    if (motion_px < 0.25) return 1;
    return std::clamp(static_cast<int>(std::ceil(motion_px / 0.5)) + 1, 2, params.effects.max_subframes);
  }
};

OnboardRenderer::OnboardRenderer(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_robot_optical,
                                 const OnboardScene& scene, const RenderParams& params) {
  if (intrinsics.width < 2 || intrinsics.height < 2 || intrinsics.width > 16384 || intrinsics.height > 16384)
    throw InputError("onboard renderer: image size " + std::to_string(intrinsics.width) + "x" +
                     std::to_string(intrinsics.height) + " is not valid");
  if (!(intrinsics.fx() > 0.0) || !(intrinsics.fy() > 0.0))
    throw InputError("onboard renderer: focal lengths must be > 0");
  if (!T_robot_optical.matrix().allFinite()) throw InputError("onboard renderer: T_robot_optical is not finite");
  if (!(scene.obstacle_height > 0.0) || !std::isfinite(scene.obstacle_height))
    throw InputError("onboard renderer: obstacle_height must be > 0 (got " + std::to_string(scene.obstacle_height) +
                     ")");
  for (double c : scene.background_bgr)
    if (!(c >= 0.0 && c <= 255.0)) throw InputError("onboard renderer: background_bgr must be within 0..255");
  if (!(params.noise_sigma >= 0.0) || !(params.blur_sigma >= 0.0))
    throw InputError("onboard renderer: noise_sigma and blur_sigma must be >= 0");
  if (params.supersampling < 1 || params.supersampling > 8)
    throw InputError("onboard renderer: supersampling must be in 1..8");
  validate(params.effects);
  auto checkTag = [](const TagMount3d& t, const char* what) {
    if (!(t.size > 0.0)) throw InputError(std::string("onboard renderer: ") + what + " tag " + std::to_string(t.id) +
                                          " size must be > 0");
    if (!t.T_parent_tag.matrix().allFinite())
      throw InputError(std::string("onboard renderer: ") + what + " tag " + std::to_string(t.id) +
                       " pose is not finite");
  };
  std::vector<int> object_ids, world_ids;
  for (const TagMount3d& t : scene.object_tags) {
    checkTag(t, "object");
    object_ids.push_back(t.id);
  }
  for (const TagMount3d& t : scene.world_tags) {
    checkTag(t, "world");
    world_ids.push_back(t.id);
  }
  if (scene.object_top_tag && !(scene.object_top_tag->size > 0.0))
    throw InputError("onboard renderer: object top tag " + std::to_string(scene.object_top_tag->id) +
                     " size must be > 0");

  impl_ = std::make_unique<Impl>(intrinsics, T_robot_optical);
  Impl& r = *impl_;
  r.scene = scene;
  r.params = params;
  r.object_bitmaps = loadTagBitmaps(scene.family, object_ids);
  r.world_bitmaps = loadTagBitmaps(scene.family, world_ids);
  if (scene.object_top_tag) r.top_bitmap = loadTagBitmaps(scene.family, {scene.object_top_tag->id}).front();
  r.n_world = scene.world_tags.size();
  r.decals.resize(r.n_world + scene.object_tags.size() + (scene.object_top_tag ? 1 : 0));
  for (std::size_t i = 0; i < r.n_world; ++i)
    r.decals[i].place(&r.world_bitmaps[i], scene.world_tags[i].T_parent_tag, scene.world_tags[i].size);
}

OnboardRenderer::~OnboardRenderer() = default;
OnboardRenderer::OnboardRenderer(OnboardRenderer&&) noexcept = default;
OnboardRenderer& OnboardRenderer::operator=(OnboardRenderer&&) noexcept = default;

cv::Mat OnboardRenderer::render(const World& world) {
  Impl& r = *impl_;
  cv::Mat clean(r.cam.height, r.cam.width, CV_8UC3);
  const Pose2 robot = world.robotPose();
  const Pose2 body = world.objectPose();
  const int subframes = r.subframesFor(world);
  if (subframes <= 1) {
    r.place(world, robot, body);
    r.renderInto(clean);
    return r.finisher.finish(clean, r.params);
  }
  // Motion blur: whole frames at poses spread over the exposure (centred on
  // now, moving at the current velocities), averaged.
  const Twist2 vr = world.robotVelocity();
  const Vec2 vr_world = robot.rotateToWorld(Vec2(vr.vx, vr.vy));
  const Twist2 vo = world.objectVelocityWorld();
  auto at = [](const Pose2& p, const Vec2& v, double w, double dt) {
    return Pose2{p.x + v.x() * dt, p.y + v.y() * dt, p.yaw + w * dt};
  };
  const double T = r.params.effects.exposure_time;
  cv::Mat acc = cv::Mat::zeros(clean.size(), CV_32FC3);
  for (int k = 0; k < subframes; ++k) {
    const double dt = (static_cast<double>(k) / (subframes - 1) - 0.5) * T;
    r.place(world, at(robot, vr_world, vr.wz, dt), at(body, Vec2(vo.vx, vo.vy), vo.wz, dt));
    r.renderInto(clean);
    cv::accumulate(clean, acc);
  }
  acc.convertTo(clean, CV_8UC3, 1.0 / subframes);
  r.place(world, robot, body);
  return r.finisher.finish(clean, r.params);
}

bool OnboardRenderer::project(const Eigen::Vector3d& p_world, const Pose2& robot, cv::Point2d& pixel) const {
  const Vec3 c = cameraPose(robot).inverse() * p_world;
  if (c.z() <= 1e-9) return false;
  const Eigen::Vector2d uv = impl_->rays.normalisedToPixel({c.x() / c.z(), c.y() / c.z()});
  pixel = {uv.x(), uv.y()};
  return true;
}

Eigen::Isometry3d OnboardRenderer::cameraPose(const Pose2& robot) const {
  return onFloor(robot) * impl_->T_robot_optical;
}

Eigen::Isometry3d OnboardRenderer::objectTagPose(const World& world, std::size_t index) const {
  if (index >= impl_->scene.object_tags.size())
    throw InputError("onboard renderer: no object tag " + std::to_string(index));
  return impl_->objectFrame(world.object(), world.objectPose()) * impl_->scene.object_tags[index].T_parent_tag;
}

void OnboardRenderer::setEffects(const CameraEffects& effects) {
  validate(effects);
  impl_->params.effects = effects;
}

const CameraEffects& OnboardRenderer::effects() const { return impl_->params.effects; }

const CameraIntrinsics& OnboardRenderer::intrinsics() const { return impl_->cam; }

const OnboardScene& OnboardRenderer::scene() const { return impl_->scene; }

}  // namespace cp::sim
