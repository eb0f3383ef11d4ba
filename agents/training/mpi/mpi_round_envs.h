// The Trainer's rounds across MPI ranks (`mpirun -n K kicker train ...`):
// env k of a round plays on rank k mod K, each rank stepping its envs on
// its own threads; rank 0 holds the agent (trainer.h) and plays its share
// of envs too. At every lockstep decision rank 0 sends each rank one
// message with the actions of its envs and receives one message back with
// all their reports (results, transitions, the next episode's start), so
// transitions travel in batches, one message per rank and decision round,
// never one per decision. Reports cross as exact bytes (wire.h): the table
// is the one of a single process with the same seed and envs, bit for bit,
// for any K and any thread count.
//
//   rank 0:  Trainer t(env, adp, o, std::make_unique<MpiRoundEnvs>(comm, env, o));
//   others:  serve_round_envs(comm, env, o);  // until rank 0's MpiRoundEnvs is destroyed
#pragma once

#include <vector>

#include "kicker/agents/training/mpi/mpi_world.h"
#include "kicker/agents/training/round_envs.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/agents/training/wire.h"

namespace kicker {

// the envs of this communicator's rank: env k lives on rank k mod size
std::vector<int> envs_of_rank(int envs, int rank, int size);

class MpiRoundEnvs : public RoundEnvs {
 public:
  // on rank 0 of `comm`; the other ranks run serve_round_envs with the same env and options
  MpiRoundEnvs(const MpiComm& comm, const MdpEnvConfig& env, const TrainOptions& options, const MpiWait& wait = {});
  ~MpiRoundEnvs() override;  // tells the other ranks to stop serving
  int size() const override { return static_cast<int>(reports_.size()); }
  const std::vector<EnvReport>& begin(int round, std::uint64_t round_seed) override;
  const std::vector<EnvReport>& step(std::span<const int> envs, std::span<const int> actions) override;
  const RoundEnvCosts& costs() const override { return costs_; }

 private:
  // sends `commands_[r]` to each rank r with a flag set, plays own() here, reads the replies
  template <class Own>
  void exchange(const std::vector<char>& sent, Own&& own);

  MpiComm comm_;
  MdpEnvConfig env_config_;
  std::vector<MdpEnvConfig> own_;  // TrainOptions::env_configs
  MpiWait wait_;
  std::vector<RoundEnv> mine_;  // rank 0's envs
  std::vector<EnvReport> reports_;
  ThreadPool pool_;
  std::vector<WireWriter> commands_;
  std::vector<char> reply_;
  RoundEnvCosts costs_;
};

// the loop of a rank other than 0: plays its envs as rank 0 asks, until told to stop
void serve_round_envs(const MpiComm& comm, const MdpEnvConfig& env, const TrainOptions& options, const MpiWait& wait = {});

}  // namespace kicker
