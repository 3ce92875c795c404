#include <gtest/gtest.h>

#include "core/corridor.hpp"
#include "core/errors.hpp"

using namespace cp;

TEST(Corridor, ZetaMatchesSectionIV) {
  // w / (4 (r_R + r_O)) with the paper's radii; capped at 1.
  EXPECT_NEAR(inflexibility(1.0, 0.23, 0.06), 1.0 / (4 * 0.29), 1e-12);  // 0.862 (Fig. 8)
  EXPECT_NEAR(inflexibility(1.0, 0.23, 0.06), 0.862, 1e-3);
  EXPECT_DOUBLE_EQ(inflexibility(1.8, 0.23, 0.10), 1.0);
  EXPECT_NEAR(inflexibility(1.2, 0.23, 0.10), 1.2 / 1.32, 1e-12);
}

TEST(Corridor, RejectsNonPositiveWidthAndRadii) {
  const Path p({{0, 0}, {1, 0}});
  EXPECT_THROW(Corridor(p, 0.0, 0.23, 0.1), InputError);
  EXPECT_THROW(Corridor(p, 1.0, -0.23, 0.1), InputError);
  EXPECT_THROW(Corridor(Path(), 1.0, 0.23, 0.1), InputError);
  EXPECT_THROW(Corridor(p, std::vector<double>{1.0}, 0.23, 0.1), InputError);
}

TEST(Corridor, ViolationIsDistancePlusRadiusMinusHalfWidth) {
  const Corridor c(Path({{0, 0}, {4, 0}}), 1.6, 0.23, 0.1);
  EXPECT_NEAR(c.violation({2.0, 0.5}, 0.23), 0.5 + 0.23 - 0.8, 1e-12);
  EXPECT_LT(c.violation({2.0, 0.0}, 0.23), 0.0);
  EXPECT_GT(c.violation({2.0, 0.7}, 0.23), 0.0);
}

TEST(Corridor, WidthProfileInterpolatesAndMinIsWidth) {
  const Corridor c(Path({{0, 0}, {1, 0}, {2, 0}}), std::vector<double>{2.0, 1.0, 2.0}, 0.23, 0.1);
  EXPECT_DOUBLE_EQ(c.width(), 1.0);
  EXPECT_NEAR(c.widthAtArc(0.5), 1.5, 1e-12);
  EXPECT_NEAR(c.zetaAt(0), 1.0, 1e-12);
  EXPECT_NEAR(c.zetaAt(1), 1.0 / 1.32, 1e-12);
}
