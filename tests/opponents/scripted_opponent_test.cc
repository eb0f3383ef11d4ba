// The frame of the scripted opponents: what the player perceives (the
// mirrored view, late by his reaction delay, blurred by his position
// error), and determinism given reset(seed).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

// a ball rolling at constant velocity in the opponent's frame, seen by a
// player with the given delay and no position error
struct Feed {
  Vec2 p0{0.2, 0.1}, v{-0.5, 0.1};
  Observation at(int k) const {
    Observation o;
    o.time = 0.02 * k;
    o.ball_time = o.time;
    o.ball = Vec2{p0.x + v.x * o.time, p0.y + v.y * o.time};
    o.opponent_rods = RodStates{};
    return o;
  }
};

std::unique_ptr<ScriptedOpponent> blocked_with(int delay, double error) {
  OpponentConfigs c = OpponentConfigs::load("blocked", config_dir());
  c.profile.skills.reaction_delay_cycles = delay;
  c.profile.skills.position_error = error;
  return make_scripted_opponent("blocked", c.profile, c.table, c.world, c.actions);
}

TEST(ScriptedOpponent, ThePlayerSeesTheBallLateByHisReactionDelay) {
  for (int delay : {0, 3, 10}) {
    std::unique_ptr<ScriptedOpponent> o = blocked_with(delay, 0.0);
    o->reset(1);
    Feed f;
    RodCommands c{};
    for (int k = 0; k < 30; ++k) {
      o->act(f.at(k), c);
      ASSERT_TRUE(o->perceived_ball());
      const Observation late = f.at(std::max(0, k - delay));
      EXPECT_DOUBLE_EQ(o->perceived_ball()->x, late.ball->x) << "delay " << delay << " cycle " << k;
      EXPECT_DOUBLE_EQ(o->perceived_ball()->y, late.ball->y);
    }
    // a steadily rolling ball is extrapolated over the delay: his belief is
    // near where it is now, not where he saw it
    const Observation now = f.at(29);
    EXPECT_NEAR(o->world().ball().x, now.ball->x, 0.01) << "delay " << delay;
    EXPECT_NEAR(o->world().ball().y, now.ball->y, 0.01) << "delay " << delay;
  }
}

TEST(ScriptedOpponent, HisPositionErrorHasTheProfilesSizeAndDrifts) {
  const double sigma = 0.006;
  std::unique_ptr<ScriptedOpponent> o = blocked_with(0, sigma);
  Feed f;
  f.v = {0, 0};
  double sum2 = 0, step2 = 0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    o->reset(seed);
    RodCommands c{};
    double prev = 0;
    for (int k = 0; k < 100; ++k) {
      o->act(f.at(k), c);
      const double e = o->perceived_ball()->x - f.p0.x;
      sum2 += e * e;
      if (k > 0) step2 += (e - prev) * (e - prev);
      prev = e;
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n), step = std::sqrt(step2 / n);
  EXPECT_NEAR(rms, sigma, 0.3 * sigma);
  // correlated over 0.2 s: from one frame to the next it moves far less
  // than independent errors would (σ√2)
  EXPECT_LT(step, 0.5 * sigma);
}

TEST(ScriptedOpponent, TheSameSeedPlaysTheSameGame) {
  auto play = [](std::uint64_t seed) {
    SimTable sim(sim_config());
    sim.set_opponent(std::shared_ptr<OpponentPolicy>(make_opponent("blocked", config_dir())));
    start_trial(sim, seed, up_angle(), {-0.3, 0.05}, {0.9, 0.05});
    const RodCommands cmd = robot_rods(up_angle());
    std::vector<double> trace;
    for (int k = 0; k < 150; ++k) {
      sim.write(cmd);
      trace.push_back(sim.ball().position.x);
      trace.push_back(sim.rods(Team::Opponent)[2].slide);
    }
    return trace;
  };
  const std::vector<double> a = play(5), b = play(5), c = play(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // another seed: another misjudgement, another game
}

TEST(ScriptedOpponent, EveryRodRunsOneOfItsAtomicActionsEveryCycle) {
  SimTable sim(sim_config());
  std::shared_ptr<ScriptedOpponent> o = make_scripted_opponent("dynamic", config_dir());
  sim.set_opponent(o);
  start_trial(sim, 3, up_angle(), {-0.3, 0.05}, {0.9, 0.05});
  const RodCommands cmd = robot_rods(up_angle());
  for (int k = 0; k < 100; ++k) {
    sim.write(cmd);
    for (int r = 0; r < kRodsPerTeam; ++r) {
      EXPECT_NE(o->action_name(static_cast<RodRole>(r)), nullptr);
      // never beyond the rod's travel
      EXPECT_LE(std::abs(sim.rods(Team::Opponent)[r].slide),
                sim.table().rod_type(static_cast<RodRole>(r)).travel + 1e-3);
    }
  }
}

}  // namespace
}  // namespace kicker
