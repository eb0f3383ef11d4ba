// A change of player (thesis §5.3.2, the Dynamic model's experiment the
// thesis did not get to, §7.2): a learning agent plays a chain of scripted
// players, a stranger every K games, and the goal share of the games after
// each change tells how fast it adapts. "Different means that the opponent
// is changing all the time ... The policy which was good for the first
// player may become very bad for the second": the Dynamic weighting gives
// the recent transitions more weight and, with each new player, lets the
// kick states try their best four kicks of the Blocked model; the Blocked
// weighting counts every transition alike.
//
// A chain starts from a table's agent (learning on, planning before every
// choice) on one env, so a scripted opponent of the Dynamic model
// remembers the robot over a player's games. Player p of chain k is
// scripted player (k·(changes+1) + p): every player is a stranger, drawn
// from the opponent profile's skill ranges. Before each player's first
// game the agent hears new_player(). Game g of the chain is seeded by
// (seed, k, g), so a chain plays the same players and serves whatever the
// weighting: Dynamic and Blocked are compared on the same seeds.
//
// The first player is the warm-up; the changes are to players 1..changes.
// The pre-change share is the goal share over the last half of each
// player's games before a change (the robot has met that player for a
// while); the share at game j after a change pools game j of every change
// of every chain. A game with no goal (the time limit) counts in neither.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/training/intervals.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

struct PlayerChangeOptions {
  int games_per_player = 10;  // K: a change of player every K games
  int changes = 20;           // per chain; a chain meets changes + 1 players
  int chains = 1;             // independent chains from the same table
  std::uint64_t seed = 1;
};

// one chain's games in order: +1 the robot scored, -1 the opponent, 0 the time limit
using ChainGames = std::vector<int>;

// plays chain `chain` with a copy of `start` (its weighting as set);
// `on_game` (if set) after every game. Throws std::invalid_argument if the
// env's opponent is not a scripted one (it has no players).
ChainGames play_player_chain(const MdpEnvConfig& env, const AdpAgent& start, const PlayerChangeOptions& options,
                             int chain, const std::function<void()>& on_game = {});

struct Share {
  int won = 0, decided = 0;  // games the robot scored in; games with a goal
  double share() const { return decided > 0 ? static_cast<double>(won) / decided : 0.0; }
  Interval interval() const { return wilson_interval(won, decided); }
  void add(int outcome) {
    if (outcome != 0) ++decided;
    if (outcome > 0) ++won;
  }
};

struct PlayerChangeSummary {
  std::vector<Share> after;  // per game index after a change (0: the new player's first game)
  Share pre;                 // the last half of each player's games before a change
  Share all_after;           // every game after a change
  // the games after a change until the share is back: one past the last
  // game j whose share's 95 % interval lies wholly below the pre-change
  // share's (the last game clearly worse than before the change); 0: no
  // game after a change was; K: the last one still was
  int recovery_games = 0;
};

// pools the chains' games (each of (changes + 1) · K games)
PlayerChangeSummary summarize_player_changes(const std::vector<ChainGames>& chains, const PlayerChangeOptions& options);

}  // namespace kicker
