// The drive's trapezoidal profile keeps the speed and acceleration limits.
#include <gtest/gtest.h>

#include <cmath>

#include "kicker/env/sim/motor_model.h"

namespace kicker {
namespace {

TEST(TrapezoidProfile, ReachesTheTargetWithinSpeedAndAccelerationLimits) {
  TrapezoidProfile p;
  const double vmax = 0.8, amax = 4.0, dt = 0.002;
  double prev_v = 0;
  bool cruised = false;
  for (int i = 0; i < 1000; ++i) {
    p.step(0.3, vmax, amax, dt);
    EXPECT_LE(std::abs(p.velocity), vmax + 1e-12);
    EXPECT_LE(std::abs(p.velocity - prev_v), amax * dt + 1e-12);
    cruised |= std::abs(p.velocity - vmax) < 1e-9;
    prev_v = p.velocity;
  }
  EXPECT_TRUE(cruised) << "a long move reaches the speed limit";
  EXPECT_DOUBLE_EQ(p.position, 0.3);
  EXPECT_DOUBLE_EQ(p.velocity, 0.0);
}

TEST(TrapezoidProfile, TakesAboutTheTimeOfTheIdealTrapezoid) {
  TrapezoidProfile p;
  const double vmax = 1.0, amax = 4.0, dt = 0.001, d = 0.5;
  int steps = 0;
  while ((p.position != d || p.velocity != 0) && steps < 10000) {
    p.step(d, vmax, amax, dt);
    ++steps;
  }
  double ideal = d / vmax + vmax / amax;  // accelerate, cruise, brake
  EXPECT_NEAR(steps * dt, ideal, 0.02);
}

TEST(TrapezoidProfile, NeverOvershootsWhenTheTargetReverses) {
  TrapezoidProfile p;
  for (int i = 0; i < 100; ++i) p.step(1.0, 2.0, 10.0, 0.002);
  double peak = p.position;
  for (int i = 0; i < 2000; ++i) {
    p.step(0.0, 2.0, 10.0, 0.002);
    peak = std::max(peak, p.position);
  }
  EXPECT_DOUBLE_EQ(p.position, 0.0);
  EXPECT_LT(peak, 1.0) << "braking starts before the old target";
}

TEST(ServoControl, ClipsTheServoForceToTheLimit) {
  TrapezoidProfile ref{1.0, 0.0};
  const double kp = 100, kv = 5, q = 0, qd = 0.2, limit = 3;
  double ctrl = servo_control(ref, kp, kv, q, qd, limit, 1e9);
  double force = kp * (ctrl - q) - kv * qd;
  EXPECT_NEAR(force, limit, 1e-12);
  TrapezoidProfile near{0.01, 0.0};
  ctrl = servo_control(near, kp, kv, q, 0.0, limit, 1e9);
  EXPECT_NEAR(kp * (ctrl - q), kp * 0.01, 1e-12) << "unclipped below the limit";
}

TEST(ServoControl, AtTheMotorsTopSpeedTheServoOnlyBrakes) {
  TrapezoidProfile far{10.0, 0.0};  // a reference far ahead
  const double kp = 100, kv = 5, q = 0, limit = 3, top = 2;
  auto force = [&](const TrapezoidProfile& r, double qd) {
    return kp * (servo_control(r, kp, kv, q, qd, limit, top) - q) - kv * qd;
  };
  EXPECT_NEAR(force(far, 1.9), limit, 1e-12) << "below top speed: full force";
  EXPECT_NEAR(force(far, 2.0), 0.0, 1e-12) << "at top speed: no more push";
  EXPECT_NEAR(force({-10.0, 0.0}, 2.5), -limit, 1e-12) << "braking stays allowed";
  EXPECT_NEAR(force({-10.0, 0.0}, -2.0), 0.0, 1e-12) << "the same backwards";
}

}  // namespace
}  // namespace kicker
