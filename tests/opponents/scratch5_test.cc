#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include <random>
#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

TEST(Scratch, StillBalls) {
  SimConfig sc = sim_config();
  SimTable sim(sc);
  const char* name = std::getenv("OPP") ? std::getenv("OPP") : "blocked";
  std::shared_ptr<ScriptedOpponent> opp = make_scripted_opponent(name, config_dir());
  sim.set_opponent(opp);
  const double up = 1.5708;
  int role = std::getenv("ROD") ? std::atoi(std::getenv("ROD")) : 3;
  const double ox = rod_x(sc.table, Team::Opponent, static_cast<RodRole>(role));  // world
  for (double dxo : {-0.04, -0.03, 0.03, 0.04}) {   // in the opponent frame
    for (double yo : {-0.05, 0.0, 0.07}) {
      // opponent frame (ox_o + dxo, yo) -> world (-(ox_o+dxo), -yo); ox world = -ox_o
      Vec2 p{ox - dxo, -yo};
      start_trial(sim, 77, up, p);
      RodCommands cmd = robot_rods(up);
      double t_go = -1, v = 0;
      std::string seq;
      for (int k = 0; k < 200; ++k) {
        sim.write(cmd);
        BallState b = sim.ball();
        double sp = std::hypot(b.velocity.x, b.velocity.y);
        std::string a = opp->action_name(static_cast<RodRole>(role));
        if (seq.size() < 200 && (seq.empty() || seq.substr(seq.rfind(' ') + 1) != a)) seq += " " + a;
        if (t_go < 0 && sp > 0.3) t_go = sim.time();
        if (std::getenv("TRACE") && dxo == -0.04 && yo == 0.0 && k < 80) {
          const Situation& s = opp->world().situation();
          std::printf("   k=%d ctl=%s rod=%d band=%s speed=%s locked=%d wspeed=%.3f dx=%.3f angle=%.2f slide=%.3f play=%s status=%s ball=(%.3f,%.3f)\n", k, controller_name(s.controller), (int)s.rod, band_name(opp->world().band(static_cast<RodRole>(role))), speed_class_name(s.speed), s.locked, opp->world().ball_speed(), opp->world().dx(static_cast<RodRole>(role)), opp->world().rod(static_cast<RodRole>(role)).angle, opp->world().rod(static_cast<RodRole>(role)).slide, opp->action_name(static_cast<RodRole>(role)), action_status_name(opp->status(static_cast<RodRole>(role))), -b.position.x, -b.position.y);
        }
        if (t_go > 0 && sim.time() < t_go + 0.1) v = std::max(v, sp);
      }
      BallState b = sim.ball();
      std::printf("dx_o=%.2f y_o=%.2f go at %.2f speed %.2f end (%.3f %.3f %.3f) seq%s\n", dxo, yo, t_go, v, b.position.x, b.position.y, b.position.z, seq.c_str());
    }
  }
}

}  // namespace
}  // namespace kicker
