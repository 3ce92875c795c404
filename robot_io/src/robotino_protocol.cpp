#include "robot_io/robotino_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/angles.hpp"

namespace cp::robot_io {

using nlohmann::json;

namespace {

double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

std::optional<json> parseJson(std::string_view body, std::string& error) {
  json j = json::parse(body.begin(), body.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    const std::size_t shown = body.size() < 60 ? body.size() : 60;
    error = "malformed JSON: '" + std::string(body.substr(0, shown)) + "'";
    return std::nullopt;
  }
  return j;
}

std::optional<double> finiteNumber(const json& j) {
  if (!j.is_number()) return std::nullopt;
  const double v = j.get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::string formatOmnidrive(const cp::Twist2& t) {
  char buf[96];
  // %.6g keeps micrometre resolution and never prints "nan" (zeroed above).
  std::snprintf(buf, sizeof buf, "[%.6g,%.6g,%.6g]", finiteOrZero(t.vx), finiteOrZero(t.vy),
                finiteOrZero(t.wz));
  return buf;
}

std::optional<Odometry> parseOdometry(std::string_view body, std::string& error) {
  auto j = parseJson(body, error);
  if (!j) return std::nullopt;
  if (!j->is_array() || j->size() != 7) {
    error = "odometry: expected an array of 7 numbers, got " + j->dump().substr(0, 60);
    return std::nullopt;
  }
  double v[7];
  for (std::size_t i = 0; i < 7; ++i) {
    auto n = finiteNumber((*j)[i]);
    if (!n) {
      error = "odometry: element " + std::to_string(i) + " is not a finite number";
      return std::nullopt;
    }
    v[i] = *n;
  }
  Odometry o;
  o.x = v[0];
  o.y = v[1];
  o.phi = v[2];
  o.vx = v[3];
  o.vy = v[4];
  o.omega = v[5];
  o.seq = static_cast<long>(std::llround(v[6]));
  return o;
}

std::optional<bool> parseBumper(std::string_view body, std::string& error) {
  auto j = parseJson(body, error);
  if (!j) return std::nullopt;
  if (!j->is_object() || !j->contains("value") || !(*j)["value"].is_boolean()) {
    error = "bumper: expected {\"value\": bool}, got " + j->dump().substr(0, 60);
    return std::nullopt;
  }
  return (*j)["value"].get<bool>();
}

std::optional<std::vector<double>> parseDistances(std::string_view body, std::string& error) {
  auto j = parseJson(body, error);
  if (!j) return std::nullopt;
  if (!j->is_array()) {
    error = "distances: expected an array of numbers";
    return std::nullopt;
  }
  std::vector<double> out;
  out.reserve(j->size());
  for (const auto& e : *j) {
    auto n = finiteNumber(e);
    if (!n) {
      error = "distances: element " + std::to_string(out.size()) + " is not a finite number";
      return std::nullopt;
    }
    out.push_back(*n);
  }
  return out;
}

std::vector<cp::RangeReading> rangeReadingsOf(const std::vector<double>& metres, double max_range) {
  std::vector<cp::RangeReading> out;
  out.reserve(metres.size());
  const double step = metres.empty() ? 0.0 : 2.0 * kPi / static_cast<double>(metres.size());
  for (std::size_t i = 0; i < metres.size(); ++i) {
    cp::RangeReading r;
    r.bearing = wrapAngle(static_cast<double>(i) * step);
    r.max_range = max_range;
    r.distance = std::clamp(metres[i], 0.0, max_range);
    out.push_back(r);
  }
  return out;
}

std::optional<PowerState> parsePower(std::string_view body, std::string& error) {
  auto j = parseJson(body, error);
  if (!j) return std::nullopt;
  if (!j->is_object()) {
    error = "powermanagement: expected an object";
    return std::nullopt;
  }
  PowerState p;
  if (j->contains("voltage")) p.voltage = finiteNumber((*j)["voltage"]).value_or(0.0);
  if (j->contains("current")) p.current = finiteNumber((*j)["current"]).value_or(0.0);
  if (j->contains("batteryLow") && (*j)["batteryLow"].is_boolean())
    p.battery_low = (*j)["batteryLow"].get<bool>();
  return p;
}

}  // namespace cp::robot_io
