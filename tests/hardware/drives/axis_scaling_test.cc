// Encoder counts ↔ metres and radians, velocities, and force/torque limits
// ↔ max current in per mille of the rated current, per axis.
#include "kicker/hardware/drives/axis_scaling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drives_test_util.h"

namespace kicker {
namespace {

AxisConfig slide() {
  AxisConfig a = test::shipped_drives().axis(RodRole::Defender, AxisKind::Slide);
  return a;
}

TEST(AxisScaling, SlideCountsPerMetreFromTheBeltDrive) {
  AxisConfig a = slide();
  EXPECT_EQ(to_counts(a, 0.1), 24000);
  EXPECT_EQ(to_counts(a, -0.178), -42720);
  EXPECT_DOUBLE_EQ(from_counts(a, 24000), 0.1);
}

TEST(AxisScaling, TurnCountsPerRadian) {
  const AxisConfig& t = test::shipped_drives().axis(RodRole::Attacker, AxisKind::Turn);
  EXPECT_EQ(to_counts(t, 2 * M_PI), 40000);  // 5 motor turns of 8000 counts
  EXPECT_NEAR(from_counts(t, 40000), 2 * M_PI, 1e-6);
}

TEST(AxisScaling, DirectionAndOffsetCalibrateTheEncoder) {
  AxisConfig a = slide();
  a.direction = -1;
  a.offset_counts = 1000;
  EXPECT_EQ(to_counts(a, 0.0), 1000);
  EXPECT_EQ(to_counts(a, 0.1), 1000 - 24000);
  EXPECT_NEAR(from_counts(a, to_counts(a, 0.0734)), 0.0734, 1.0 / 240000);
  EXPECT_DOUBLE_EQ(velocity_from_counts(a, 240000), -1.0);
}

TEST(AxisScaling, PositionsSaturateAtTheInt32Range) {
  AxisConfig a = slide();
  EXPECT_EQ(to_counts(a, 1e9), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(to_counts(a, -1e9), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(to_counts(a, std::nan("")), 0);
}

TEST(AxisScaling, SpeedAndAccelerationInCounts) {
  AxisConfig a = slide();
  EXPECT_EQ(speed_to_counts(a, 0.9), 216000u);
  EXPECT_EQ(speed_to_counts(a, -0.9), 216000u);
  EXPECT_EQ(accel_to_counts(a, 3.8), 912000u);
}

TEST(AxisScaling, ForceLimitBecomesPerMilleOfRatedCurrent) {
  AxisConfig a = slide();  // 18.85 N/A, 3 A rated, 40 N hardware limit
  EXPECT_EQ(current_limit_permille(a, 18.85 * 1.5), 500);  // 1.5 A of 3 A
  EXPECT_EQ(current_limit_permille(a, 0.0), 0);
  EXPECT_EQ(current_limit_permille(a, -5.0), 0);
  const auto max = current_limit_permille(a, a.max_force);
  EXPECT_EQ(max, static_cast<std::uint16_t>(std::lround(40.0 / 18.85 / 3.0 * 1000)));
  EXPECT_EQ(current_limit_permille(a, 1e6), max);                                       // clipped to the table's limit
  EXPECT_EQ(current_limit_permille(a, std::numeric_limits<double>::infinity()), max);  // "as strong as it can"
}

TEST(AxisScaling, TurnTorqueLimitOfAPass) {
  const AxisConfig& t = test::shipped_drives().axis(RodRole::Defender, AxisKind::Turn);  // 1 N m/A, 4 A
  EXPECT_EQ(current_limit_permille(t, 0.1), 25);  // 0.1 A of 4 A
  EXPECT_EQ(rated_current_ma(t), 4000u);
}

TEST(AxisScaling, ActualCurrentBecomesForce) {
  AxisConfig a = slide();
  EXPECT_NEAR(force_from_permille(a, 500), 1.5 * 18.85, 1e-9);
  EXPECT_NEAR(force_from_permille(a, -250), -0.75 * 18.85, 1e-9);
}

}  // namespace
}  // namespace kicker
