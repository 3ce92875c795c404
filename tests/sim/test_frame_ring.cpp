// sim::FrameRing, the per-camera ring of sim-server's world backend, on
// explicit simulated times: a frame exposed at t is not servable before
// t + latency and is from then on, until a newer one has arrived.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/errors.hpp"
#include "sim/frame_ring.hpp"

using cp::sim::FrameRing;
using cp::sim::StampedJpeg;

namespace {

/// A distinguishable "JPEG": one byte, the frame's number.
std::vector<unsigned char> frame(unsigned char n) { return {n}; }

int served(const FrameRing& ring, double now) {
  const StampedJpeg* f = ring.servable(now);
  return f ? f->jpeg.at(0) : -1;
}

}  // namespace

TEST(FrameRing, AFrameIsServedFromItsExposurePlusLatencyOnNeverBefore) {
  FrameRing ring(0.15);
  ring.push(1.0, frame(1));
  EXPECT_EQ(served(ring, 1.0), -1);
  EXPECT_EQ(served(ring, 1.1499), -1);
  EXPECT_EQ(served(ring, 1.15), 1);  // at exposure + latency exactly
  EXPECT_DOUBLE_EQ(ring.arrival(*ring.newest()), 1.15);
  // Frames at 10 Hz: each arrives 0.15 s after its exposure; until then the
  // previous one is what a viewer gets.
  ring.push(1.1, frame(2));
  ring.push(1.2, frame(3));
  EXPECT_EQ(served(ring, 1.2), 1);
  EXPECT_EQ(served(ring, 1.2499), 1);
  EXPECT_EQ(served(ring, 1.25), 2);
  EXPECT_EQ(served(ring, 1.3499), 2);
  EXPECT_EQ(served(ring, 1.35), 3);
  EXPECT_EQ(served(ring, 9.0), 3);  // the newest stays, however late
}

TEST(FrameRing, ArrivalsOnASummedClockAreNotMissedByARoundingError) {
  // 0.1 + 0.05 is 0.15000000000000002 in doubles; a world clock of 30 steps
  // of 5 ms is 0.15 give or take the same.
  FrameRing ring(0.05);
  ring.push(0.1, frame(1));
  double clock = 0.0;
  for (int i = 0; i < 30; ++i) clock += 0.005;
  EXPECT_EQ(served(ring, clock), 1) << "clock " << clock;
}

TEST(FrameRing, KeepsOnlyTheNewestArrivedFrameAndThoseStillOnTheirWay) {
  FrameRing ring(0.25);
  for (int i = 0; i < 100; ++i) ring.push(0.1 * i, frame(static_cast<unsigned char>(i)));
  // At the last exposure (9.9) frames up to 9.65 have arrived: 9.6 is the
  // newest of them; 9.7, 9.8, 9.9 are on their way.
  std::printf("[measured] ring of 10 Hz frames with 0.25 s latency: %zu kept\n", ring.size());
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring.oldest()->jpeg.at(0), 96);
  EXPECT_EQ(served(ring, 9.9), 96);
}

TEST(FrameRing, ZeroLatencyServesTheFrameJustPushed) {
  FrameRing ring;
  ring.push(2.0, frame(7));
  EXPECT_EQ(served(ring, 2.0), 7);
  ring.push(2.1, frame(8));
  EXPECT_EQ(served(ring, 2.1), 8);
  EXPECT_EQ(ring.size(), 1u);
}

TEST(FrameRing, IsBoundedByItsCapacity) {
  FrameRing ring(1.0, 3);
  for (int i = 0; i < 10; ++i) ring.push(0.01 * i, frame(static_cast<unsigned char>(i)));
  EXPECT_EQ(ring.size(), 3u);
  EXPECT_EQ(ring.oldest()->jpeg.at(0), 7);
}

TEST(FrameRing, RefusesANegativeLatencyOrNoCapacity) {
  EXPECT_THROW(FrameRing(-0.01), cp::InputError);
  EXPECT_THROW(FrameRing(0.1, 0), cp::InputError);
}

