#include "pipeline/odometry_watch.hpp"

#include <cmath>
#include <memory>

namespace cp::pipeline {

namespace {
/// Odometry samples and frames print their stamps with %.6f: half a
/// microsecond keeps a sample of a tick's own stamp in that tick (as
/// ReplayStateSource).
constexpr double kSameStamp = 5e-7;
}  // namespace

OdometryWatch::OdometryWatch(const robot_io::PlausibilityParams& params, Feed feed)
    : check_(params), feed_(std::move(feed)) {}

void OdometryWatch::onTick(const TickRecord& tick) {
  const double now = tick.state.t;
  for (const robot_io::Odometry& o : feed_(now)) check_.addSample(o);
  check_.tick(tick.sent, now);
}

OdometryWatch::Feed driverOdometryFeed(robot_io::Driver& driver) {
  auto last = std::make_shared<double>(-1e300);
  return [&driver, last](double) {
    std::vector<robot_io::Odometry> out;
    if (const auto o = driver.odometry(); o && o->stamp > *last) {
      *last = o->stamp;
      out.push_back(*o);
    }
    return out;
  };
}

OdometryWatch::Feed recordedOdometryFeed(std::vector<std::pair<double, std::array<double, 7>>> samples) {
  auto rows = std::make_shared<std::vector<std::pair<double, std::array<double, 7>>>>(std::move(samples));
  auto next = std::make_shared<std::size_t>(0);
  return [rows, next](double now) {
    std::vector<robot_io::Odometry> out;
    for (; *next < rows->size() && (*rows)[*next].first <= now + kSameStamp; ++*next) {
      const auto& [t, v] = (*rows)[*next];
      robot_io::Odometry o;
      o.stamp = t;
      o.x = v[0], o.y = v[1], o.phi = v[2], o.vx = v[3], o.vy = v[4], o.omega = v[5];
      o.seq = std::abs(v[6]) < 9e18 ? static_cast<long>(std::llround(v[6])) : -1;  // loadOdometryCsv refuses such
      out.push_back(o);
    }
    return out;
  };
}

}  // namespace cp::pipeline
