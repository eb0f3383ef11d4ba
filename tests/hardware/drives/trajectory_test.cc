// trapezoid_step: speed and acceleration limits hold at every step, the
// target is reached and held without overshoot, infinite limits jump.
#include "kicker/hardware/drives/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace kicker {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Trajectory, RespectsSpeedAndAccelerationAndArrivesWithoutOvershoot) {
  const double vmax = 0.9, amax = 3.8, dt = 0.02;
  MotionState s{-0.178, 0};
  double max_v = 0, max_a = 0, max_pos = s.position;
  int steps = 0;
  for (; steps < 500 && !(s.position == 0.178 && s.velocity == 0); ++steps) {
    MotionState n = trapezoid_step(s, 0.178, vmax, amax, dt);
    max_v = std::max(max_v, std::abs(n.velocity));
    max_a = std::max(max_a, std::abs(n.velocity - s.velocity) / dt);
    max_pos = std::max(max_pos, n.position);
    s = n;
  }
  EXPECT_EQ(s.position, 0.178);
  EXPECT_EQ(s.velocity, 0.0);
  EXPECT_LE(max_v, vmax + 1e-12);
  EXPECT_LE(max_a, amax * 1.125 + 1e-9);  // the landing step may brake 1/8 harder
  EXPECT_LE(max_pos, 0.178 + 1e-12);
  // 0.356 m at 0.9 m/s with 3.8 m/s² ramps takes ~0.63 s: 32 cycles, plus the discrete tail
  EXPECT_GE(steps, 30);
  EXPECT_LE(steps, 40);
}

TEST(Trajectory, BrakesFromSpeedTowardsATargetBehind) {
  MotionState s{0, 1.0};
  double min_v = 1.0;
  for (int i = 0; i < 300; ++i) {
    MotionState n = trapezoid_step(s, 0.0, 1.0, 4.0, 0.01);
    EXPECT_LE(std::abs(n.velocity - s.velocity), 0.04 * 1.125 + 1e-9);
    min_v = std::min(min_v, n.velocity);
    s = n;
  }
  EXPECT_NEAR(s.position, 0.0, 1e-12);
  EXPECT_EQ(s.velocity, 0.0);
  EXPECT_LT(min_v, 0.0);  // it had to come back
}

TEST(Trajectory, HoldsAtTheTarget) {
  MotionState s{0.05, 0};
  for (int i = 0; i < 10; ++i) s = trapezoid_step(s, 0.05, 1, 4, 0.02);
  EXPECT_EQ(s.position, 0.05);
  EXPECT_EQ(s.velocity, 0.0);
}

TEST(Trajectory, InfiniteLimitsReachTheTargetInOneStep) {
  MotionState s = trapezoid_step({0, 0}, 1.25, kInf, kInf, 0.02);
  EXPECT_EQ(s.position, 1.25);
}

TEST(Trajectory, SpeedLimitAloneCapsTheStep) {
  MotionState s = trapezoid_step({0, 0}, 1.0, 2.0, kInf, 0.02);
  EXPECT_NEAR(s.position, 0.04, 1e-12);
}

TEST(Trajectory, ZeroAccelerationKeepsTheSpeed) {
  MotionState s = trapezoid_step({0, 0.5}, 1.0, 1.0, 0.0, 0.1);
  EXPECT_NEAR(s.position, 0.05, 1e-12);
  EXPECT_EQ(s.velocity, 0.5);
}

}  // namespace
}  // namespace kicker
