// The Robotino wire format and the URL rules, without a network.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "robot_io/robotino_protocol.hpp"
#include "robot_io/robotino_url.hpp"

using namespace cp::robot_io;

TEST(RobotinoUrl, ParsesHostPortAndPrefix) {
  // Parsing only, nothing is sent: every address here is loopback or a name.
  auto u = parseRobotinoUrl("http://127.0.0.1");
  EXPECT_EQ(u.host, "127.0.0.1");
  EXPECT_EQ(u.port, 80);
  EXPECT_EQ(u.base_path, "");
  u = parseRobotinoUrl("http://127.0.0.1:8080/");
  EXPECT_EQ(u.port, 8080);
  EXPECT_EQ(u.base_path, "");
  u = parseRobotinoUrl("http://robotino-1.local:81/api/");
  EXPECT_EQ(u.host, "robotino-1.local");
  EXPECT_EQ(u.base_path, "/api");
  EXPECT_EQ(u.str(), "http://robotino-1.local:81/api");
}

TEST(RobotinoUrl, RejectsEverythingElseNamingTheValue) {
  for (const char* bad : {"", "127.0.0.1", "https://127.0.0.1", "ftp://x", "http://",
                          "http://:80", "http://host:0", "http://host:65536", "http://host:8o",
                          "http://user@host", "http://host/?x=1", "http://host/#f",
                          "http://ho st", "http://host:80:81", "http://[::1]:80"}) {
    try {
      parseRobotinoUrl(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const cp::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(RobotinoProtocol, OmnidriveBodyIsAJsonArrayOfThree) {
  const std::string body = formatOmnidrive({0.1, -0.25, 1.5});
  const auto j = nlohmann::json::parse(body);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 3u);
  EXPECT_DOUBLE_EQ(j[0].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j[1].get<double>(), -0.25);
  EXPECT_DOUBLE_EQ(j[2].get<double>(), 1.5);
}

TEST(RobotinoProtocol, NonFiniteCommandsAreSentAsZero) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto j = nlohmann::json::parse(
      formatOmnidrive({nan, std::numeric_limits<double>::infinity(), 0.3}));
  EXPECT_EQ(j[0].get<double>(), 0.0);
  EXPECT_EQ(j[1].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j[2].get<double>(), 0.3);
}

TEST(RobotinoProtocol, ParsesOdometry) {
  std::string err;
  auto o = parseOdometry("[1.5, -2, 0.25, 0.1, 0.2, -0.3, 42]", err);
  ASSERT_TRUE(o) << err;
  EXPECT_DOUBLE_EQ(o->x, 1.5);
  EXPECT_DOUBLE_EQ(o->y, -2.0);
  EXPECT_DOUBLE_EQ(o->phi, 0.25);
  EXPECT_DOUBLE_EQ(o->vx, 0.1);
  EXPECT_DOUBLE_EQ(o->vy, 0.2);
  EXPECT_DOUBLE_EQ(o->omega, -0.3);
  EXPECT_EQ(o->seq, 42);
}

TEST(RobotinoProtocol, RejectsMalformedOdometry) {
  for (const char* bad : {"", "[1,2,3", "[1,2,3,4,5,6]", "[1,2,3,4,5,6,7,8]", "{\"x\":1}",
                          "[1,2,\"a\",4,5,6,7]", "[1,2,null,4,5,6,7]"}) {
    std::string err;
    EXPECT_FALSE(parseOdometry(bad, err)) << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
}

TEST(RobotinoProtocol, ParsesBumperDistancesPower) {
  std::string err;
  EXPECT_EQ(parseBumper("{\"value\": true}", err), std::optional<bool>(true));
  EXPECT_EQ(parseBumper("{\"value\": false}", err), std::optional<bool>(false));
  EXPECT_FALSE(parseBumper("{\"value\": 1}", err));
  EXPECT_FALSE(parseBumper("[true]", err));
  auto d = parseDistances("[0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9]", err);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->size(), 9u);
  EXPECT_DOUBLE_EQ((*d)[8], 0.9);
  EXPECT_FALSE(parseDistances("[0.1, \"x\"]", err));
  // As readings: sensor i at i x 40 deg, clamped to the range.
  const auto r = rangeReadingsOf({0.1, 0.5, -0.01, 0.2, 0.3, 0.3, 0.3, 0.3, 0.05}, 0.3);
  ASSERT_EQ(r.size(), 9u);
  EXPECT_DOUBLE_EQ(r[0].bearing, 0.0);
  EXPECT_NEAR(r[1].bearing, 40.0 * cp::kPi / 180.0, 1e-12);
  EXPECT_NEAR(r[5].bearing, -160.0 * cp::kPi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(r[0].distance, 0.1);
  EXPECT_DOUBLE_EQ(r[1].distance, 0.3);
  EXPECT_DOUBLE_EQ(r[2].distance, 0.0);
  EXPECT_DOUBLE_EQ(r[8].max_range, 0.3);
  auto p = parsePower("{\"voltage\": 23.5, \"current\": 1.2, \"batteryLow\": true}", err);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->voltage, 23.5);
  EXPECT_TRUE(p->battery_low);
}
