// sim::FrameRing, the per-camera ring of sim-server's world backend, on
// explicit simulated times: a frame exposed at t is not servable before
// t + latency and is from then on, until a newer one has arrived.
#include <gtest/gtest.h>

#include <cstdio>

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
