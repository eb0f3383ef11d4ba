// HardwareBody: the real table as a Body. read() gives the drives' encoder
// feedback (extrapolated to now) and the ball of a new camera frame only;
// write() sends the setpoints that move the drives.
#include "kicker/hardware/runner/hardware_body.h"

#include <gtest/gtest.h>

#include "kicker/hardware/drives/rod_axes.h"
#include "runner_rig.h"

namespace kicker {
namespace {

using test::RunnerRig;

TEST(HardwareBody, ReadsTheBallOnlyFromANewFrameWithItsExposureTime) {
  RunnerRig rig;
  HardwareBody body(*rig.master, rig.camera, rig.clock, 0.015);
  Observation o = body.read();
  ASSERT_TRUE(o.ball);
  EXPECT_DOUBLE_EQ(o.ball->x, rig.camera.ball.x);
  EXPECT_DOUBLE_EQ(o.ball_time, rig.clock.now() - 0.015);
  EXPECT_DOUBLE_EQ(o.time, rig.clock.now());
  rig.camera.frames_on = false;
  EXPECT_FALSE(body.read().ball);
}

TEST(HardwareBody, WrittenCommandsMoveTheRodsAndReadReportsWhereTheyAre) {
  RunnerRig rig;
  rig.runner.reset();
  HardwareBody body(*rig.master, rig.camera, rig.clock, 0, rig.config.encoder_max_age);
  rig.master->set_enabled(true);
  rig.master->start();
  RodCommands c{};
  for (int k = 0; k < 200 && !all_axes_ok(*rig.master); ++k) {
    body.read();
    body.write(c);
    rig.between();
  }
  ASSERT_TRUE(all_axes_ok(*rig.master));
  c[static_cast<int>(RodRole::Midfield)].slide = 0.05;
  c[static_cast<int>(RodRole::Attacker)].angle = 1.0;
  Observation o;
  for (int k = 0; k < 50; ++k) {
    o = body.read();
    body.write(c);
    rig.between();
  }
  EXPECT_NEAR(o.rods[static_cast<int>(RodRole::Midfield)].slide, 0.05, 1e-3);
  EXPECT_NEAR(o.rods[static_cast<int>(RodRole::Attacker)].angle, 1.0, 1e-2);
  EXPECT_NEAR(o.rods[static_cast<int>(RodRole::Goalkeeper)].slide, 0.0, 1e-3);
}

}  // namespace
}  // namespace kicker
