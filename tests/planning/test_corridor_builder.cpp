#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include "core/errors.hpp"
#include "planning/corridor_builder.hpp"

using cp::Vec2;
using namespace cp::planning;

namespace {
PlanResult straightPlan(std::vector<double> clearance) {
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < clearance.size(); ++i) pts.emplace_back(0.1 * i, 0.0);
  PlanResult r;
  r.path = cp::Path(pts);
  r.clearance = std::move(clearance);
  return r;
}

/// Collects what spdlog logs while it lives.
struct LogCapture {
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(32);
  std::shared_ptr<spdlog::logger> previous = spdlog::default_logger();
  LogCapture() { spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink)); }
  ~LogCapture() { spdlog::set_default_logger(previous); }
  bool contains(const std::string& s) const {
    for (const auto& line : sink->last_formatted()) if (line.find(s) != std::string::npos) return true;
    return false;
  }
};
}  // namespace

TEST(CorridorBuilder, FixedWidthIsTwiceTheSmallestClearance) {
  const PlanResult r = straightPlan({1.0, 0.9, 0.8, 0.95, 1.0});
  const cp::Corridor c = buildCorridor(r, 0.23, 0.12);
  EXPECT_DOUBLE_EQ(c.width(), 1.6);
  EXPECT_FALSE(c.hasWidthProfile());
  EXPECT_NEAR(c.zeta(), 1.0, 1e-12);
}

TEST(CorridorBuilder, PerWaypointFollowsTheProfileAndCaps) {
  const PlanResult r = straightPlan({1.0, 0.9, 0.8, 0.95, 1.0});
  const cp::Corridor c = buildCorridor(r, 0.23, 0.12, {WidthMode::PerWaypoint, 1.9});
  ASSERT_TRUE(c.hasWidthProfile());
  EXPECT_DOUBLE_EQ(c.widthAt(0), 1.9);  // capped
  EXPECT_DOUBLE_EQ(c.widthAt(1), 1.8);
  EXPECT_DOUBLE_EQ(c.widthAt(2), 1.6);
  EXPECT_DOUBLE_EQ(c.width(), 1.6);
  const cp::Corridor fixed = buildCorridor(r, 0.23, 0.12, {WidthMode::Fixed, 1.0});
  EXPECT_DOUBLE_EQ(fixed.width(), 1.0);
  EXPECT_NEAR(fixed.zeta(), 1.0 / (4 * 0.35), 1e-12);
}

TEST(CorridorBuilder, WarnsWhenTheRobotCannotPassTheObject) {
  LogCapture log;
  buildCorridor(straightPlan({0.5, 0.5, 0.5}), 0.23, 0.12);  // w = 1.0 < 1.4
  EXPECT_TRUE(log.contains("cannot pass beside"));
  LogCapture quiet;
  buildCorridor(straightPlan({0.8, 0.8, 0.8}), 0.23, 0.12);  // w = 1.6
  EXPECT_FALSE(quiet.contains("cannot pass beside"));
}

TEST(CorridorBuilder, RefusesACorridorThatCannotHoldTheObject) {
  try {
    buildCorridor(straightPlan({0.5, 0.1, 0.5}), 0.23, 0.12);  // w = 0.2 < 0.24
    FAIL() << "expected InputError";
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot hold the object"), std::string::npos) << e.what();
  }
  EXPECT_THROW(buildCorridor(straightPlan({0.5, 0.5}), 0.23, 0.12, {WidthMode::Fixed, 0.2}), cp::InputError);
  EXPECT_THROW(buildCorridor(straightPlan({0.5, 0.5}), 0.0, 0.12), cp::InputError);
  PlanResult mismatched = straightPlan({0.5, 0.5});
  mismatched.clearance.pop_back();
  EXPECT_THROW(buildCorridor(mismatched, 0.23, 0.12), cp::InputError);
  EXPECT_THROW(parseWidthMode("wide", "corridor.mode"), cp::InputError);
}
