// evaluate(): games are seeded by (seed, game), so totals do not depend on
// the number of threads; a shared learning selector sees every transition.
#include "kicker/agents/training/evaluator.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/training/trainer.h"

namespace kicker {
namespace {

MdpEnvConfig env_config() {
  MdpEnvConfig c = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  c.opponent = "blocked";
  c.episode_seconds = 30;  // short games
  return c;
}

TEST(Evaluate, TotalsDoNotDependOnThreads) {
  SelectorFactory random = [](int, std::uint64_t seed) { return std::make_unique<RandomSelector>(seed); };
  EvalOptions o;
  o.games = 4;
  o.seed = 3;
  o.threads = 1;
  PlayStats one = evaluate(env_config(), random, o);
  o.threads = 2;
  PlayStats two = evaluate(env_config(), random, o);
  EXPECT_EQ(one.to_json(), two.to_json());
  EXPECT_EQ(one.games, 4);
  EXPECT_GT(one.decisions, 0);
  // a goal perceived before the time is up is still confirmed by the referee
  EXPECT_LE(one.sim_seconds, 4 * (30.0 + env_config().goal_confirm_seconds) + 1e-9);
}

TEST(Evaluate, ASharedAgentLearnsFromEveryGame) {
  MdpEnvConfig env = env_config();
  MdpModel model(env.dribble);
  // the agent outlives the evaluation: the evaluator is lent it
  std::unique_ptr<AdpAgent> agent;
  AdpAgent* seen = nullptr;
  SelectorFactory make = [&](int, std::uint64_t seed) {
    agent = std::make_unique<AdpAgent>(model, AdpConfig::load(test::config_path("adp.json")), rewards_of(env), seed);
    seen = agent.get();
    return std::make_unique<LentSelector>(*agent);
  };
  EvalOptions o;
  o.games = 2;
  o.shared = true;
  int before = 0;
  o.before_game = [&](Selector&, int) { ++before; };
  PlayStats s = evaluate(env, make, o);
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(before, 2);
  std::int64_t counted = 0;
  for (int m = 0; m < kNumModules; ++m) counted += seen->table().module_total(static_cast<Module>(m));
  EXPECT_EQ(counted, s.total_transitions());
}

TEST(Evaluate, ASharedSelectorOnFreshEnvsMeetsTheOpponentsOfIndependentGames) {
  // the decision tree learns nothing: one of it for all games, each on a
  // fresh env, plays the independent games exactly
  MdpEnvConfig env = env_config();
  MdpModel model(env.dribble);
  SelectorFactory tree = [&](int, std::uint64_t) { return std::make_unique<DecisionTreeSelector>(model); };
  EvalOptions o;
  o.games = 3;
  o.seed = 5;
  o.threads = 1;
  const PlayStats independent = evaluate(env, tree, o);
  o.shared = true;
  o.fresh_envs = true;
  int made = 0;
  SelectorFactory counted = [&](int g, std::uint64_t seed) { ++made; return tree(g, seed); };
  EXPECT_EQ(evaluate(env, counted, o).to_json(), independent.to_json());
  EXPECT_EQ(made, 1);
}

TEST(PlayStats, TimeAndKicksToScore10CountLivePlayOnly) {
  PlayStats s;
  s.goals_for = 4;
  s.kicks = 30;
  s.sim_seconds = 240;
  s.dead_seconds = 40;  // dead balls waiting for their serve: not play
  EXPECT_DOUBLE_EQ(s.seconds_to_score_10(), 500);
  EXPECT_DOUBLE_EQ(s.kicks_to_score_10(), 75);
  EXPECT_DOUBLE_EQ(s.goals_for_per_hour(), 4 / (240 / 3600.0));
  PlayStats none;
  EXPECT_EQ(none.seconds_to_score_10(), 0);
}

TEST(PlayStats, InfoRoundTrip) {
  PlayStats s;
  s.games = 3, s.goals_for = 2, s.goals_against = 1, s.decisions = 40, s.kicks = 7, s.sim_seconds = 123.456789;
  s.dead_seconds = 12.25;
  s.transitions = {1, 2, 3, 4};
  s.credited = 5;
  PlayStats back = PlayStats::from_info(s.to_info("x."), "x.");
  EXPECT_EQ(back.to_json(), s.to_json());
}

}  // namespace
}  // namespace kicker
