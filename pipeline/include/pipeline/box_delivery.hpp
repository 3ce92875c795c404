#pragma once
// The Box-Delivery task of the Bench-Push benchmark as a room to tidy,
// generated from a seed: a room of 10 x 5 m with 10 boxes of 0.44 m (the
// large room: 10 x 10 m with 20), a square receptacle 1.5 m wide in the
// top-right corner that takes every delivered box away, and one of four
// layouts: no obstacle, 1-2 or 1-7 columns of 1 x 1 m (at least 2 m apart
// and 0.8 m clear of the walls), or a horizontal divider of 8 x 0.5 m
// reaching from the receptacle's wall (the right one) across the middle.
// A library file of pipeline (not eval) because it makes a room like a
// scene does and `tidy` runs it; eval's harness is the Table I protocol.
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/tidy_room.hpp"

namespace cp::pipeline {

enum class BoxDeliveryLayout { Empty, SmallColumns, LargeColumns, Divider };

/// "empty" | "small_columns" | "large_columns" | "divider"; InputError
/// naming `option` and the text otherwise.
BoxDeliveryLayout parseBoxDeliveryLayout(const std::string& text, const std::string& option);
std::string layoutName(BoxDeliveryLayout layout);

// The benchmark's rules (metres).
inline constexpr double kBoxSize = 0.44;
inline constexpr double kReceptacleSize = 1.5;
inline constexpr double kColumnSize = 1.0;
inline constexpr double kColumnGap = 2.0;           ///< least distance between two columns
inline constexpr double kColumnWallClearance = 0.8; ///< least distance of a column from a wall
inline constexpr double kDividerLength = 8.0, kDividerWidth = 0.5;
/// Our choices where the task leaves them open: a box's mass and floor
/// friction, and how far a box's bounding circle keeps from walls,
/// obstacles and the other boxes when placed (room for the robot, 0.46 m
/// wide, to come round it).
inline constexpr double kBoxMass = 2.0;             ///< kg
inline constexpr double kBoxFriction = 0.4;
inline constexpr double kBoxPlacementGap = 0.5;

struct Rect {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  bool contains(const Vec2& p) const { return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y(); }
  /// Euclidean distance from the rectangle to a point (0 inside) / to another rectangle.
  double distance(const Vec2& p) const;
  double distance(const Rect& o) const;
};

struct BoxDeliveryRoom {
  TidyRoom room;
  double width = 10.0, height = 5.0;
  Rect receptacle;
  std::vector<Rect> obstacles;  ///< the columns, or the divider
  int columns_drawn = 0;        ///< how many columns the draw asked for (fewer fit: obstacles.size())
};

/// The room of `layout` (large: 10 x 10 m, 20 boxes) for `seed`: the same
/// arguments give the same room.
BoxDeliveryRoom makeBoxDelivery(BoxDeliveryLayout layout, bool large, std::uint64_t seed);

}  // namespace cp::pipeline
