// The small game (thesis §7.2): its action rules, and episodes that start
// at the attacker and end as a success or a failure.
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

TEST(SmallGame, EpisodesStartAtTheAttackerAndEndInSuccessOrFailure) {
  MdpEnvConfig env = small_game_env(MdpEnvConfig::load(test::config_path("mdp_env.json")), 20);
  env.opponent = "blocked";
  MdpModel model(env.dribble);
  AdpAgent agent(model, AdpConfig::load(test::config_path("adp.json")), rewards_of(env), 1);
  agent.restrict_actions([&](MdpState s, MdpAction a) { return small_game_keeps(model, s, a); });
  MdpEnv e(env);
  SmallGameRun run = play_small_game(e, agent, 6, 3);
  ASSERT_EQ(run.success.size(), 6u);
  for (int x : run.success) EXPECT_TRUE(x == 0 || x == 1);
  // the agent learned only what the rules allow at the attacker's kick states
  for (MdpState s : rod_states(StateSet::KickImmediatelyStart, RodRole::Attacker))
    EXPECT_EQ(agent.table().count(s, to_action(BasicAction::KickFastForward), kOpponentGoal), 0);
}

}  // namespace
}  // namespace kicker
