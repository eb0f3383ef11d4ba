// Table 7.3's measure in its own setting (thesis §7.2, "the last game"):
// games played in order on one env until the robot has scored a number of
// goals (the thesis: 10), counting the simulated time and the kicks that
// took. A learning selector (the ADP agent) learns on from game to game.
#pragma once

#include <cstdint>
#include <functional>

#include "kicker/agents/training/play_stats.h"
#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

struct ScoreOptions {
  int goals = 10;                  // play until the robot has scored this many...
  double max_sim_seconds = 10800;  // ...or this much play has passed (s)
  std::uint64_t seed = 1;          // game g is reset with derive_seed(seed, g)
};

// plays games (each from its serve to a goal or the time limit) with
// `selector` on `env` in order; `after_game(stats)` after each game.
// stats.seconds_to_score_10() and kicks_to_score_10() are Table 7.3's
// figures (exact when `goals` is 10 and they were scored; otherwise the
// rate so far, scaled to 10)
PlayStats play_until_goals(MdpEnv& env, Selector& selector, const ScoreOptions& options,
                           const std::function<void(const PlayStats&)>& after_game = {});

}  // namespace kicker
