// RodEnv: the Gymnasium-style contract.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kicker/env/gym/rod_env.h"

namespace kicker {
namespace {

RodEnvConfig config(bool privileged = false) {
  RodEnvConfig c = RodEnvConfig::load(KICKER_SOURCE_DIR "/configs/rod_env.json");
  c.privileged = privileged;
  return c;
}

std::vector<double> action_at(int k) {
  std::vector<double> a(16);
  for (int i = 0; i < 4; ++i) {
    a[4 * i + 0] = std::sin(0.07 * k + i);
    a[4 * i + 1] = 0.9 * std::sin(0.13 * k + i);
    a[4 * i + 2] = 1.0;
    a[4 * i + 3] = 1.0;
  }
  return a;
}

std::vector<double> episode(RodEnv& env, std::uint64_t seed, int steps) {
  std::vector<double> all = env.reset(seed).observation;
  for (int k = 0; k < steps; ++k) {
    StepResult r = env.step(action_at(k));
    all.insert(all.end(), r.observation.begin(), r.observation.end());
    all.push_back(r.reward);
    if (r.terminated || r.truncated) break;
  }
  return all;
}

TEST(RodEnv, SpacesDescribeTheDocumentedLayout) {
  RodEnv env(config());
  EXPECT_EQ(env.action_space().shape, std::vector<int>{16});
  EXPECT_EQ(env.observation_space().shape, std::vector<int>{21});
  RodEnv priv(config(true));
  EXPECT_EQ(priv.observation_space().shape, std::vector<int>{43});
  auto [obs, info] = env.reset(1);
  EXPECT_EQ(obs.size(), 21u);
  EXPECT_TRUE(env.observation_space().contains(obs));
  EXPECT_DOUBLE_EQ(info.sim_time, 0.0);
}

TEST(RodEnv, SameSeedSameEpisodeBitForBit) {
  RodEnv a(config()), b(config());
  EXPECT_EQ(episode(a, 42, 150), episode(b, 42, 150));
  EXPECT_NE(episode(a, 42, 50), episode(a, 43, 50));
}

TEST(RodEnv, StepAdvancesOneControlPeriodAndReportsTruth) {
  RodEnv env(config(true));
  env.reset(5);
  StepResult r = env.step(action_at(0));
  EXPECT_NEAR(r.info.sim_time, 0.02, 1e-12);
  EXPECT_EQ(r.info.cycle, 1);
  // privileged observation carries the true ball
  EXPECT_DOUBLE_EQ(r.observation[21], r.info.true_ball.position.x);
  EXPECT_DOUBLE_EQ(r.observation[22], r.info.true_ball.position.y);
}

TEST(RodEnv, OutOfRangeActionsAreClippedAndNaNIsRejected) {
  RodEnv env(config());
  env.reset(2);
  std::vector<double> a(16, 0.0);
  for (int i = 0; i < 4; ++i) a[4 * i] = 50.0, a[4 * i + 2] = 1.0, a[4 * i + 3] = 1.0;
  for (int k = 0; k < 50; ++k) env.step(a);
  RodStates rods = env.sim().rods(Team::Robot);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(rods[i].slide, env.config().sim.table.rods[i].travel, 2e-3) << "clipped to the end of travel";
  a[5] = std::nan("");
  EXPECT_THROW(env.step(a), std::invalid_argument);
  EXPECT_THROW(env.step(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(RodEnv, ScoringGivesPlusOneAndTerminates) {
  RodEnv env(config());
  ResetOptions o;
  o.ball_position = Vec3{0.45, 0.06, env.config().sim.table.ball.radius};
  o.ball_velocity = Vec3{1.5, 0, 0};
  env.reset(1, o);
  StepResult r;
  int k = 0;
  for (; k < 100; ++k) {
    r = env.step(std::vector<double>(16, 0.0));
    if (r.terminated || r.truncated) break;
  }
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_EQ(r.info.goal, GoalEvent::RobotScored);
}

TEST(RodEnv, ConcedingGivesMinusOne) {
  RodEnv env(config());
  ResetOptions o;
  o.ball_position = Vec3{-0.45, 0.06, env.config().sim.table.ball.radius};
  o.ball_velocity = Vec3{-1.5, 0, 0};
  env.reset(1, o);
  StepResult r;
  for (int k = 0; k < 100 && !r.terminated; ++k) r = env.step(std::vector<double>(16, 0.0));
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, -1.0);
}

TEST(RodEnv, AStillBallOutOfEveryRodsReachTruncatesAfterTheStallTime) {
  RodEnv env(config());
  const TableConfig& t = env.config().sim.table;
  // midway between the robot's goalkeeper and defender rods
  double x = 0.5 * (t.rods[0].x + t.rods[1].x);
  ASSERT_GT(std::abs(x - t.rods[0].x), rod_reach(t));
  ResetOptions o;
  o.ball_position = Vec3{x, 0.2, t.ball.radius};
  o.ball_velocity = Vec3{0, 0, 0};
  env.reset(1, o);
  StepResult r;
  int k = 0;
  for (; k < 400 && !r.truncated; ++k) r = env.step(std::vector<double>(16, 0.0));
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.info.truncation, Truncation::Stalled);
  EXPECT_NEAR(r.info.sim_time, env.config().stall_seconds, 0.05);
}

TEST(RodEnv, TheTimeLimitTruncates) {
  RodEnvConfig c = config();
  c.episode_seconds = 0.5;
  RodEnv env(c);
  env.reset(3);
  StepResult r;
  int k = 0;
  for (; k < 100 && !r.truncated && !r.terminated; ++k) r = env.step(std::vector<double>(16, 0.0));
  ASSERT_TRUE(r.truncated);
  EXPECT_EQ(r.info.truncation, Truncation::TimeLimit);
  EXPECT_EQ(k, 25);
}

TEST(RodEnv, RenderGivesAnRgbImageOfTheConfiguredSize) {
  RodEnv env(config());
  env.reset(1);
  Image img = env.render();
  EXPECT_EQ(img.width, env.config().render.width);
  EXPECT_EQ(img.height, env.config().render.height);
  EXPECT_EQ(img.rgb.size(), std::size_t(img.width) * img.height * 3);
}

}  // namespace
}  // namespace kicker
