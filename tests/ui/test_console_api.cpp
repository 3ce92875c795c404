// The console's HTTP contract over real loopback: the token rule, goal
// validation, start/stop callbacks, history, the page's files, and MJPEG
// viewers that do not starve the JSON API.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "loopback_console.hpp"
#include "ui/console_server.hpp"
// After Eigen (via ui/): httplib pulls in <resolv.h>, whose `_res` macro
// breaks Eigen's headers when they come later.
#include <httplib.h>

using cp::ui::ConsoleOptions;
using cp::ui::ConsoleServer;
using cp::ui::TickInfo;
using nlohmann::json;

namespace {

httplib::Client client(const ConsoleServer& s) {
  httplib::Client c("127.0.0.1", s.port());
  c.set_connection_timeout(5, 0);
  c.set_read_timeout(10, 0);
  return c;
}

json body(const httplib::Result& r) { return json::parse(r->body); }

TickInfo tickAt(double t) {
  TickInfo k;
  k.t = t;
  k.state = "push";
  k.reason = "test";
  k.robot = cp::Pose2{t, 2 * t, 0.1};
  k.robot_ok = true;
  k.object = cp::Vec2(t + 0.5, 1.0);
  k.object_ok = true;
  k.object_radius = 0.12;
  k.speed = 0.1;
  return k;
}

}  // namespace

TEST(ConsoleServer, NonLoopbackHostWithoutTokenIsRefusedNamingTheOption) {
  ConsoleOptions o;
  o.host = "0.0.0.0";
  try {
    ConsoleServer s(o);
    FAIL() << "a console reachable from other machines started without a token";
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--ui-token"), std::string::npos) << e.what();
  }
  o.token = "abc";
  EXPECT_NO_THROW(ConsoleServer{o});  // constructed, never started: nothing is bound
}

TEST(ConsoleServer, TokenWithCharactersThatNeedEscapingIsRefused) {
  EXPECT_THROW(ConsoleServer{cp::test::loopbackConsole("a b")}, cp::InputError);
  EXPECT_THROW(ConsoleServer{cp::test::loopbackConsole("a;b")}, cp::InputError);
}

TEST(ConsoleServer, EveryRequestNeedsTheTokenWhenOneIsSet) {
  ConsoleServer s(cp::test::loopbackConsole("s3cret-T"));
  s.start();
  auto c = client(s);
  for (const char* path : {"/api/state", "/api/scene", "/api/history", "/", "/app.js", "/video.mjpg"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 401) << path;
  }
  auto post = c.Post("/api/stop", "{}", "application/json");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 401);

  auto wrong = c.Get("/api/state", httplib::Headers{{"Authorization", "Bearer nope"}});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 401);

  auto bearer = c.Get("/api/state", httplib::Headers{{"Authorization", "Bearer s3cret-T"}});
  ASSERT_TRUE(bearer);
  EXPECT_EQ(bearer->status, 200);
  auto query = c.Get("/api/state?token=s3cret-T");
  ASSERT_TRUE(query);
  EXPECT_EQ(query->status, 200);

  // The page opened with ?token= hands out a cookie its own files then carry.
  auto page = c.Get("/?token=s3cret-T");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  const std::string cookie = page->get_header_value("Set-Cookie");
  EXPECT_NE(cookie.find("cp_ui_token=s3cret-T"), std::string::npos) << cookie;
  auto script = c.Get("/app.js", httplib::Headers{{"Cookie", "cp_ui_token=s3cret-T"}});
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
}

TEST(ConsoleServer, WithoutTokenOnLoopbackEverythingIsOpen) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  auto c = client(s);
  auto r = c.Get("/api/state");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(body(r)["state"], "waiting");
  EXPECT_EQ(s.url(), "http://127.0.0.1:" + std::to_string(s.port()) + "/");
}

