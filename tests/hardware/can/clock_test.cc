// Clocks: ManualClock moves only when told to; SteadyClock moves by itself.
#include "kicker/hardware/can/clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace kicker {
namespace {

TEST(ManualClock, StandsStillUntilAdvanced) {
  ManualClock c(1.5);
  EXPECT_DOUBLE_EQ(c.now(), 1.5);
  EXPECT_DOUBLE_EQ(c.now(), 1.5);
  c.advance(0.02);
  EXPECT_DOUBLE_EQ(c.now(), 1.52);
  c.set(7);
  EXPECT_DOUBLE_EQ(c.now(), 7);
  EXPECT_FALSE(c.real_time());
}

TEST(SteadyClock, StartsNearZeroAndAdvancesByItself) {
  SteadyClock c;
  const double t0 = c.now();
  EXPECT_GE(t0, 0.0);
  EXPECT_LT(t0, 1.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_GE(c.now() - t0, 0.004);
  EXPECT_TRUE(c.real_time());
}

}  // namespace
}  // namespace kicker
