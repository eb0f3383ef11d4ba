// Trainer: pretraining the ADP agent in simulation (SPEC §6, §8; the
// thesis's 40 hours of real games, replayed). One agent learns from
// `envs` MdpEnvs played in lockstep: at every round of decisions the agent
// chooses for each waiting env in index order, the envs play on in
// parallel, and their transitions are counted in index order — so the
// table depends on the seed and the number of envs, never on thread
// timing.
//
// Rounds. Training proceeds in rounds: in round r every env, built afresh,
// plays round_seconds of simulated time from episodes seeded by (seed, r,
// env), serving again after each goal; what is in flight when the time is
// up is dropped. After every round the table can be saved (a checkpoint):
// counts, recent lists, the round number and the totals, and the planner
// restarts from scratch each round, so a run resumed from a checkpoint is
// bit for bit the run that was not interrupted.
//
// Where the envs play: on this process's threads by default, or wherever a
// RoundEnvs given to the constructor puts them (round_envs.h; MPI ranks,
// agents/training/mpi/): the agent chooses and counts here in env order
// either way, so the table is the same bit for bit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/play_stats.h"
#include "kicker/agents/training/round_envs.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

struct TrainOptions {
  std::int64_t transitions = 0;  // stop after the round that records this many (0: no limit)
  double sim_hours = 0;          // or that plays this much (0: no limit)
  int envs = 2;                  // played in lockstep
  int threads = 2;
  std::uint64_t seed = 1;
  double round_seconds = 120;    // simulated seconds per env per round
  int players = 0;               // scripted opponent: a new player per env and round (0: nominal)
  // domain randomization (kicker train --randomize): env k plays the table
  // env_configs[k % size] (empty: every env plays the Trainer's env)
  std::vector<MdpEnvConfig> env_configs;
};

// the rewards the agent plans with: the env's
Rewards rewards_of(const MdpEnvConfig& env);
// what the round's envs need of the options
RoundSpec round_spec(const TrainOptions& options);

class Trainer {
 public:
  // envs: where the rounds' envs play (null: LocalRoundEnvs on
  // options.threads threads); it must hold options.envs envs
  Trainer(const MdpEnvConfig& env, const AdpConfig& adp, const TrainOptions& options,
          std::unique_ptr<RoundEnvs> envs = nullptr);
  ~Trainer();

  // continues a checkpoint: its counts, rounds and totals; the options must
  // match those it was trained with (std::invalid_argument naming them).
  // Its "sweep.*" [info] (a table pretrained by the sweep, sweep.h) is
  // carried into table().
  void resume(const TableData& checkpoint);

  // plays round after round until a target is reached; after each round
  // `on_round` is called (checkpoints, progress); returning false stops
  void run(const std::function<bool(const Trainer&)>& on_round = {});
  // one round
  void play_round();

  bool done() const;
  // new stopping targets (as TrainOptions::transitions, sim_hours): a
  // run continues where it stands, bit for bit as one run to the new target
  void set_targets(std::int64_t transitions, double sim_hours) {
    options_.transitions = transitions;
    options_.sim_hours = sim_hours;
  }
  // Fig. 7.7: after each round, the Dribble transitions recorded so far and
  // the fraction of Dribble state-action pairs that are well learned
  struct CurvePoint {
    std::int64_t dribbles = 0;
    double well_learned = 0;
  };
  const std::vector<CurvePoint>& curve() const { return curve_; }
  int rounds() const { return rounds_; }
  const PlayStats& stats() const { return stats_; }
  const AdpAgent& agent() const { return *agent_; }
  const MdpModel& model() const { return model_; }
  const TrainOptions& options() const { return options_; }
  const RoundEnvs& envs() const { return *envs_; }
  // wall time of the agent's part of the rounds (choosing and counting, s)
  double agent_seconds() const { return agent_seconds_; }
  // the table to save: counts, configs and provenance in [info]
  TableData table() const;

 private:
  MdpEnvConfig env_config_;
  TrainOptions options_;
  MdpModel model_;
  std::unique_ptr<AdpAgent> agent_;
  std::unique_ptr<RoundEnvs> envs_;
  int rounds_ = 0;
  double agent_seconds_ = 0;
  PlayStats stats_;
  std::vector<CurvePoint> curve_;
  std::map<std::string, std::string> carried_;  // the checkpoint's sweep.* info
};

// the learning curve as stored in [info] "curve.dribble", and back
std::string format_curve(const std::vector<Trainer::CurvePoint>& curve);
std::vector<Trainer::CurvePoint> parse_curve(const std::string& text);

}  // namespace kicker