TEST(ConsoleServer, MalformedGoalGets400NamingTheField) {
  ConsoleServer s(cp::test::loopbackConsole());
  int calls = 0;
  s.onGoal([&](double, double) -> std::optional<std::string> {
    ++calls;
    return std::nullopt;
  });
  s.start();
  auto c = client(s);
  struct Case {
    const char* body;
    const char* must_contain;
  };
  for (const Case& k : {Case{"not json", "not JSON"}, Case{"[1, 2]", "object"},
                        Case{R"({"x": 1})", "'y' is missing"},
                        Case{R"({"x": "1", "y": 2})", "'x' must be a number"},
                        Case{R"({"x": 1, "y": null})", "'y' must be a number"}}) {
    auto r = c.Post("/api/goal", k.body, "application/json");
    ASSERT_TRUE(r) << k.body;
    EXPECT_EQ(r->status, 400) << k.body;
    const std::string message = body(r)["error"];
    EXPECT_NE(message.find(k.must_contain), std::string::npos) << k.body << " -> " << message;
  }
  EXPECT_EQ(calls, 0) << "a malformed goal reached the app";
}

TEST(ConsoleServer, GoalRefusedByTheAppGets400WithItsMessageAndAcceptedGoalIsReported) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.onGoal([](double x, double) -> std::optional<std::string> {
    if (x > 5) return "goal lies in an obstacle";
    return std::nullopt;
  });
  s.start();
  auto c = client(s);
  auto refused = c.Post("/api/goal", R"({"x": 6, "y": 1})", "application/json");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 400);
  EXPECT_EQ(body(refused)["error"], "goal lies in an obstacle");
  EXPECT_TRUE(body(c.Get("/api/state"))["goal"].is_null());

  auto accepted = c.Post("/api/goal", R"({"x": 2.5, "y": -1.25})", "application/json");
  ASSERT_TRUE(accepted);
  EXPECT_EQ(accepted->status, 200);
  const json goal = body(c.Get("/api/state"))["goal"];
  EXPECT_DOUBLE_EQ(goal["x"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(goal["y"].get<double>(), -1.25);
}

TEST(ConsoleServer, GoalWithoutAHandlerIsRefused) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  auto c = client(s);
  auto r = c.Post("/api/goal", R"({"x": 1, "y": 1})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
}

TEST(ConsoleServer, StartCallsTheAppOnceAndStopCallsItBeforeReplying) {
  ConsoleServer s(cp::test::loopbackConsole());
  std::atomic<int> starts{0}, stops{0};
  s.onStart([&] { ++starts; });
  s.onStop([&] { ++stops; });
  s.start();
  auto c = client(s);
  auto first = c.Post("/api/start", "{}", "application/json");
  ASSERT_TRUE(first);
  EXPECT_EQ(first->status, 200);
  auto second = c.Post("/api/start", "{}", "application/json");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 409);
  EXPECT_EQ(starts, 1);
  EXPECT_TRUE(body(c.Get("/api/state"))["started"].get<bool>());

  auto stop = c.Post("/api/stop", "{}", "application/json");
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 200);
  EXPECT_EQ(stops, 1) << "the reply came before the app was told to stop";
  EXPECT_TRUE(body(c.Get("/api/state"))["stopped"].get<bool>());
}

