#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include <random>
#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

int shots(const std::string& name, int n, bool verbose, double target_shift) {
  SimConfig sc = sim_config();
  SimTable sim(sc);
  std::shared_ptr<ScriptedOpponent> opp = make_scripted_opponent(name, config_dir());
  sim.set_opponent(opp);
  const ActionConfig ac = ActionConfig::load(config_dir() / "actions.json");
  const double up = ac.angles.up;
  const double ax = rod_x(sim.table(), Team::Robot, RodRole::Attacker);
  std::mt19937_64 rng(7);
  int goals = 0;
  for (int trial = 0; trial < n; ++trial) {
    double y = std::uniform_real_distribution<double>(-0.08, 0.08)(rng);
    if (target_shift != 0) y = 0.08;
    start_trial(sim, 1000 + trial, up, {ax + 0.01, y});
    RodCommands cmd = robot_rods(up);
    GoalEvent g = GoalEvent::None;
    for (int k = 0; k < 125; ++k) {
      if (k == 50) {
        double speed = 3.5;
        double tx = 0.6, ty = y + target_shift;
        double dx = tx - (ax + 0.01), dy = ty - y, l = std::hypot(dx, dy);
        double r = sim.table().ball.radius;
        double vx = speed * dx / l, vy = speed * dy / l;
        sim.place_ball({ax + 0.01, y, r}, {vx, vy, 0}, {-vy / r, vx / r, 0});
      }
      sim.write(cmd);
      g = sim.goal();
      if (g != GoalEvent::None) break;
      if (verbose && k % 5 == 0) { BallState b = sim.ball(); std::printf("  t=%.2f z=%.3f ball (%.3f %.3f) v (%.2f %.2f) %s %s %s %s\n", sim.time(), b.position.z, b.position.x, b.position.y, b.velocity.x, b.velocity.y, opp->action_name(RodRole::Goalkeeper), opp->action_name(RodRole::Defender), opp->action_name(RodRole::Midfield), opp->action_name(RodRole::Attacker)); }
    }
    if (g == GoalEvent::RobotScored) ++goals;
    std::printf("%s trial %d y=%.3f goal %s", name.c_str(), trial, y, goal_event_name(g));
    if (auto* d = dynamic_cast<DynamicOpponent*>(opp.get())) std::printf(" seen %d anticip %d", d->shots_seen(), d->anticipations());
    std::printf("\n");
  }
  return goals;
}

TEST(Scratch, BlockedVsCentered) {
  int c = shots("centered", 30, false, 0);
  int b = shots("blocked", 30, false, 0);
  std::printf("centered %d blocked %d\n", c, b);
  int d = shots("dynamic", 12, false, -0.14);
  std::printf("dynamic %d\n", d);
}

}  // namespace
}  // namespace kicker
