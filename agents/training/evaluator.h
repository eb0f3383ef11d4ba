// evaluate(): plays N MdpEnv games with a selector and counts what happened
// (SPEC §8, thesis Table 7.3). A game is one episode: from the serve to a
// goal or the time limit. Game g is seeded by (seed, g) and gets a selector
// of its own from the factory, so games are independent and spread over
// threads, and the totals (merged in game order) never depend on thread
// timing (each game has a fresh env: an opponent's memory never leaks
// between independent games). A learning selector that carries over from
// game to game (shared) plays all games in order on one env, so a scripted
// opponent remembers too, as one player over a match of several goals
// (unless `fresh_envs`: the selector alone carries over, each game meeting
// the opponent as an independent game does).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "kicker/agents/training/play_stats.h"
#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

struct EvalOptions {
  int games = 10;
  std::uint64_t seed = 1;
  int threads = 2;
  int players = 0;     // scripted opponent: game g meets player g mod players (0: nominal)
  bool shared = false; // one selector for all games, played in order (learning); threads ignored
  bool fresh_envs = false;  // shared: a fresh env per game all the same (the opponent remembers nothing)
  // called before game g with its selector (a learning agent meets a new player)
  std::function<void(Selector&, int game)> before_game;
};

// a selector for game g, seeded with `seed`
using SelectorFactory = std::function<std::unique_ptr<Selector>(int game, std::uint64_t seed)>;

// `on_game(done)` is called after each finished game with the number done
// (under a lock when threads > 1)
PlayStats evaluate(const MdpEnvConfig& env, const SelectorFactory& make, const EvalOptions& options,
                   const std::function<void(int)>& on_game = {});

// the independent games `games` (not shared), over threads: their stats in
// the order of `games`; evaluate() merges these for every game in order,
// and an MPI run splits the games over ranks (mpi/mpi_evaluate.h)
std::vector<PlayStats> play_games(const MdpEnvConfig& env, const SelectorFactory& make, const EvalOptions& options,
                                  const std::vector<int>& games, const std::function<void(int)>& on_game = {});

// plays one game on `env` with `selector` into `stats`; a new player first if players > 0
void play_game(MdpEnv& env, Selector& selector, std::uint64_t seed, int player, PlayStats& stats);

}  // namespace kicker