TEST(ConsoleServer, StateCarriesTheLatestTickWithUnknownsAsNull) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  TickInfo k = tickAt(1.5);
  k.target = cp::Vec2(3, 4);
  k.timings.detect = 4.25;
  s.publishTick(tickAt(1.0));
  s.publishTick(k);
  s.publishEnd({{"delivered", true}});
  auto c = client(s);
  const json st = body(c.Get("/api/state"));
  EXPECT_DOUBLE_EQ(st["t"].get<double>(), 1.5);
  EXPECT_EQ(st["state"], "push");
  EXPECT_DOUBLE_EQ(st["robot"]["y"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(st["target"]["x"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(st["timings"]["detect_ms"].get<double>(), 4.25);
  EXPECT_TRUE(st["timings"]["skill_ms"].is_null());
  EXPECT_TRUE(st["gamma"].is_null());
  EXPECT_TRUE(st["ended"].get<bool>());
  EXPECT_TRUE(st["summary"]["delivered"].get<bool>());
  EXPECT_EQ(st["history_next"], 2);
}

TEST(ConsoleServer, HistoryIsABoundedRingReadIncrementally) {
  auto o = cp::test::loopbackConsole();
  o.history_capacity = 10;
  ConsoleServer s(o);
  s.start();
  for (int i = 0; i < 25; ++i) s.publishTick(tickAt(0.1 * i));
  auto c = client(s);
  const json all = body(c.Get("/api/history"));
  EXPECT_EQ(all["first"], 15);
  EXPECT_EQ(all["next"], 25);
  ASSERT_EQ(all["columns"]["t"].size(), 10u);
  EXPECT_NEAR(all["columns"]["t"][0].get<double>(), 1.5, 1e-12);
  const json tail = body(c.Get("/api/history?since=22"));
  EXPECT_EQ(tail["first"], 22);
  EXPECT_EQ(tail["columns"]["robot_x"].size(), 3u);
  auto bad = c.Get("/api/history?since=abc");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(body(bad)["error"].get<std::string>().find("since"), std::string::npos);
}

TEST(ConsoleServer, SceneHasPathCorridorEdgesAndTheMapAsPng) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  cp::ui::SceneInfo scene;
  scene.map = cv::Mat(20, 40, CV_8UC1, cv::Scalar(255));
  scene.map_origin = cp::Vec2(-1, -2);
  scene.map_resolution = 0.1;
  scene.path = {cp::Vec2(0, 0), cp::Vec2(1, 0), cp::Vec2(2, 0)};
  scene.corridor_widths = {0.8};
  scene.goal = cp::Vec2(2, 0);
  s.setScene(scene);
  auto c = client(s);
  const json sc = body(c.Get("/api/scene"));
  EXPECT_EQ(sc["map"]["width"], 40);
  EXPECT_DOUBLE_EQ(sc["map"]["origin"][1].get<double>(), -2.0);
  ASSERT_EQ(sc["path"].size(), 3u);
  // A straight path along +x: left edge at +w/2, right edge at -w/2.
  EXPECT_NEAR(sc["corridor"]["left"][1][1].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(sc["corridor"]["right"][1][1].get<double>(), -0.4, 1e-12);
  EXPECT_DOUBLE_EQ(body(c.Get("/api/state"))["goal"]["x"].get<double>(), 2.0);
  auto png = c.Get("/api/map.png");
  ASSERT_TRUE(png);
  EXPECT_EQ(png->status, 200);
  ASSERT_GT(png->body.size(), 8u);
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
}

TEST(ConsoleServer, ServesItsPageFromTheBinary) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  auto c = client(s);
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("app.js"), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  for (const char* path : {"/app.js", "/map_view.js", "/plots.js", "/style.css",
                           "/vendor/uPlot.iife.min.js", "/vendor/uPlot.min.css"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
    EXPECT_GT(r->body.size(), 100u) << path;
  }
  // Module scripts are refused by browsers unless served as JavaScript.
  EXPECT_NE(c.Get("/app.js")->get_header_value("Content-Type").find("text/javascript"),
            std::string::npos);
  EXPECT_NE(c.Get("/style.css")->get_header_value("Content-Type").find("text/css"),
            std::string::npos);
  auto missing = c.Get("/nope.js");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

namespace {

// Reads /video.mjpg until told to stop, counting the JPEG parts it sees.
struct Viewer {
  std::atomic<int> parts{0};
  std::atomic<int> status{0};
  std::thread thread;

  void watch(int port, const std::atomic<bool>& done) {
    thread = std::thread([this, port, &done] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(10, 0);
      std::string window;
      auto r = c.Get(
          "/video.mjpg",
          [&](const httplib::Response& res) {
            status = res.status;
            return res.status == 200;
          },
          [&](const char* data, std::size_t n) {
            window.append(data, n);
            std::size_t pos;
            while ((pos = window.find("--cpconsoleframe")) != std::string::npos) {
              ++parts;
              window.erase(0, pos + 16);
            }
            if (window.size() > 64) window.erase(0, window.size() - 64);
            return !done.load();
          });
      if (r && status == 0) status = r->status;
    });
  }
};

}  // namespace

TEST(ConsoleServer, FiveVideoViewersAndTheApiAnswerTogether) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  std::atomic<bool> done{false}, quit_feed{false};
  std::thread feed([&] {
    cv::Mat frame(120, 160, CV_8UC3);
    for (int i = 0; !quit_feed && i < 3000; ++i) {
      frame.setTo(cv::Scalar(i % 255, 50, 100));
      s.publishFrame(frame);
      s.publishTick(tickAt(0.05 * i));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  std::vector<std::unique_ptr<Viewer>> viewers;
  for (int i = 0; i < 5; ++i) {
    viewers.push_back(std::make_unique<Viewer>());
    viewers.back()->watch(s.port(), done);
  }
  const auto all_have = [&](int n) {
    for (auto& v : viewers)
      if (v->parts < n) return false;
    return true;
  };
  // Generous bound: a loaded 2-core machine still delivers a frame in 20 s.
  for (int i = 0; i < 400 && !all_have(2); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(all_have(2)) << "not every viewer got frames";

  // With all five streams open, the API still answers, on fresh connections.
  const int before = viewers[0]->parts;
  for (int i = 0; i < 20; ++i) {
    auto c = client(s);
    auto r = c.Get("/api/state");
    ASSERT_TRUE(r) << "request " << i;
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(body(r)["state"], "push");
  }
  for (int i = 0; i < 400 && viewers[0]->parts <= before; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_GT(viewers[0]->parts, before) << "the streams stalled while the API was used";

  done = true;
  for (auto& v : viewers) v->thread.join();
  quit_feed = true;
  feed.join();
  for (auto& v : viewers) EXPECT_EQ(v->status, 200);
}

TEST(ConsoleServer, VideoViewersAreBoundedSoTheyCannotTakeEveryWorker) {
  auto o = cp::test::loopbackConsole();
  o.max_streams = 2;
  ConsoleServer s(o);
  s.start();
  s.publishFrame(cv::Mat(60, 80, CV_8UC3, cv::Scalar(1, 2, 3)));
  std::atomic<bool> done{false};
  Viewer a, b;
  a.watch(s.port(), done);
  b.watch(s.port(), done);
  for (int i = 0; i < 400 && (a.parts < 1 || b.parts < 1); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(a.parts, 1);
  ASSERT_GE(b.parts, 1);
  auto c = client(s);
  auto third = c.Get("/video.mjpg");
  ASSERT_TRUE(third);
  EXPECT_EQ(third->status, 503);
  done = true;
  // Nothing new is published: the viewers notice `done` when stop() ends their streams.
  s.stop();
  a.thread.join();
  b.thread.join();
}

TEST(ConsoleServer, StopEndsOpenVideoStreams) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  s.publishFrame(cv::Mat(60, 80, CV_8UC3, cv::Scalar(1, 2, 3)));
  std::atomic<bool> done{false};
  Viewer v;
  v.watch(s.port(), done);
  for (int i = 0; i < 400 && v.parts < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(v.parts, 1);
  s.stop();  // must return although the viewer never hangs up
  v.thread.join();
  SUCCEED();
}

TEST(ConsoleServer, StateCarriesTheMoversAndTheMonitorsVerdict) {
  ConsoleServer s(cp::test::loopbackConsole());
  s.start();
  TickInfo k = tickAt(2.0);
  k.movers.push_back({cp::Vec2(1.5, -0.5), cp::Vec2(0.0, 0.8), 0.22});
  k.monitor = "stop";
  k.monitor_scale = 0.0;
  k.zone = cp::ui::MonitorZone{cp::Vec2(0.0, 1.0), 0.42, 0.5, true};
  s.publishTick(k);
  auto c = client(s);
  const json st = body(c.Get("/api/state"));
  ASSERT_EQ(st["movers"].size(), 1u);
  EXPECT_DOUBLE_EQ(st["movers"][0]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(st["movers"][0]["vy"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(st["movers"][0]["radius"].get<double>(), 0.22);
  EXPECT_EQ(st["monitor"], "stop");
  EXPECT_DOUBLE_EQ(st["monitor_scale"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(st["zone"]["dy"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(st["zone"]["stop_m"].get<double>(), 0.42);
  EXPECT_DOUBLE_EQ(st["zone"]["slowdown_m"].get<double>(), 0.5);
  EXPECT_TRUE(st["zone"]["object"].get<bool>());
  s.publishTick(tickAt(2.1));  // no movers: an empty list, not the last one's
  const json later = body(c.Get("/api/state"));
  EXPECT_TRUE(later["movers"].empty());
  EXPECT_TRUE(later["zone"].is_null()) << "a tick without a zone draws none";
}
