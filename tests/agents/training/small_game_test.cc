// The small game (thesis §7.2, Fig. 7.8): its action rules, the pass from
// the opponent defender that starts every episode, the DribbleKick
// transitions learned before, and the evaluations at stages of learning.
#include "kicker/agents/training/small_game.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "kicker/agents/training/trainer.h"

namespace kicker {
namespace {

MdpState S(std::string_view n) { return *state_from_name(n); }

TEST(SmallGame, KeepsOnlyTheThesissActions) {
  MdpModel model(DribbleForm::Single);
  EXPECT_TRUE(small_game_keeps(model, S("RollingAttackerMiddle"), to_action(BasicAction::DoNothing)));
  EXPECT_FALSE(small_game_keeps(model, S("RollingAttackerMiddle"), to_action(BasicAction::KickFastForward)));
  EXPECT_TRUE(small_game_keeps(model, S("StillAttackerLeft0"), to_action(BasicAction::KickFastForward)));
  EXPECT_FALSE(small_game_keeps(model, S("StillAttackerLeft0"), to_action(BasicAction::KickSlowLeft)));
  EXPECT_FALSE(small_game_keeps(model, S("AttackerMiddleNegativeLock"),
                                *model.action_from_name("Dribble(PassLongBackLeft,StillAttackerLeft0)")));
  EXPECT_TRUE(small_game_keeps(model, S("AttackerMiddleNegativeLock"),
                               *model.action_from_name("Dribble(PassShortBackLeft,StillAttackerLeft0)")));
}

TEST(SmallGame, AttackerStatesAreTheRobotAttackers) {
  EXPECT_TRUE(is_attacker_state(S("AttackerLeft1PositiveLockStill")));
  EXPECT_TRUE(is_attacker_state(S("LowSpeedAttackerMiddle")));
  EXPECT_TRUE(is_attacker_state(S("RollingAttackerRight0")));
  EXPECT_FALSE(is_attacker_state(S("OpponentAttacker")));
  EXPECT_FALSE(is_attacker_state(S("StillMidfieldMiddle")));
  EXPECT_FALSE(is_attacker_state(kOpponentGoal));
}

MdpEnvConfig small_game_config(double seconds) {
  MdpEnvConfig env = small_game_env(MdpEnvConfig::load(test::config_path("mdp_env.json")), seconds);
  env.opponent = "blocked";
  env.dribble = DribbleForm::Single;
  return env;
}

AdpAgent small_game_agent(const MdpModel& model, const MdpEnvConfig& env, std::uint64_t seed) {
  AdpAgent agent(model, AdpConfig::load(test::config_path("adp.json")), rewards_of(env), seed);
  agent.restrict_actions([&](MdpState s, MdpAction a) { return small_game_keeps(model, s, a); });
  return agent;
}

// Fig. 7.8: every episode is a pass from the opponent's defender; a pass
// the attacker does not catch is a failure, never a success
TEST(SmallGame, EveryEpisodeIsAPassFromTheOpponentDefenderAndEndsInSuccessOrFailure) {
  const MdpEnvConfig env = small_game_config(10);
  EXPECT_EQ(env.serve.mode, ServeMode::PassFromDefender);
  EXPECT_EQ(env.serve.at_rod_fraction, 0.0);
  const MdpModel model(env.dribble);
  AdpAgent agent = small_game_agent(model, env, 1);
  MdpEnv e(env);
  int caught = 0;
  for (std::uint64_t k = 0; k < 4; ++k) {
    SmallGameEpisode ep = play_small_game_episode(e, agent, k, false);
    EXPECT_TRUE(ep.caught || !ep.success);
    caught += ep.caught;
  }
  EXPECT_GT(caught, 0);  // the attacker gets some of the passes
  // the agent learned only what the rules allow at the attacker's kick states
  for (MdpState s : rod_states(StateSet::KickImmediatelyStart, RodRole::Attacker))
    EXPECT_EQ(agent.table().count(s, to_action(BasicAction::KickFastForward), kOpponentGoal), 0);
}

// the pass is slow (the speed class slow): nearly every one reaches a
// decision of the attacker (seed 1: 36 of 40), whose figures then have to
// catch it
TEST(SmallGame, NearlyEveryPassFromTheDefenderReachesAnAttackerDecision) {
  const MdpEnvConfig env = small_game_config(10);
  MdpEnv e(env);
  int caught = 0;
  for (std::uint64_t k = 0; k < 40; ++k) caught += is_attacker_state(MdpState{e.reset(derive_seed(1, k)).first});
  EXPECT_GE(caught, 32);
}

// "the 139 DribbleKick transitions learned before": KickFastForward from
// the attacker's KickStartStates, recorded in an earlier session of the
// small game with the ball at rest at the attacker, the same for a seed
TEST(SmallGame, TheDribbleKicksLearnedBeforeAreKickFastForwardFromTheAttackersKickStartStates) {
  const MdpEnvConfig env = small_game_at_rest_env(small_game_config(10), 10);
  EXPECT_EQ(env.serve.at_rod_fraction, 1.0);
  const AdpConfig config = AdpConfig::load(test::config_path("adp.json"));
  int episodes = 0;
  const std::vector<Transition> kicks = record_dribble_kicks(env, config, rewards_of(env), 3, 5, &episodes);
  ASSERT_EQ(kicks.size(), 3u);
  EXPECT_GT(episodes, 0);
  for (const Transition& t : kicks) {
    EXPECT_EQ(t.module, Module::DribbleKick);
    EXPECT_EQ(t.action, to_action(BasicAction::KickFastForward));
    EXPECT_TRUE(is_attacker_state(t.state));
    EXPECT_EQ(state_info(t.state).set, StateSet::KickStart);
  }
  const std::vector<Transition> again = record_dribble_kicks(env, config, rewards_of(env), 3, 5);
  for (std::size_t i = 0; i < kicks.size(); ++i) {
    EXPECT_EQ(again[i].state, kicks[i].state);
    EXPECT_EQ(again[i].next, kicks[i].next);
  }
}

// the evaluations (learning off, an env of their own) never change the
// learning run: with more passes per evaluation it learns the same
TEST(SmallGame, Fig78EvaluatesAtEveryStageWithoutChangingTheLearningRun) {
  const MdpEnvConfig env = small_game_config(10);
  const MdpModel model(env.dribble);
  Fig78Options o;
  o.episodes = 2;
  o.every = 1;
  o.passes = 1;
  o.seed = 4;
  AdpAgent a = small_game_agent(model, env, 2), b = small_game_agent(model, env, 2);
  const Fig78Run one = run_fig78(env, a, o);
  o.passes = 2;
  const Fig78Run two = run_fig78(env, b, o);
  EXPECT_EQ(one.stages, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(two.stages, one.stages);
  for (std::size_t i = 0; i < one.stages.size(); ++i) {
    EXPECT_LE(one.goals[i], one.caught[i]);
    EXPECT_LE(one.caught[i], 1);
    EXPECT_LE(two.caught[i], 2);
  }
  int ended = 0;
  for (int n : two.ends) ended += n;
  EXPECT_EQ(ended, 3 * 2);  // every evaluation pass ended somewhere
  EXPECT_EQ(one.learning_goals, two.learning_goals);
  EXPECT_EQ(one.dribbles, two.dribbles);
  for (Module m : {Module::KickImmediately, Module::DribbleKick, Module::Dribble, Module::Opponent})
    EXPECT_EQ(a.table().module_total(m), b.table().module_total(m));
}

}  // namespace
}  // namespace kicker
