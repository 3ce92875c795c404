// What the console shows besides the tick: the scene's colours from core's
// palette (the figures' and the overlay's), the app's warnings for the log
// panel, the robot's link and bumper, and the push's clock that the signal
// plots run on.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/palette.hpp"
#include "loopback_console.hpp"
#include "ui/console_server.hpp"
// After Eigen (via ui/): httplib's <resolv.h> breaks Eigen when it comes first.
#include <httplib.h>

using cp::ui::ConsoleServer;
using nlohmann::json;

namespace {
json get(const ConsoleServer& s, const char* path) {
  httplib::Client c("127.0.0.1", s.port());
  c.set_read_timeout(10, 0);
  auto r = c.Get(path);
  EXPECT_TRUE(r) << path;
  return r ? json::parse(r->body) : json();
}
}  // namespace

TEST(ConsoleContent, SceneCarriesCorePaletteForThePageToDrawWith) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  s.setScene(cp::ui::SceneInfo{});
  const json p = get(s, "/api/scene")["palette"];
  namespace pal = cp::palette;
  EXPECT_EQ(p["robot"], pal::hex(pal::kRobot));
  EXPECT_EQ(p["object"], pal::hex(pal::kObject));
  EXPECT_EQ(p["goal"], pal::hex(pal::kGoal));
  EXPECT_EQ(p["path"], pal::hex(pal::kPath));
  EXPECT_EQ(p["corridor"], pal::hex(pal::kCorridorEdge));
  EXPECT_EQ(p["target"], pal::hex(pal::kTarget));
  EXPECT_EQ(pal::hex({31, 119, 180}), "#1f77b4");
}

TEST(ConsoleContent, WarningsReachTheLogPanelBoundedAndStampedWithTheSessionTime) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  s.publishLog({"warning", "before any tick", cp::ui::kUnknown});
  cp::ui::TickInfo k;
  k.t = 12.5;
  s.publishTick(k);
  const std::size_t n = ConsoleServer::kLogLines + 5;
  for (std::size_t i = 1; i < n; ++i) s.publishLog({"warning", "line " + std::to_string(i), cp::ui::kUnknown});
  s.publishLog({"error", "the last one", 3.0});
  const json st = get(s, "/api/state");
  ASSERT_EQ(st["log"].size(), ConsoleServer::kLogLines);
  EXPECT_EQ(st["log_next"], n + 1);  // every line counted, the oldest dropped
  EXPECT_EQ(st["log"].back()["text"], "the last one");
  EXPECT_EQ(st["log"].back()["level"], "error");
  EXPECT_DOUBLE_EQ(st["log"].back()["t"].get<double>(), 3.0);
  // A line without its own time gets the latest tick's.
  EXPECT_DOUBLE_EQ(st["log"][0]["t"].get<double>(), 12.5);
}

TEST(ConsoleContent, TickCarriesTheRobotLinkAndThePushClock) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  cp::ui::TickInfo waiting;
  waiting.t = 4.0;
  s.publishTick(waiting);
  cp::ui::TickInfo pushing;
  pushing.t = 10.0;
  pushing.push_t = 0.25;
  cp::ui::RobotLink link;
  link.driver = "robotino_rest";
  link.state = "degraded";
  link.error = "timeout";
  link.bumper = true;
  pushing.link = link;
  s.publishTick(pushing);
  const json st = get(s, "/api/state");
  EXPECT_DOUBLE_EQ(st["push_t"].get<double>(), 0.25);
  EXPECT_EQ(st["link"]["state"], "degraded");
  EXPECT_EQ(st["link"]["driver"], "robotino_rest");
  EXPECT_EQ(st["link"]["error"], "timeout");
  EXPECT_TRUE(st["link"]["bumper"].get<bool>());
  EXPECT_TRUE(st["link"]["battery_v"].is_null());  // not reported: unknown, not 0 V
  // The plots take push_t: null while the session waited, so they start at the push.
  const json h = get(s, "/api/history");
  ASSERT_EQ(h["columns"]["push_t"].size(), 2u);
  EXPECT_TRUE(h["columns"]["push_t"][0].is_null());
  EXPECT_DOUBLE_EQ(h["columns"]["push_t"][1].get<double>(), 0.25);
}
