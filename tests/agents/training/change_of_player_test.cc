// A change of player (thesis §5.3.2): the Wilson interval, how the games of
// a chain are pooled into the shares before and after a change and the
// games to recover, and a chain that meets a new scripted player every K
// games.
#include "kicker/agents/training/change_of_player.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/opponents/scripted_opponent.h"

namespace kicker {
namespace {

TEST(Wilson, MatchesTheScoreIntervalAndStaysInsideZeroAndOne) {
  const Interval a = wilson_interval(8, 10);  // the textbook example: [0.490, 0.943]
  EXPECT_NEAR(a.lo, 0.4902, 1e-3);
  EXPECT_NEAR(a.hi, 0.9433, 1e-3);
  const Interval none = wilson_interval(0, 20), all = wilson_interval(20, 20);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_GT(none.hi, 0.1);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_LT(all.lo, 0.9);
  EXPECT_TRUE(wilson_interval(400, 1000).contains(0.4));
  EXPECT_FALSE(wilson_interval(400, 1000).overlaps(wilson_interval(500, 1000)));
}

// K = 4, 2 changes: players 0, 1, 2. Before a change: the last two games
// of players 0 and 1; after it: game j of players 1 and 2
TEST(PlayerChanges, PoolsGameJOfEveryChangeAndTheLastHalfBeforeIt) {
  PlayerChangeOptions o;
  o.games_per_player = 4;
  o.changes = 2;
  const ChainGames a{-1, -1, 1, 1, /*player 1*/ -1, 1, 1, 1, /*player 2*/ -1, -1, 1, 1};
  const ChainGames b{1, 1, 1, 1, /*player 1*/ -1, 0, 1, 1, /*player 2*/ 1, -1, 1, 1};
  const PlayerChangeSummary s = summarize_player_changes({a, b}, o);
  EXPECT_EQ(s.pre.decided, 8);
  EXPECT_EQ(s.pre.won, 8);
  ASSERT_EQ(s.after.size(), 4u);
  EXPECT_EQ(s.after[0].won, 1);
  EXPECT_EQ(s.after[0].decided, 4);
  EXPECT_EQ(s.after[1].won, 1);
  EXPECT_EQ(s.after[1].decided, 3);  // a time limit counts in neither
  EXPECT_EQ(s.after[2].won, 4);
  EXPECT_EQ(s.after[3].won, 4);
  EXPECT_EQ(s.all_after.won, 10);
  EXPECT_EQ(s.all_after.decided, 15);
  // pre: 8 of 8 (from 0.68); game 1 (1 of 4, up to 0.70) and game 2 (1 of
  // 3, up to 0.79) are worse, but not clearly with so few games
  EXPECT_EQ(s.recovery_games, 0);
  EXPECT_THROW(summarize_player_changes({ChainGames{1, 1}}, o), std::invalid_argument);
}

// recovery counts only games significantly below the pre-change share
TEST(PlayerChanges, RecoveryIsOnePastTheLastGameSignificantlyBelowThePreChangeShare) {
  PlayerChangeOptions o;
  o.games_per_player = 4;
  o.changes = 20;
  auto chain = [&](std::vector<int> first, std::vector<int> later) {
    ChainGames g = first;
    for (int p = 1; p <= o.changes; ++p) g.insert(g.end(), later.begin(), later.end());
    return g;
  };
  // before: 40 of 40; games 1 and 2 after: 0 of 20, games 3 and 4: 20 of 20
  EXPECT_EQ(summarize_player_changes({chain({1, 1, 1, 1}, {-1, -1, 1, 1})}, o).recovery_games, 2);
  // before: 21 of 40 (0.37-0.67); game 3 after: 0 of 20 (up to 0.16)
  EXPECT_EQ(summarize_player_changes({chain({1, 1, 1, 1}, {1, 1, -1, 1})}, o).recovery_games, 3);
  EXPECT_EQ(summarize_player_changes({chain({1, 1, 1, 1}, {1, 1, 1, 1})}, o).recovery_games, 0);
  // one change, one game each: nothing is significant
  o.games_per_player = 1;
  o.changes = 1;
  EXPECT_EQ(summarize_player_changes({ChainGames{1, -1}}, o).recovery_games, 0);
}

// a chain plays (changes + 1) · K games, the same ones for a seed
TEST(PlayerChanges, AChainPlaysEveryPlayersGamesTheSameForASeed) {
  MdpEnvConfig env = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  env.opponent = "dynamic";
  env.episode_seconds = 20;
  const MdpModel model(env.dribble);
  const AdpAgent start(model, AdpConfig::load(test::config_path("adp.json")), rewards_of(env), 1);
  PlayerChangeOptions o;
  o.games_per_player = 1;
  o.changes = 1;
  o.seed = 3;
  int games = 0;
  const ChainGames one = play_player_chain(env, start, o, 0, [&] { ++games; });
  EXPECT_EQ(one.size(), 2u);
  EXPECT_EQ(games, 2);
  for (int g : one) EXPECT_TRUE(g == -1 || g == 0 || g == 1);
  EXPECT_EQ(play_player_chain(env, start, o, 0), one);
  env.opponent = "tracker";  // not scripted: no players
  EXPECT_THROW(play_player_chain(env, start, o, 0), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
