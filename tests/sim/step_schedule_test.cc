// StepSchedule: coarse steps where nothing can touch the ball, fine steps
// where a figure or a wall can, and the same kick either way.
#include "kicker/env/sim/step_schedule.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/geometry.h"
#include "sim_fixture.h"

namespace kicker {
namespace {

using test::quiet_sim_config;

using Axes = std::array<AxisKinematics, 2 * kRodsPerTeam>;

// every rod at rest, vertical, centred, with the drives' full limits
Axes resting(const TableConfig& t) {
  Axes a{};
  for (int k = 0; k < 2 * kRodsPerTeam; ++k) {
    a[k].force_limit = t.rods[k % kRodsPerTeam].slide_force_max;
    a[k].torque_limit = t.rods[k % kRodsPerTeam].torque_max;
  }
  return a;
}

TEST(StepSchedule, ABallRollingBetweenTheRodsTakesOneCoarseStep) {
  const TableConfig t = quiet_sim_config().table;
  StepSchedule s(t);
  // halfway between the robot's midfield (−0.075) and the opponent's (+0.075)
  EXPECT_EQ(s.steps({0.0, 0.05, t.ball.radius}, {0.5, 0.0, 0.0}, resting(t)), 1);
}

TEST(StepSchedule, AFigureSwingingAtFullSpeedNearTheBallIsSteppedFinely) {
  const TableConfig t = quiet_sim_config().table;
  StepSchedule s(t);
  Axes a = resting(t);
  const int mid = static_cast<int>(RodRole::Midfield);
  a[mid].angle = -0.1;
  a[mid].angle_velocity = 100;  // toe at ~7 m/s
  const double x = rod_x(t, Team::Robot, RodRole::Midfield), y = figure_y(t, RodRole::Midfield, 2, 0.0);
  const int n = s.steps({x + 0.03, y, t.ball.radius}, {0, 0, 0}, a);
  EXPECT_GE(n, 4) << "a 7 m/s toe needs at most 0.5 ms steps";
  EXPECT_LE(t.physics.timestep / n, t.physics.max_approach / 7.0 + 1e-12);
}

TEST(StepSchedule, APinnedBallUnderAStillFigureNeedsNoFineSteps) {
  const TableConfig t = quiet_sim_config().table;
  StepSchedule s(t);
  Axes a = resting(t);
  const int def = static_cast<int>(RodRole::Defender);
  a[def].angle = 0.84;
  a[def].torque_limit = 0.3;  // the press
  const double x = rod_x(t, Team::Robot, RodRole::Defender), y = figure_y(t, RodRole::Defender, 1, 0.0);
  EXPECT_LE(s.steps({x + 0.047, y, t.ball.radius}, {0, 0, 0}, a), 2);
}

TEST(StepSchedule, AFastBallNearAWallIsSteppedFinely) {
  const TableConfig t = quiet_sim_config().table;
  StepSchedule s(t);
  const double y = t.field.width / 2 - t.ball.radius - 0.005;
  EXPECT_GE(s.steps({0.0, y, t.ball.radius}, {0.0, 6.0, 0.0}, resting(t)), 4);
}

TEST(StepSchedule, CoarseAndFineSchedulesIgnoreTheState) {
  TableConfig t = quiet_sim_config().table;
  t.physics.schedule = TableConfig::Schedule::Coarse;
  const double x = rod_x(t, Team::Robot, RodRole::Midfield);
  Axes a = resting(t);
  a[2].angle_velocity = 100;
  EXPECT_EQ(StepSchedule(t).steps({x, 0.0, t.ball.radius}, {3, 0, 0}, a), 1);
  t.physics.schedule = TableConfig::Schedule::Fine;
  StepSchedule fine(t);
  EXPECT_EQ(fine.steps({0.0, 0.05, t.ball.radius}, {0, 0, 0}, resting(t)),
            static_cast<int>(std::lround(t.physics.timestep / t.physics.min_timestep)));
}

// the same full-speed kick on the adaptive schedule and on fine steps
// everywhere: the ball leaves at the same speed and direction
TEST(StepSchedule, AKickOnTheAdaptiveScheduleMatchesFixedFineSteps) {
  auto kick = [](TableConfig::Schedule schedule) {
    SimConfig c = quiet_sim_config();
    c.table.physics.schedule = schedule;
    SimTable sim(c);
    const TableConfig& t = sim.table();
    test::clear_the_field(sim);
    const double x = rod_x(t, Team::Robot, RodRole::Attacker), y = figure_y(t, RodRole::Attacker, 1, 0.0);
    sim.place_rod(Team::Robot, RodRole::Attacker, 0, -1.2);
    sim.place_ball({x + 0.02, y + 0.004, t.ball.radius});
    RodCommands cmd = test::figures_up();
    cmd[3] = RodCommand{};
    cmd[3].angle = 1.2;
    for (int i = 0; i < 4; ++i) sim.write(cmd);  // the kick, then the ball rolls on
    return std::make_pair(sim.ball(), sim.step_counts());
  };
  const auto [adaptive, adaptive_steps] = kick(TableConfig::Schedule::Adaptive);
  const auto [fine, fine_steps] = kick(TableConfig::Schedule::Fine);
  EXPECT_GT(fine.velocity.x, 3.0);
  EXPECT_NEAR(adaptive.velocity.x, fine.velocity.x, 0.05 * fine.velocity.x);
  EXPECT_NEAR(adaptive.velocity.y, fine.velocity.y, 0.05 * fine.velocity.x);
  EXPECT_NEAR(adaptive.position.z, fine.position.z, 0.003);
  EXPECT_LT(adaptive_steps.steps, fine_steps.steps) << "fine steps only where they are needed";
  EXPECT_LT(adaptive_steps.refined_slots, adaptive_steps.slots);
  EXPECT_GT(adaptive_steps.refined_slots, 0);
}

}  // namespace
}  // namespace kicker
