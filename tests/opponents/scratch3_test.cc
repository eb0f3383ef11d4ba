#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include <random>
#include "opponent_test_util.h"
#include "kicker/env/actions/kick_actions.h"

namespace kicker {
namespace {
using namespace test;

TEST(Scratch, Loft) {
  SimConfig sc = sim_config();
  SimTable sim(sc);
  std::shared_ptr<ScriptedOpponent> opp = make_scripted_opponent("clear", config_dir());
  sim.set_opponent(opp);
  const ActionConfig ac = ActionConfig::load(config_dir() / "actions.json");
  WorldModel world(sc.table, WorldModelConfig::load(config_dir() / "world.json"));
  const double up = ac.angles.up;
  const double ax = rod_x(sim.table(), Team::Robot, RodRole::Attacker);
  for (KickSpeed sp : {KickSpeed::Fast, KickSpeed::Slow})
  for (double dx : {-0.03, 0.0, 0.01, 0.02, 0.03, 0.04}) {
    double zmax = 0, vmax = 0;
    int n = 0;
    for (int trial = 0; trial < 5; ++trial) {
      double y = -0.06 + 0.03 * trial;
      start_trial(sim, 1000 + trial, up, {ax + dx, y});
      world.reset();
      RodCommands cmd = robot_rods(up);
      Kick kick(RodRole::Attacker, ac, sp, KickDirection::Forward);
      bool done = false;
      double z = 0, v = 0;
      for (int k = 0; k < 60; ++k) {
        world.update(sim.read());
        if (!done && kick.tick(world, cmd) == ActionStatus::Done) done = true;
        sim.write(cmd);
        BallState b = sim.ball();
        z = std::max(z, b.position.z);
        v = std::max(v, std::hypot(b.velocity.x, b.velocity.y));
      }
      zmax = std::max(zmax, z); vmax += v; n += done;
    }
    std::printf("%s dx=%.2f kicked %d/5 max z %.3f mean peak v %.2f\n", sp == KickSpeed::Fast ? "fast" : "slow", dx, n, zmax, vmax / 5);
  }
}

}  // namespace
}  // namespace kicker
