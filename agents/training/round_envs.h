// RoundEnvs: the envs of the Trainer's rounds (trainer.h), played wherever
// they live — on this process's threads (LocalRoundEnvs) or spread over MPI
// ranks (agents/training/mpi/). The agent stays with the Trainer: it
// chooses for every waiting env in index order, hands the actions to
// step(), and counts what comes back in index order; an env never sees the
// agent, so where and on which thread it plays cannot change the table.
//
// RoundEnv is one env's side of a round, the same code wherever it runs:
// built afresh for the round, episodes seeded by (round seed, env,
// episode), a new scripted player per env and round when asked, a new
// episode served after each goal, and the round's time checked after every
// step (a step that passes it is dropped, as the Trainer always did).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/gym/vector_env.h"

namespace kicker {

// what the envs of a round need to know (TrainOptions' part of it)
struct RoundSpec {
  int envs = 1;
  double round_seconds = 120;  // simulated seconds per env per round
  int players = 0;             // a new scripted player per env and round (0: nominal)
};

// what one env reports after beginning a round or after a step
struct EnvReport {
  bool over = false;     // the step passed the round's time: dropped, the env is done
  MdpStepResult step;    // the step's result (unless over, or at the round's start)
  bool served = false;   // a new episode started (at the round's start, or after the step ended one)
  int state = 0;         // its first decision point (served)
  MdpInfo info;          // its info (served)
  // the storage the two action masks view (an env's own mask changes with
  // its next step or reset)
  std::vector<std::uint64_t> step_mask, served_mask;

  // copies each mask into its own storage and points it there
  void own_masks();
  // points the masks at the storage again (after a copy of the report)
  void repoint_masks();
};

// env k's config: own[k % own.size()], or shared when own is empty
const MdpEnvConfig& env_config_of(const MdpEnvConfig& shared, const std::vector<MdpEnvConfig>& own, int k);

class RoundEnv {
 public:
  RoundEnv(const MdpEnvConfig& env, const RoundSpec& spec, int index);
  // a fresh env for round `round` (seeded by round_seed), its first episode served
  void begin(int round, std::uint64_t round_seed, EnvReport& out);
  // one decision
  void step(int action, EnvReport& out);
  int index() const { return index_; }

 private:
  void serve(EnvReport& out);

  const MdpEnvConfig* env_config_;
  RoundSpec spec_;
  int index_;
  std::unique_ptr<MdpEnv> env_;
  int round_ = 0;
  std::uint64_t round_seed_ = 0;
  int episode_ = 0;
  double played_ = 0;  // sim seconds of the round's finished episodes
};

// time spent by the envs' side of one exchange, for the scaling figures
struct RoundEnvCosts {
  std::int64_t exchanges = 0;  // begin() and step() calls
  double exchange_seconds = 0; // wall time inside begin() and step()
  double slowest_seconds = 0;  // per exchange, the slowest process's env work, summed
  double work_seconds = 0;     // every process's env work, summed
  // the same in CPU seconds of the processes (what a loaded machine
  // disturbs much less than wall time): the slowest process's per exchange
  // and every process's, summed
  double slowest_cpu_seconds = 0, work_cpu_seconds = 0;
};

// this process's CPU time (s), for RoundEnvCosts
double process_cpu_seconds();

class RoundEnvs {
 public:
  virtual ~RoundEnvs() = default;
  virtual int size() const = 0;
  // fresh envs for round `round`, every one's first episode served
  // (reports indexed by env)
  virtual const std::vector<EnvReport>& begin(int round, std::uint64_t round_seed) = 0;
  // one decision of each env in `envs` (ascending), actions[j] for envs[j];
  // the reports of those envs are replaced, the others left as they were
  virtual const std::vector<EnvReport>& step(std::span<const int> envs, std::span<const int> actions) = 0;
  virtual const RoundEnvCosts& costs() const = 0;
};

// every env on this process, stepped on a thread pool
class LocalRoundEnvs : public RoundEnvs {
 public:
  // own: env k plays own[k % own.size()] (TrainOptions::env_configs); empty: every env plays env
  LocalRoundEnvs(const MdpEnvConfig& env, const RoundSpec& spec, int threads, std::vector<MdpEnvConfig> own = {});
  int size() const override { return static_cast<int>(envs_.size()); }
  const std::vector<EnvReport>& begin(int round, std::uint64_t round_seed) override;
  const std::vector<EnvReport>& step(std::span<const int> envs, std::span<const int> actions) override;
  const RoundEnvCosts& costs() const override { return costs_; }

 private:
  MdpEnvConfig env_config_;
  std::vector<MdpEnvConfig> own_;
  std::vector<RoundEnv> envs_;
  std::vector<EnvReport> reports_;
  ThreadPool pool_;
  RoundEnvCosts costs_;
};

}  // namespace kicker
