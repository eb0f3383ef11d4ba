// Distributed: the MPI run a `kicker` command is part of (`mpirun -n K
// kicker train|eval ...`, agents/training/mpi/). join() is null when this
// process was not started by an MPI launcher, or the build has no MPI: the
// command then runs as one process, as it always can. Rank 0 does what the
// command does alone (the agent, the files, the output); the other ranks
// play envs or games for it and write nothing.
#pragma once

#include <memory>

#include "kicker/agents/training/evaluator.h"
#include "kicker/agents/training/round_envs.h"
#include "kicker/agents/training/trainer.h"

namespace kicker::cli {

class Distributed {
 public:
  static std::unique_ptr<Distributed> join();
  virtual ~Distributed() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // rank 0: the rounds' envs spread over the ranks (for the Trainer)
  virtual std::unique_ptr<RoundEnvs> round_envs(const MdpEnvConfig& env, const TrainOptions& o) = 0;
  // other ranks: play this rank's envs until rank 0's RoundEnvs is gone
  // (an error ends the whole run: MPI_Abort)
  virtual void serve_round_envs(const MdpEnvConfig& env, const TrainOptions& o) = 0;
  // every rank: evaluate() with the games spread over the ranks; the
  // totals on rank 0, nothing on the others (on_game counts this rank's games)
  virtual PlayStats evaluate(const MdpEnvConfig& env, const SelectorFactory& make, const EvalOptions& o,
                             const std::function<void(int)>& on_game) = 0;
  // the games rank 0 plays of `games`
  int own_games(int games) const { return (games - rank() + size() - 1) / size(); }
};

}  // namespace kicker::cli
