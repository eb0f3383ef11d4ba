// evaluate() across MPI ranks (`mpirun -n K kicker eval ...`): independent
// game g plays on rank g mod K (on that rank's threads), and rank 0 merges
// every game's stats in game order, so the totals are those of one process,
// bit for bit. Every rank calls it with the same arguments. A shared
// (learning) evaluation plays its games in order on rank 0 alone.
#pragma once

#include "kicker/agents/training/evaluator.h"
#include "kicker/agents/training/mpi/mpi_world.h"

namespace kicker {

// the games of rank `rank`
std::vector<int> games_of_rank(int games, int rank, int size);

// rank 0: the totals of every game; other ranks: an empty PlayStats.
// on_game(done) counts this rank's own games
PlayStats evaluate_distributed(const MpiComm& comm, const MdpEnvConfig& env, const SelectorFactory& make,
                               const EvalOptions& options, const std::function<void(int)>& on_game = {},
                               const MpiWait& wait = {});

}  // namespace kicker
