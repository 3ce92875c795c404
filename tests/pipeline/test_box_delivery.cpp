// The Box-Delivery generator keeps the benchmark's rules for every layout
// and seed, and one seed gives one room.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "pipeline/box_delivery.hpp"

using namespace cp;
using namespace cp::pipeline;

namespace {

const BoxDeliveryLayout kLayouts[] = {BoxDeliveryLayout::Empty, BoxDeliveryLayout::SmallColumns,
                                      BoxDeliveryLayout::LargeColumns, BoxDeliveryLayout::Divider};

double wallDistance(const Rect& r, double w, double h) {
  return std::min({r.lo.x(), r.lo.y(), w - r.hi.x(), h - r.hi.y()});
}

}  // namespace

TEST(BoxDelivery, EveryLayoutKeepsTheRules) {
  for (const bool large : {false, true})
    for (const BoxDeliveryLayout layout : kLayouts)
      for (std::uint64_t seed = 1; seed <= 25; ++seed) {
        const BoxDeliveryRoom b = makeBoxDelivery(layout, large, seed);
        const std::string what = layoutName(layout) + (large ? " large" : "") + " seed " + std::to_string(seed);
        EXPECT_DOUBLE_EQ(b.width, 10.0);
        EXPECT_DOUBLE_EQ(b.height, large ? 10.0 : 5.0);
        ASSERT_EQ(b.room.objects.size(), large ? 20u : 10u) << what;
        // The receptacle: 1.5 m square in the top-right corner, taking boxes away.
        EXPECT_DOUBLE_EQ(b.receptacle.hi.x() - b.receptacle.lo.x(), kReceptacleSize);
        EXPECT_DOUBLE_EQ(b.receptacle.hi.y(), b.height);
        ASSERT_TRUE(b.room.receptacle);
        EXPECT_TRUE(b.room.receptacle->takes_away);
        EXPECT_NEAR(b.room.receptacle->area(), kReceptacleSize * kReceptacleSize, 1e-9);
        switch (layout) {
          case BoxDeliveryLayout::Empty: EXPECT_TRUE(b.obstacles.empty()) << what; break;
          case BoxDeliveryLayout::Divider:
            ASSERT_EQ(b.obstacles.size(), 1u);
            EXPECT_DOUBLE_EQ(b.obstacles[0].hi.x() - b.obstacles[0].lo.x(), kDividerLength);
            EXPECT_DOUBLE_EQ(b.obstacles[0].hi.y() - b.obstacles[0].lo.y(), kDividerWidth);
            EXPECT_DOUBLE_EQ(b.obstacles[0].hi.x(), b.width);  // from the receptacle's wall
            break;
          default: {
            const int most = layout == BoxDeliveryLayout::SmallColumns ? 2 : 7;
            EXPECT_GE(b.columns_drawn, 1) << what;
            EXPECT_LE(b.columns_drawn, most) << what;
            EXPECT_GE(b.obstacles.size(), 1u) << what;
            EXPECT_LE(static_cast<int>(b.obstacles.size()), b.columns_drawn) << what;
            for (std::size_t i = 0; i < b.obstacles.size(); ++i) {
              const Rect& c = b.obstacles[i];
              EXPECT_NEAR(c.hi.x() - c.lo.x(), kColumnSize, 1e-9);
              EXPECT_NEAR(c.hi.y() - c.lo.y(), kColumnSize, 1e-9);
              EXPECT_GE(wallDistance(c, b.width, b.height), kColumnWallClearance - 1e-9) << what;
              for (std::size_t j = i + 1; j < b.obstacles.size(); ++j)
                EXPECT_GE(c.distance(b.obstacles[j]), kColumnGap - 1e-9) << what << " columns " << i << ", " << j;
            }
          }
        }
        // Boxes: inside the room, off the obstacles and the receptacle, apart.
        for (std::size_t i = 0; i < b.room.objects.size(); ++i) {
          const TidyObject& o = b.room.objects[i];
          const Vec2 p = o.start.position();
          const double r = o.radius();
          EXPECT_NEAR(r, std::sqrt(2.0) * 0.5 * kBoxSize, 1e-6);
          EXPECT_FALSE(o.goal);
          EXPECT_GE(std::min({p.x(), p.y(), b.width - p.x(), b.height - p.y()}), r) << what;
          EXPECT_GT(b.receptacle.distance(p), r) << what;
          for (const Rect& c : b.obstacles) EXPECT_GT(c.distance(p), r) << what;
          for (std::size_t j = i + 1; j < b.room.objects.size(); ++j)
            EXPECT_GT((p - b.room.objects[j].start.position()).norm(), 2.0 * r) << what;
        }
      }
}

TEST(BoxDelivery, OneSeedOneRoom) {
  for (const BoxDeliveryLayout layout : kLayouts) {
    const BoxDeliveryRoom a = makeBoxDelivery(layout, false, 7), b = makeBoxDelivery(layout, false, 7);
    const BoxDeliveryRoom c = makeBoxDelivery(layout, false, 8);
    ASSERT_EQ(a.room.objects.size(), b.room.objects.size());
    double moved = 0.0;
    for (std::size_t i = 0; i < a.room.objects.size(); ++i) {
      EXPECT_EQ(a.room.objects[i].start.x, b.room.objects[i].start.x);
      EXPECT_EQ(a.room.objects[i].start.y, b.room.objects[i].start.y);
      EXPECT_EQ(a.room.objects[i].start.yaw, b.room.objects[i].start.yaw);
      moved += (a.room.objects[i].start.position() - c.room.objects[i].start.position()).norm();
    }
    EXPECT_EQ(a.room.map.cells, b.room.map.cells);
    EXPECT_EQ(a.room.robot_start.x, b.room.robot_start.x);
    EXPECT_GT(moved, 1.0) << layoutName(layout) << ": seeds 7 and 8 gave the same boxes";
  }
}

TEST(BoxDelivery, TheMapBlocksTheObstaclesAndLeavesTheFloor) {
  const BoxDeliveryRoom b = makeBoxDelivery(BoxDeliveryLayout::Divider, false, 3);
  const OccupancyGrid& g = b.room.map;
  auto blockedAt = [&g](const Vec2& p) {
    int cx = 0, cy = 0;
    g.worldToCell(p, cx, cy);
    return g.blocked(cx, cy);
  };
  EXPECT_TRUE(blockedAt(Vec2(5.0, 2.5)));    // the divider
  EXPECT_FALSE(blockedAt(Vec2(1.0, 2.5)));   // the way round its end
  EXPECT_FALSE(blockedAt(Vec2(9.9, 4.9)));   // the receptacle's corner is floor
  EXPECT_TRUE(blockedAt(Vec2(10.02, 2.0)));  // the wall
  EXPECT_NEAR(g.widthMetres(), 10.1, 1e-9);  // one wall cell each side
}

TEST(BoxDelivery, UnknownLayoutIsNamed) {
  try {
    parseBoxDeliveryLayout("pillars", "--layout");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--layout"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pillars"), std::string::npos);
  }
}
