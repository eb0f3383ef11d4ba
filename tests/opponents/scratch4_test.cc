#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include <map>
#include <random>
#include "opponent_test_util.h"
#include "kicker/env/opponents/tracker.h"

namespace kicker {
namespace {
using namespace test;

void game(const std::string& name, double seconds) {
  SimConfig sc = sim_config();
  SimTable sim(sc);
  std::shared_ptr<ScriptedOpponent> opp = make_scripted_opponent(name, config_dir());
  sim.set_opponent(opp);
  Tracker robot(sc.table);
  robot.reset(3);
  std::mt19937_64 rng(5);
  sim.reset(11);
  RodCommands cmd{};
  int robot_goals = 0, opp_goals = 0, serves = 0;
  std::map<std::string, int> plays;
  double still_since = 0; 
  auto serve = [&]() {
    double y = std::uniform_real_distribution<double>(-0.2, 0.2)(rng);
    double vx = std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
    double r = sc.table.ball.radius;
    sim.place_ball({0.0, y, r}, {vx, 0.1, 0}, {-0.1 / r, vx / r, 0});
    ++serves;
    still_since = sim.time();
  };
  serve();
  int steps = static_cast<int>(seconds / 0.02);
  for (int k = 0; k < steps; ++k) {
    Observation o = sim.read();
    robot.act(o, cmd);
    sim.write(cmd);
    for (int r = 0; r < 4; ++r) plays[play_name(opp->choices()[r].play)]++;
    GoalEvent g = sim.goal();
    BallState b = sim.ball();
    if (std::hypot(b.velocity.x, b.velocity.y) > 0.05) still_since = sim.time();
    if (g != GoalEvent::None || sim.ball_out_of_play() || sim.time() - still_since > 3.0) {
      if (g == GoalEvent::RobotScored) ++robot_goals;
      if (g == GoalEvent::OpponentScored) ++opp_goals;
      if (g == GoalEvent::None) std::printf("  stall/out at t=%.1f ball (%.3f %.3f %.3f) opp %s %s %s %s\n", sim.time(), b.position.x, b.position.y, b.position.z, opp->action_name(RodRole::Goalkeeper), opp->action_name(RodRole::Defender), opp->action_name(RodRole::Midfield), opp->action_name(RodRole::Attacker));
      serve();
    }
  }
  std::printf("%s: robot %d opponent %d serves %d\n", name.c_str(), robot_goals, opp_goals, serves);
  for (auto& [k, v] : plays) std::printf("   %s %d\n", k.c_str(), v);
  if (auto* b = dynamic_cast<BlockedOpponent*>(opp.get())) std::printf("   shots %d passes %d\n", b->shots(), b->passes());
}

TEST(Scratch, Games) {
  for (const char* n : {"clear", "centered", "blocked", "dynamic"}) game(n, 120);
}

}  // namespace
}  // namespace kicker