namespace {

/// A stream polling the ring as sim-server's does: a tick every `period`
/// (or at once when the last answer came later), each tick exposing a frame
/// and being answered with FrameRing::pick's frame when it is served.
/// Returns each answer's delay (served time - exposure), -1 for a frame
/// already sent (a repeat); `served` gets the times they were served.
std::vector<double> streamDelays(double latency, double period, int ticks, std::vector<double>& served) {
  FrameRing ring(latency);
  std::vector<double> delays;
  double tick = 0.0, last_sent = -1.0;
  for (int k = 0; k < ticks; ++k) {
    ring.push(tick, frame(static_cast<unsigned char>(k)));
    const FrameRing::Pick p = ring.pick(tick, period);
    EXPECT_NE(p.frame, nullptr);
    if (!p.frame) break;
    EXPECT_GE(p.at, tick);
    const StampedJpeg* sent = ring.servable(p.at);  // the newest arrived when it is served
    EXPECT_NE(sent, nullptr);
    if (!sent) break;
    EXPECT_LE(ring.arrival(*sent), p.at + 1e-9) << "served before its exposure + latency";
    delays.push_back(sent->exposure > last_sent ? p.at - sent->exposure : -1.0);
    served.push_back(p.at);
    last_sent = std::max(last_sent, sent->exposure);
    tick = std::max(tick + period, p.at);
  }
  return delays;
}

}  // namespace

TEST(FrameRing, AStreamAtTheFrameRateGetsEveryFrameExactlyItsLatencyLate) {
  // Below a frame period (the embedded scenes: 0.05 s, 0.08 s at 10 Hz) and
  // above it (0.25 s: three frames on their way at once).
  for (const double latency : {0.0, 0.05, 0.08, 0.25}) {
    std::vector<double> at;
    const std::vector<double> d = streamDelays(latency, 0.1, 40, at);
    int exact = 0, repeats = 0, on_time = 0;
    for (std::size_t k = 5; k < d.size(); ++k) {  // after the first frames' warm-up
      if (d[k] < 0) ++repeats;
      else if (std::abs(d[k] - latency) < 1e-9) ++exact;
      if (std::abs(at[k] - at[k - 1] - 0.1) < 1e-9) ++on_time;  // the stream keeps its 10 Hz
    }
    std::printf("[measured] latency %.2f s, 10 Hz stream: %d of %zu frames after warm-up exactly that late, %d "
                "repeats, %d a period after the previous one\n", latency, exact, d.size() - 5, repeats, on_time);
    EXPECT_EQ(exact, static_cast<int>(d.size()) - 5);
    EXPECT_EQ(repeats, 0);
    EXPECT_EQ(on_time, static_cast<int>(d.size()) - 5);
  }
}

TEST(FrameRing, PicksTheFrameArrivingWithinTheHorizonElseTheNewestArrivedElseTheFirstOnItsWay) {
  FrameRing ring(0.3);
  EXPECT_EQ(ring.pick(0.0, 0.1).frame, nullptr);
  ring.push(1.0, frame(1));
  FrameRing::Pick p = ring.pick(1.0, 0.1);  // the first frame of a camera: wait for it
  ASSERT_NE(p.frame, nullptr);
  EXPECT_EQ(p.frame->jpeg.at(0), 1);
  EXPECT_DOUBLE_EQ(p.at, 1.3);
  ring.push(1.1, frame(2));
  p = ring.pick(1.15, 0.1);  // frame 1 has not arrived, and arrives at 1.3 > 1.25
  EXPECT_EQ(p.frame->jpeg.at(0), 1);
  EXPECT_DOUBLE_EQ(p.at, 1.3);
  p = ring.pick(1.25, 0.1);  // frame 1 arrives within the horizon
  EXPECT_EQ(p.frame->jpeg.at(0), 1);
  EXPECT_DOUBLE_EQ(p.at, 1.3);
  p = ring.pick(1.32, 0.05);  // frame 2 arrives at 1.4, beyond: the newest arrived, at once
  EXPECT_EQ(p.frame->jpeg.at(0), 1);
  EXPECT_DOUBLE_EQ(p.at, 1.32);
}
