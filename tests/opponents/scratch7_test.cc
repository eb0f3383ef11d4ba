#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include <random>
#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

TEST(Scratch, Catch) {
  SimConfig sc = sim_config();
  SimTable sim(sc);
  const char* name = std::getenv("OPP") ? std::getenv("OPP") : "blocked";
  std::shared_ptr<ScriptedOpponent> opp = make_scripted_opponent(name, config_dir());
  sim.set_opponent(opp);
  std::mt19937_64 rng(3);
  for (int target : {1, 2, 3}) {
    const double ox = rod_x(sc.table, Team::Opponent, static_cast<RodRole>(target));
    int locked = 0, shot = 0, n = 0;
    for (double v : {0.4, 0.7, 1.0}) {
      for (int t = 0; t < 6; ++t) {
        double y = std::uniform_real_distribution<double>(-0.25, 0.25)(rng);
        start_trial(sim, 50 + t, 1.5708, {ox - 0.25, y}, {v, 0});
        // the other opponent rods: irrelevant, the ball comes to `target` first
        RodCommands cmd = robot_rods(1.5708);
        bool l = false, s = false;
        for (int k = 0; k < 150; ++k) {
          sim.write(cmd);
          if (opp->choices()[target].play == Play::Hold) l = true;
          BallState b = sim.ball();
          if (b.velocity.x < -1.5) s = true;
        }
        locked += l; shot += s; ++n;
      }
    }
    std::printf("%s target rod %d: locked %d/%d shot %d/%d\n", name, target, locked, n, shot, n);
  }
}

}  // namespace
}  // namespace kicker
