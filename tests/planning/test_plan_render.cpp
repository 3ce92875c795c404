#include <gtest/gtest.h>

#include "planning/plan_render.hpp"
#include "test_maps.hpp"

using cp::Vec2;
using namespace cp::planning;

TEST(PlanRender, DrawsMapCorridorAndPath) {
  cp::OccupancyGrid g = test_maps::emptyMap(4.0, 2.0);
  const cp::Corridor c(cp::Path({Vec2(0.5, 1.0), Vec2(3.5, 1.0)}), 0.8, 0.23, 0.12);
  RenderOptions o;
  o.pixels_per_cell = 4;
  o.robot_trajectory = {Vec2(0.5, 0.7), Vec2(3.0, 0.7)};
  o.goal = Vec2(3.5, 1.0);
  const cv::Mat img = renderPlan(g, c, o);
  ASSERT_EQ(img.cols, 80 * 4);
  ASSERT_EQ(img.rows, 40 * 4);
  const auto px = [&](Vec2 w) {
    const cv::Point2d p = worldToPixel(g, 4, w);
    return img.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
  };
  const cv::Vec3b on_path = px(Vec2(2.0, 1.0));
  EXPECT_GT(on_path[2], 150);  // red
  EXPECT_LT(on_path[1], 100);
  const cv::Vec3b in_corridor = px(Vec2(2.0, 1.25));  // yellow tint: blue channel low
  EXPECT_LT(in_corridor[0], 200);
  EXPECT_GT(in_corridor[2], 200);
  const cv::Vec3b outside = px(Vec2(2.0, 1.6));
  EXPECT_EQ(outside, cv::Vec3b(255, 255, 255));
  const cv::Vec3b wall = px(Vec2(2.0, 0.02));
  EXPECT_LT(wall[0], 100);
  const cv::Vec3b robot = px(Vec2(2.0, 0.7));
  EXPECT_GT(robot[0], robot[2]);  // blue trajectory
  // The image's top row is the map's top: world y grows upwards.
  EXPECT_LT(worldToPixel(g, 4, Vec2(1.0, 1.9)).y, worldToPixel(g, 4, Vec2(1.0, 0.1)).y);
}
