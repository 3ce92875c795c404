#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/path.hpp"

using namespace cp;

static Path sinePath(int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double x = 2 * M_PI * i / n;
    pts.emplace_back(x, std::sin(x));
  }
  return Path(pts);
}

TEST(Path, DropsDuplicateWaypointsAndRejectsNaN) {
  Path p({{0, 0}, {0, 0}, {1, 0}, {1, 0}, {2, 0}});
  EXPECT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p.length(), 2.0);
  EXPECT_THROW(Path({{0, 0}, {NAN, 1}}), InputError);
}

TEST(Path, ResampleKeepsEndsAndSpacing) {
  const Path p = sinePath(50).resampled(0.05);
  EXPECT_NEAR((p.front() - Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.back() - Vec2(2 * M_PI, std::sin(2 * M_PI))).norm(), 0.0, 1e-12);
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double d = (p[i] - p[i - 1]).norm();
    EXPECT_LE(d, 0.05 + 1e-9);
    EXPECT_GT(d, 0.03);
  }
}

TEST(Path, ProjectionFindsClosestPoint) {
  const Path p({{0, 0}, {1, 0}, {1, 1}});
  const PathProjection pr = p.project({1.4, 0.5});
  EXPECT_EQ(pr.index, 1u);
  EXPECT_NEAR(pr.distance, 0.4, 1e-12);
  EXPECT_NEAR(pr.s, 1.5, 1e-12);
  const PathProjection win = p.projectWindow({1.4, 0.5}, 0.0, 0.9);
  EXPECT_EQ(win.index, 0u);  // the window excludes the second segment
}

TEST(Path, PointAtAndTangent) {
  const Path p({{0, 0}, {2, 0}, {2, 2}});
  EXPECT_NEAR((p.pointAt(3.0) - Vec2(2, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.tangentAt(3.0) - Vec2(0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.pointAt(-1.0) - Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.pointAt(99.0) - Vec2(2, 2)).norm(), 0.0, 1e-12);
}

TEST(Path, SinglePointPathIsUsable) {
  const Path p({{1, 1}});
  EXPECT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p.length(), 0.0);
  EXPECT_NEAR(p.project({2, 1}).distance, 1.0, 1e-12);
  EXPECT_EQ(p.resampled(0.1).size(), 1u);
}
