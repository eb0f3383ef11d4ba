// Centered (SPEC §7, thesis §6.3.2): figures still, hanging, rods centred;
// whenever an opponent rod gets the ball under control, it passes it back to
// the robot at a friendly medium speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

struct Return {
  bool passed = false;  // the ball left towards the robot (world x decreasing)
  double speed = 0;     // its top speed over 0.1 s after leaving (m/s)
  double after = 0;     // s from the trial's start
};

// a slow ball placed in front of an opponent rod (in the opponent's frame:
// 35 mm ahead of the axis, towards the robot), every robot rod turned up
Return trial(SimTable& sim, RodRole rod, double y, double drift, std::uint64_t seed) {
  const double ox = rod_x(sim.table(), Team::Opponent, rod);  // world frame
  start_trial(sim, seed, up_angle(), {ox - 0.035, y}, {drift, 0.0});
  const RodCommands cmd = robot_rods(up_angle());
  Return r;
  double left_at = -1;
  for (int k = 0; k < 200; ++k) {  // 4 s
    sim.write(cmd);
    const BallState b = sim.ball();
    if (left_at < 0 && b.velocity.x < -0.2) {
      left_at = sim.time();
      r.passed = true;
      r.after = sim.time();
    }
    if (left_at >= 0 && sim.time() <= left_at + 0.1) r.speed = std::max(r.speed, speed(b));
    if (left_at >= 0 && sim.time() > left_at + 0.1) break;
  }
  return r;
}

TEST(CenteredOpponent, PassesTheBallBackAtMediumSpeed) {
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> o = make_scripted_opponent("centered", config_dir());
  sim.set_opponent(o);
  const TableConfig& t = sim.table();
  std::mt19937_64 rng(11);
  int medium = 0, passed = 0, n = 0;
  double sum = 0, slowest = 1e9, fastest = 0;
  for (RodRole rod : {RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
    for (int i = 0; i < 6; ++i) {
      const double y = std::uniform_real_distribution<double>(-0.2, 0.2)(rng);
      // still, or drifting slowly towards the rod (world +x)
      const double drift = std::uniform_real_distribution<double>(0.0, 0.05)(rng);
      const Return r = trial(sim, rod, y, drift, 40 + static_cast<std::uint64_t>(n));
      ++n;
      if (!r.passed) continue;
      ++passed;
      sum += r.speed;
      slowest = std::min(slowest, r.speed);
      fastest = std::max(fastest, r.speed);
      if (speed_class(t, r.speed) == SpeedClass::Medium) ++medium;
    }
  }
  std::printf("centered: %d of %d balls passed back, %d at medium speed (%.2f-%.2f m/s, mean %.2f)\n", passed, n,
              medium, slowest, fastest, passed ? sum / passed : 0.0);
  EXPECT_GE(medium, n * 3 / 4);
  EXPECT_GE(dynamic_cast<CenteredOpponent&>(*o).passes(), 1);
}

TEST(CenteredOpponent, ItsFiguresStayStillAndCentredWhileTheRobotHasTheBall) {
  SimTable sim(sim_config());
  sim.set_opponent(std::shared_ptr<OpponentPolicy>(make_opponent("centered", config_dir())));
  for (double y : {-0.08, 0.0, 0.05}) {
    // the ball still at the robot's attacker for 1 s, then shot at the goal
    const GoalEvent g = robot_shot(sim, 7, ShotSpec{y, {0.6, y}, 3.5, 1.0, 0.0});
    EXPECT_EQ(g, GoalEvent::None);
    for (const RodState& r : sim.rods(Team::Opponent)) {
      EXPECT_NEAR(r.slide, 0.0, 0.005) << "y " << y;
      EXPECT_NEAR(std::remainder(r.angle, 2 * M_PI), 0.0, 0.1) << "y " << y;
    }
  }
}

TEST(CenteredOpponent, NeverShootsAtTheRobotsGoal) {
  // a stream of balls rolled at the opponent: whatever comes back, comes
  // back below the fast class (its kicks are all friendly passes)
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> o = make_scripted_opponent("centered", config_dir());
  sim.set_opponent(o);
  std::mt19937_64 rng(5);
  double fastest_kick = 0;
  int kicks = 0;
  for (int i = 0; i < 12; ++i) {
    const double y = std::uniform_real_distribution<double>(-0.25, 0.25)(rng);
    const double v = std::uniform_real_distribution<double>(0.3, 0.8)(rng);
    start_trial(sim, 60 + static_cast<std::uint64_t>(i), up_angle(), {-0.45, y}, {v, 0.0});
    const RodCommands cmd = robot_rods(up_angle());
    for (int k = 0; k < 200; ++k) {
      const bool kicking = o->choices()[0].play == Play::Pass || o->choices()[1].play == Play::Pass ||
                           o->choices()[2].play == Play::Pass || o->choices()[3].play == Play::Pass;
      sim.write(cmd);
      if (kicking) {
        ++kicks;
        fastest_kick = std::max(fastest_kick, speed(sim.ball()));
      }
    }
  }
  std::printf("centered: fastest ball while passing %.2f m/s (%d cycles passing)\n", fastest_kick, kicks);
  EXPECT_GT(kicks, 0);
  EXPECT_LT(fastest_kick, sim.table().speed_classes.medium);
}

}  // namespace
}  // namespace kicker
