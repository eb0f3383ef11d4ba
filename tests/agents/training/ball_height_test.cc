// The ball height in full play: the flight counter counts excursions (once
// each, until the ball is back down), and a run's figures do not depend on
// the threads that played it.
#include "kicker/agents/training/ball_height.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"

namespace kicker {
namespace {

TEST(BallHeight, AFlightIsCountedOnceUntilTheBallIsBackBelowTheThreshold) {
  // rest, one flight over three samples, rest, a second flight, rest
  EXPECT_EQ(count_excursions({0.0175, 0.06, 0.09, 0.07, 0.02, 0.0175, 0.051, 0.03}, 0.05), 2);
  // a ball that comes down to exactly the threshold has landed; equal is not above
  EXPECT_EQ(count_excursions({0.06, 0.05, 0.06, 0.05, 0.05}, 0.05), 2);
  EXPECT_EQ(count_excursions({0.05, 0.05}, 0.05), 0);
}

TEST(BallHeight, AFlightAtTheStartOrStillGoingAtTheEndCounts) {
  EXPECT_EQ(count_excursions({0.2, 0.1, 0.01}, 0.05), 1);
  EXPECT_EQ(count_excursions({0.01, 0.2, 0.1}, 0.05), 1);
  EXPECT_EQ(count_excursions({0.2}, 0.05), 1);
  EXPECT_EQ(count_excursions({}, 0.05), 0);
}

TEST(BallHeight, TheExcursionCounterSaysWhereAnExcursionStarts) {
  ExcursionCounter c;
  EXPECT_FALSE(c.add(false));
  EXPECT_TRUE(c.add(true));
  EXPECT_FALSE(c.add(true));
  EXPECT_TRUE(c.inside());
  EXPECT_FALSE(c.add(false));
  EXPECT_TRUE(c.add(true));
  EXPECT_EQ(c.count(), 2);
}

TEST(BallHeight, TheShareOfOverruledGoalsIsOfEveryPerceivedGoal) {
  BallHeightStats s;
  EXPECT_EQ(s.overruled_share(), 0.0);
  s.play.goals_for = 2;
  s.play.goals_against = 1;
  s.play.goals_overruled = 1;
  EXPECT_EQ(s.perceived_goals(), 4);
  EXPECT_DOUBLE_EQ(s.overruled_share(), 0.25);
}

TEST(BallHeight, ARunPlaysAtLeastItsMinutesAndDoesNotDependOnThreads) {
  MdpEnvConfig env = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  env.opponent = "blocked";
  BallHeightOptions o;
  o.minutes = 0.1;
  o.seed = 4;
  o.envs = 2;
  o.threads = 1;
  const BallHeightStats one = measure_ball_height(env, o);
  o.threads = 2;
  const BallHeightStats two = measure_ball_height(env, o);
  EXPECT_EQ(one.to_json(), two.to_json());
  EXPECT_GE(one.seconds, 6.0 - 1e-9);
  EXPECT_NEAR(one.seconds, static_cast<double>(one.cycles) * env.sim.control_period, 1e-6);
  EXPECT_GE(one.max_height, env.sim.table.ball.radius - 0.005);
  EXPECT_LE(one.cycles_above_low, one.cycles);
}

}  // namespace
}  // namespace kicker
