// The integer timeline: bins from step lengths, synchronisation of nested bins, tick times.
#include <gtest/gtest.h>

#include <cmath>

#include "psph/timestep/timeline.hpp"

namespace psph {
namespace {

TEST(TimestepTimeline, BinIsTheLargestPowerOfTwoStepNotAboveDt) {
  const Timeline t(2.0, 3.0);  // one tick = 2^-50, exactly representable
  const double tick = std::ldexp(1.0, -Timeline::max_bin);
  EXPECT_EQ(t.bin_for(0.5), Timeline::max_bin - 1);
  EXPECT_EQ(t.bin_for(std::nextafter(0.5, 0.0)), Timeline::max_bin - 2);
  EXPECT_EQ(t.bin_for(0.75), Timeline::max_bin - 1);
  EXPECT_EQ(t.bin_for(1.0), Timeline::max_bin);
  EXPECT_EQ(t.bin_for(7.0), Timeline::max_bin);  // never longer than the segment
  EXPECT_EQ(t.bin_for(tick), 0);
  EXPECT_EQ(t.bin_for(3.0 * tick), 1);
  EXPECT_EQ(t.bin_for(0.5 * tick), -1);  // below the resolution: the caller stops the run
}

TEST(TimestepTimeline, SynchronisedBinsAreNested) {
  EXPECT_EQ(Timeline::synchronised_bin(0), Timeline::max_bin);
  EXPECT_EQ(Timeline::synchronised_bin(Timeline::ticks), Timeline::max_bin);
  EXPECT_EQ(Timeline::synchronised_bin(Timeline::step(7)), 7);
  EXPECT_EQ(Timeline::synchronised_bin(3 * Timeline::step(7)), 7);
  EXPECT_EQ(Timeline::synchronised_bin(1), 0);
  // Every bin b <= synchronised_bin(ti) has a step boundary at ti.
  for (const Tick ti : {Tick{12}, Timeline::step(30) * 5, Timeline::ticks - Timeline::step(3)})
    for (int b = 0; b <= Timeline::synchronised_bin(ti); ++b) EXPECT_EQ(ti % Timeline::step(b), 0);
}

TEST(TimestepTimeline, TicksMapOntoTheSegmentExactlyAtPowersOfTwo) {
  const Timeline t(2.0, 3.0);
  EXPECT_EQ(t.time(0), 2.0);
  EXPECT_EQ(t.time(Timeline::ticks), 3.0);  // the output time itself, not a rounded sum
  EXPECT_EQ(t.time(Timeline::ticks / 2), 2.5);
  EXPECT_EQ(t.duration(Timeline::ticks / 4, Timeline::ticks / 2), 0.25);
  const Timeline odd(0.1, 0.3);
  EXPECT_EQ(odd.time(Timeline::ticks), 0.3);
  // Roundoff of t0 + (t1 - t0) k / 2^50: a few ulp of t1.
  EXPECT_NEAR(odd.time(Timeline::ticks / 4), 0.15, 4e-17);
}

}  // namespace
}  // namespace psph
