#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

TEST(Scratch, CenteredPass) {
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> opp = make_scripted_opponent("centered", config_dir());
  sim.set_opponent(opp);
  const ActionConfig ac = ActionConfig::load(config_dir() / "actions.json");
  const double up = ac.angles.up;
  const double mx = rod_x(sim.table(), Team::Opponent, RodRole::Midfield);
  for (int trial = 0; trial < 10; ++trial) {
    double y = -0.1 + 0.023 * trial;
    start_trial(sim, 100 + trial, up, {mx - 0.035, y}, {0.0, 0.0});
    RodCommands cmd = robot_rods(up);
    double best = 0; double t_kick = -1; double vx_at = 0;
    for (int k = 0; k < 200; ++k) {
      sim.write(cmd);
      BallState b = sim.ball();
      double sp = std::hypot(b.velocity.x, b.velocity.y);
      if (t_kick < 0 && b.velocity.x < -0.3) { t_kick = sim.time(); }
      if (t_kick > 0 && sim.time() < t_kick + 0.2) { if (sp > best) { best = sp; vx_at = b.velocity.x; } }
      if (k % 10 == 0 && trial == 2) std::printf("t=%.2f ball (%.3f %.3f) v (%.2f %.2f) acts %s %s %s %s\n", sim.time(), b.position.x, b.position.y, b.velocity.x, b.velocity.y, opp->action_name(RodRole::Goalkeeper), opp->action_name(RodRole::Defender), opp->action_name(RodRole::Midfield), opp->action_name(RodRole::Attacker));
    }
    std::printf("trial %d y=%.3f kick at %.2f peak speed %.2f vx %.2f passes %d\n", trial, y, t_kick, best, vx_at,
                static_cast<CenteredOpponent*>(opp.get())->passes());
  }
}

}  // namespace
}  // namespace kicker
