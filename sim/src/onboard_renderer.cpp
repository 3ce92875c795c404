#include "sim/onboard_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "camera_rays.hpp"
#include "mover_solids.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "ray_render.hpp"
#include "sim/world.hpp"
#include "tag_bitmap.hpp"
#include "wall_faces.hpp"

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

  // The tag image's corners (white border included), world frame.
  std::array<Vec3, 4> corners() const {
    const double h = 0.5 * bitmap->total_width * cell;
    const Eigen::Matrix3d R_world_tag = R_tag_world.transpose();
    return {origin + R_world_tag * Vec3(h, h, 0), origin + R_world_tag * Vec3(-h, h, 0),
            origin + R_world_tag * Vec3(-h, -h, 0), origin + R_world_tag * Vec3(h, -h, 0)};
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

// A box in normalised image coordinates (x / z, y / z of the camera frame)
// that holds the image of a tag or a solid: a ray through a point outside it
// cannot hit the thing. Built from the thing's faces (convex polygons)
// clipped to the frustum of the image's rays, so parts beside or behind the
// camera do not widen it; the image of a clipped face is the hull of its
// vertices' images.
struct ImageBox {
  double x0 = -kInf, y0 = -kInf, x1 = kInf, y1 = kInf;  // default: everything
  bool contains(const Eigen::Vector2d& n) const { return n.x() >= x0 && n.x() <= x1 && n.y() >= y0 && n.y() <= y1; }
  static ImageBox none() { return {kInf, kInf, -kInf, -kInf}; }
};

class ImageBoxBuilder {
 public:
  /// `view`: the box of every ray of the image.
  explicit ImageBoxBuilder(const ImageBox& view) : view_(view) {}

  /// A convex polygon, camera frame.
  void add(std::vector<Vec3> poly) {
    // Keep x0 z <= x <= x1 z and y0 z <= y <= y1 z (Sutherland-Hodgman).
    const std::array<Eigen::Vector3d, 4> planes{Vec3(1, 0, -view_.x0), Vec3(-1, 0, view_.x1), Vec3(0, 1, -view_.y0),
                                                 Vec3(0, -1, view_.y1)};
    std::vector<Vec3> out;
    for (const Vec3& pl : planes) {
      out.clear();
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3& a = poly[i];
        const Vec3& b = poly[(i + 1) % poly.size()];
        const double fa = pl.dot(a), fb = pl.dot(b);
        if (fa >= 0.0) out.push_back(a);
        if ((fa >= 0.0) != (fb >= 0.0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
      }
      poly.swap(out);
      if (poly.empty()) return;
    }
    for (const Vec3& p : poly) {
      // Inside the frustum z >= 0; z = 0 only at the camera centre.
      if (!(p.z() > 1e-12)) {
        unbounded_ = true;
        return;
      }
      const double x = p.x() / p.z(), y = p.y() / p.z();
      box_ = {std::min(box_.x0, x), std::min(box_.y0, y), std::max(box_.x1, x), std::max(box_.y1, y)};
    }
  }

  ImageBox box() const {
    if (unbounded_) return {};
    if (!(box_.x0 <= box_.x1)) return ImageBox::none();
    // Rounding margin: a ray through the hull's edge stays inside.
    const double m = 1e-9 * (1.0 + std::max({std::abs(box_.x0), std::abs(box_.x1), std::abs(box_.y0), std::abs(box_.y1)}));
    return {box_.x0 - m, box_.y0 - m, box_.x1 + m, box_.y1 + m};
  }

 private:
  ImageBox view_;
  ImageBox box_ = ImageBox::none();
  bool unbounded_ = false;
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
  render::FrameFinisher finisher, reference_finisher;

  // Per map: the Chebyshev distance (in cells) of every cell to the nearest
  // blocked one, so the march skips open floor in jumps.
  const OccupancyGrid* field_map = nullptr;
  bool field_border = true;
  cv::Mat free_cells;  // CV_8U (saturated at 255; 0 = blocked), map->height rows x map->width columns
  double map_cos = 1.0, map_sin = 0.0, inv_res = 20.0;
  // The faces of the map's blocked cells (the fast path's walls) and their
  // outward normals in the world by side (WallFace::side()).
  WallFaces faces;
  std::array<Vec2, 4> side_normals{};

  // Per camera: the undistorted normalised coordinates of every pixel corner
  // and its unit ray in the camera frame, (width + 1) x (height + 1), corner
  // (x, y) at pixel (x - 0.5, y - 0.5); the box of them all.
  std::vector<Eigen::Vector2d> corner_n;
  std::vector<Vec3> corner_ray;
  ImageBox image_box;
  // The fast path's colours: background, floor (plain, the checker's two),
  // walls by side (WallFace::side()) and their tops (index 4).
  Colour background_colour{}, floor_plain{}, floor_even{}, floor_odd{};
  std::array<Colour, 5> wall_colours{};

  // Per (sub-)frame.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // optical -> world
  Vec3 C = Vec3::Zero();                            // camera centre, world
  const OccupancyGrid* map = nullptr;
  bool border_walls = true;
  std::vector<render::Prism> prisms;
  std::vector<render::Cylinder> cylinders;
  Colour object_colour{0, 0, 0};
  std::vector<render::MoverSolid> mover_solids;  // the world's movers (no tags)
  Vec2 object_centre = Vec2::Zero();
  double object_radius = 0.0, object_height = 0.0;
  // The fast path's culling: the walls from `faces` (the camera below the
  // walls' top in an open cell; otherwise the march), the object only in its
  // image box, only the tags seen from the front whose box meets the image.
  bool walls_by_faces = false;
  ImageBox object_box;
  std::vector<ImageBox> decal_boxes;
  std::vector<std::size_t> live_decals;

  Impl(const CameraIntrinsics& c, const Eigen::Isometry3d& T) : cam(c), rays(c), T_robot_optical(T) {
    const int W = cam.width + 1, H = cam.height + 1;
    corner_n.resize(static_cast<std::size_t>(W) * H);
    corner_ray.resize(corner_n.size());
    image_box = {kInf, kInf, -kInf, -kInf};
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Eigen::Vector2d n = rays.pixelToNormalised(x - 0.5, y - 0.5);
        corner_n[static_cast<std::size_t>(y) * W + x] = n;
        corner_ray[static_cast<std::size_t>(y) * W + x] = Vec3(n.x(), n.y(), 1.0).normalized();
        image_box = {std::min(image_box.x0, n.x()), std::min(image_box.y0, n.y()), std::max(image_box.x1, n.x()),
                     std::max(image_box.y1, n.y())};
      }
    // Sub-samples lie between corners, but the table's bilinear
    // interpolation may overshoot them by rounding.
    image_box = {image_box.x0 - 1e-6, image_box.y0 - 1e-6, image_box.x1 + 1e-6, image_box.y1 + 1e-6};
  }

  double topTagHeight(const ObjectSpec& spec) const {
    return scene.object_top_tag && scene.object_top_tag->height > 0.0 ? scene.object_top_tag->height : spec.height;
  }

  Eigen::Isometry3d objectFrame(const ObjectSpec& spec, const Pose2& body) const {
    const Vec2 c = body.transformToWorld(spec.bounding_centre);
    return onFloor(Pose2{c.x(), c.y(), body.yaw});
  }

  // Sets the camera and the object at these poses.
  void place(const World& world, const Pose2& robot, const Pose2& body, double mover_dt = 0.0) {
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
    std::vector<MoverState> movers = world.movers();
    for (MoverState& m : movers) m.position += mover_dt * m.velocity;
    mover_solids = render::placeMoverSolids(movers, render::toColour(params.robot_bgr), 1e9);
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
    cull();
  }

  Vec3 toCamera(const Vec3& p_world) const { return R.transpose() * (p_world - C); }

  // The fast path's per-frame culling (see the members).
  void cull() {
    walls_by_faces = false;
    if (!free_cells.empty() && C.z() < scene.obstacle_height) {
      int cx, cy;
      map->worldToCell(C.head<2>(), cx, cy);
      if (map->inBounds(cx, cy) && map->at(cx, cy) == 0) {
        walls_by_faces = true;
        faces.look(toCells(C.head<2>()));
      }
    }
    // The object's solids by their faces (a cylinder inside its
    // circumscribed 16-gon prism).
    ImageBoxBuilder object_image(image_box);
    auto addPrism = [&](const std::vector<Vec2>& footprint, double height) {
      std::vector<Vec3> bottom, top;
      for (std::size_t i = 0; i < footprint.size(); ++i) {
        const Vec2& a = footprint[i];
        const Vec2& b = footprint[(i + 1) % footprint.size()];
        object_image.add({toCamera(Vec3(a.x(), a.y(), 0.0)), toCamera(Vec3(b.x(), b.y(), 0.0)),
                          toCamera(Vec3(b.x(), b.y(), height)), toCamera(Vec3(a.x(), a.y(), height))});
        bottom.push_back(toCamera(Vec3(a.x(), a.y(), 0.0)));
        top.push_back(toCamera(Vec3(a.x(), a.y(), height)));
      }
      object_image.add(bottom);
      object_image.add(top);
    };
    for (const render::Prism& p : prisms) addPrism(p.vertices, p.height);
    for (const render::Cylinder& c : cylinders) {
      std::vector<Vec2> polygon;
      for (int k = 0; k < 16; ++k) {
        const double a = 2.0 * kPi * k / 16, r = c.radius / std::cos(kPi / 16);
        polygon.emplace_back(c.centre.x() + r * std::cos(a), c.centre.y() + r * std::sin(a));
      }
      addPrism(polygon, c.height);
    }
    object_box = object_image.box();
    decal_boxes.resize(decals.size());
    live_decals.clear();
    for (std::size_t i = 0; i < decals.size(); ++i) {
      const Decal& dc = decals[i];
      ImageBoxBuilder tag_image(image_box);
      std::vector<Vec3> corners;
      for (const Vec3& p : dc.corners()) corners.push_back(toCamera(p));
      tag_image.add(corners);
      decal_boxes[i] = tag_image.box();
      // Seen from the front only (the camera on the side its normal points
      // to) and somewhere in the image.
      if (dc.normal.dot(C - dc.origin) > 0.0 && decal_boxes[i].x0 <= decal_boxes[i].x1) live_decals.push_back(i);
    }
  }

  // World point -> continuous cell coordinates of the map.
  Vec2 toCells(const Vec2& p) const {
    const Vec2 rel = p - map->origin.position();
    return {inv_res * (map_cos * rel.x() + map_sin * rel.y()), inv_res * (-map_sin * rel.x() + map_cos * rel.y())};
  }

  void updateFreeCells() {
    if (map == field_map && border_walls == field_border) return;
    field_map = map;
    field_border = border_walls;
    free_cells.release();
    if (map == nullptr || map->width <= 0 || map->height <= 0) return;
    inv_res = 1.0 / map->resolution;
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
    faces.build(*map, border_walls);
    for (int side = 0; side < 4; ++side) {
      const int axis = side / 2, step = side % 2 == 0 ? 1 : -1;
      side_normals[side] = map->origin.rotateToWorld(axis == 0 ? Vec2(-step, 0.0) : Vec2(0.0, -step));
      wall_colours[side] = render::scaled(render::toColour(params.obstacle_bgr), faceShade(side_normals[side]));
    }
    wall_colours[4] = render::scaled(render::toColour(params.obstacle_bgr), 1.15);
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

  // What marchWalls finds, from the faces that look at the camera: with the
  // camera below the walls' top a ray either meets the first face it
  // crosses below the top (a side) or rises over every wall.
  bool faceWalls(const Vec3& d, double s_max, WallHit& hit) const {
    const double limit = std::min(s_max, d.z() > 0.0 ? (scene.obstacle_height - C.z()) / d.z() : kInf);
    const Vec2 ld(inv_res * (map_cos * d.x() + map_sin * d.y()), inv_res * (-map_sin * d.x() + map_cos * d.y()));
    if (ld.x() == 0.0 && ld.y() == 0.0) return false;
    const WallFace* f = nullptr;
    if (!faces.first(ld, limit, hit.s, f)) return false;
    hit.top = false;
    hit.side = f->side();
    hit.normal = side_normals[hit.side];
    return true;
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

  // render::tiledFloor with its colours computed once.
  Colour fastFloor(const Vec2& p) const {
    if (params.floor_tile <= 0.0) return floor_plain;
    const double tx = p.x() / params.floor_tile, ty = p.y() / params.floor_tile;
    if (!(std::abs(tx) < 1e9 && std::abs(ty) < 1e9)) return floor_plain;
    return ((render::floorInt(tx) + render::floorInt(ty)) & 1) ? floor_odd : floor_even;
  }

  // The reference path: every ray through the camera model, marched through
  // the grid, tested against the object and every tag.
  Sample sample(double u, double v) const {
    const Eigen::Vector2d n = rays.pixelToNormalised(u, v);
    return trace(n, (R * Vec3(n.x(), n.y(), 1.0)).normalized(), false);
  }

  // The ray through normalised image point n (world direction d, unit).
  // `fast`: with the culling of cull() (the same result).
  Sample trace(const Eigen::Vector2d& n, const Vec3& d, bool fast) const {
    Sample s;
    s.key = kKeyBackground;
    s.bgr = fast ? background_colour : render::toColour(scene.background_bgr);
    double best = kInf;
    if (d.z() < 0.0) {
      best = -C.z() / d.z();
      s.key = kKeyFloor;
      const Vec2 p = (C + best * d).head<2>();
      s.bgr = fast ? fastFloor(p) : floorColour(p);
    }
    WallHit wall;
    const bool walled = fast && walls_by_faces ? faceWalls(d, best, wall) : marchWalls(C, d, best, wall);
    if (walled && wall.s < best) {
      best = wall.s;
      const Colour base = render::toColour(params.obstacle_bgr);
      s.key = kKeyWall + (wall.top ? 4 : wall.side);
      if (fast)
        s.bgr = wall_colours[wall.top ? 4 : wall.side];
      else
        s.bgr = wall.top ? render::scaled(base, 1.15) : render::scaled(base, faceShade(wall.normal));
    }
    const RayHit obj = !fast || object_box.contains(n) ? objectHit(C, d) : RayHit{};
    if (obj.s < best) {
      best = obj.s;
      const bool top = obj.face == Face::Top;
      s.key = kKeyObject + (top ? 0 : 1);
      s.bgr = top ? object_colour : render::scaled(object_colour, faceShade(obj.normal));
    }
    if (!mover_solids.empty()) {
      Colour colour{0, 0, 0};
      int part = 0;
      const RayHit m = render::intersectMovers(mover_solids, C, d, colour, part);
      if (m.s < best) {
        best = m.s;
        const bool top = m.face == Face::Top;
        // Keys below -1 (never a tag's, never "nothing"), one per surface.
        s.key = -2 - (2 * part + (top ? 0 : 1));
        s.bgr = top ? colour : render::scaled(colour, faceShade(m.normal));
      }
    }
    // The nearest tag on (or in front of) that surface.
    double tag_s = best + kDecalTolerance;
    auto tag = [&](std::size_t i) {
      double t;
      std::uint8_t value;
      if (decals[i].hit(C, d, t, value) && t <= tag_s) {
        tag_s = t;
        const float g = static_cast<float>(value ? params.tag_white : params.tag_black);
        s.key = kKeyTag + static_cast<int>(i);
        s.bgr = {g, g, g};
      }
    };
    if (fast) {
      for (std::size_t i : live_decals)
        if (decal_boxes[i].contains(n)) tag(i);
    } else {
      for (std::size_t i = 0; i < decals.size(); ++i) tag(i);
    }
    return s;
  }

  // `reference`: every sample by sample(); otherwise the corners' rays
  // from the table and the culling of cull().
  void renderInto(cv::Mat& img, bool reference) const {
    // Tags fully supersampled (sub-pixel corners); other edges (walls, the
    // object's outline, floor tiles) 2 x 2: half the cost of a frame.
    auto fine = [](const Sample& s) { return s.key >= kKeyTag; };
    const cv::Rect all(0, 0, img.cols, img.rows);
    if (reference) {
      render::renderRegion(img, all, [this](double u, double v) { return sample(u, v); }, params, fine);
      return;
    }
    const std::size_t W = static_cast<std::size_t>(cam.width) + 1;
    render::renderRegionCorners(
        img, all,
        [this, W](int x, int y) {
          const std::size_t k = static_cast<std::size_t>(y) * W + x;
          return trace(corner_n[k], R * corner_ray[k], true);
        },
        [this](double u, double v) {
          const Eigen::Vector2d n = rays.pixelToNormalised(u, v);
          return trace(n, (R * Vec3(n.x(), n.y(), 1.0)).normalized(), true);
        },
        params, fine);
  }

  // Sub-frames for the motion blur: enough that the image moves about half
  // a pixel between two (1 = no blur). The camera turning moves every pixel.
  cv::Mat render(const World& world, bool reference);

  int subframesFor(const World& world) const {
    const double T = params.effects.exposure_time;
    if (!(T > 0.0) || params.effects.max_subframes <= 1) return 1;
    const Twist2 vr = world.robotVelocity();
    const Twist2 vo = world.objectVelocityWorld();
    constexpr double kNear = 0.5;  // m, a near distance for the translations
    double rad_per_s = std::abs(vr.wz) + std::hypot(vr.vx, vr.vy) / kNear +
                       (std::hypot(vo.vx, vo.vy) + std::abs(vo.wz) * world.objectRadius()) / kNear;
    double mover_speed = 0.0;  // m/s, the fastest mover: it smears like the object
    for (const MoverState& m : world.movers()) mover_speed = std::max(mover_speed, m.velocity.norm());
    rad_per_s += mover_speed / kNear;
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
  r.background_colour = render::toColour(scene.background_bgr);
  r.floor_plain = render::toColour(params.floor_bgr);
  r.floor_even = render::tiledFloor(params, Vec2(0.5 * params.floor_tile, 0.5 * params.floor_tile));
  r.floor_odd = render::tiledFloor(params, Vec2(1.5 * params.floor_tile, 0.5 * params.floor_tile));
  r.n_world = scene.world_tags.size();
  r.decals.resize(r.n_world + scene.object_tags.size() + (scene.object_top_tag ? 1 : 0));
  for (std::size_t i = 0; i < r.n_world; ++i)
    r.decals[i].place(&r.world_bitmaps[i], scene.world_tags[i].T_parent_tag, scene.world_tags[i].size);
}

OnboardRenderer::~OnboardRenderer() = default;
OnboardRenderer::OnboardRenderer(OnboardRenderer&&) noexcept = default;
OnboardRenderer& OnboardRenderer::operator=(OnboardRenderer&&) noexcept = default;

cv::Mat OnboardRenderer::render(const World& world) { return impl_->render(world, false); }

cv::Mat OnboardRenderer::renderReference(const World& world) { return impl_->render(world, true); }

cv::Mat OnboardRenderer::Impl::render(const World& world, bool reference) {
  Impl& r = *this;
  render::FrameFinisher& fin = reference ? reference_finisher : finisher;
  cv::Mat clean(r.cam.height, r.cam.width, CV_8UC3);
  const Pose2 robot = world.robotPose();
  const Pose2 body = world.objectPose();
  const int subframes = r.subframesFor(world);
  if (subframes <= 1) {
    r.place(world, robot, body);
    r.renderInto(clean, reference);
    return fin.finish(clean, r.params);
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
    r.place(world, at(robot, vr_world, vr.wz, dt), at(body, Vec2(vo.vx, vo.vy), vo.wz, dt), dt);
    r.renderInto(clean, reference);
    cv::accumulate(clean, acc);
  }
  acc.convertTo(clean, CV_8UC3, 1.0 / subframes);
  r.place(world, robot, body);
  return fin.finish(clean, r.params);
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
