// Rod commands → axis setpoints and axis feedback → rod states: the bridge
// between the atomic actions and the drive master.
#include "kicker/hardware/drives/rod_axes.h"

#include <gtest/gtest.h>

#include "drives_test_util.h"

namespace kicker {
namespace {

TEST(RodAxes, CommandsSplitIntoSlideAndTurnSetpoints) {
  RodCommands cmds{};
  RodCommand& d = cmds[static_cast<std::size_t>(RodRole::Defender)];
  d.slide = 0.1;
  d.angle = -0.5;
  d.slide_speed = 0.6;
  d.slide_accel = 3.0;
  d.angle_speed = 40;
  d.angle_accel = 900;
  d.force_limit = 20;
  d.torque_limit = 0.1;
  AxisSetpoints sp = axis_setpoints(cmds);
  const AxisSetpoint& s = sp[static_cast<std::size_t>(axis_index(RodRole::Defender, AxisKind::Slide))];
  const AxisSetpoint& t = sp[static_cast<std::size_t>(axis_index(RodRole::Defender, AxisKind::Turn))];
  EXPECT_DOUBLE_EQ(s.position, 0.1);
  EXPECT_DOUBLE_EQ(s.speed_limit, 0.6);
  EXPECT_DOUBLE_EQ(s.accel_limit, 3.0);
  EXPECT_DOUBLE_EQ(s.force_limit, 20);
  EXPECT_DOUBLE_EQ(t.position, -0.5);
  EXPECT_DOUBLE_EQ(t.speed_limit, 40);
  EXPECT_DOUBLE_EQ(t.accel_limit, 900);
  EXPECT_DOUBLE_EQ(t.force_limit, 0.1);
  // untouched rods keep RodCommand's "as fast and strong as the drive can"
  EXPECT_TRUE(std::isinf(sp[0].force_limit));
}

TEST(RodAxes, CommandsMoveTheRodsAndTheirStatesComeBack) {
  test::Rig r;
  r.boot_and_enable();
  EXPECT_TRUE(all_axes_ok(*r.master));
  RodCommands cmds{};
  cmds[static_cast<std::size_t>(RodRole::Attacker)].slide = -0.04;
  cmds[static_cast<std::size_t>(RodRole::Attacker)].angle = 1.2;
  r.setpoints = axis_setpoints(cmds);
  r.run_cycles(25);
  RodStates states = rod_states(*r.master);
  EXPECT_NEAR(states[static_cast<std::size_t>(RodRole::Attacker)].slide, -0.04, 1e-5);
  EXPECT_NEAR(states[static_cast<std::size_t>(RodRole::Attacker)].angle, 1.2, 1e-3);
  EXPECT_NEAR(states[static_cast<std::size_t>(RodRole::Goalkeeper)].slide, 0.0, 1e-5);
}

}  // namespace
}  // namespace kicker
