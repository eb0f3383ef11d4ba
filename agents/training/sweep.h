// Sweep: systematic pretraining, module by module (`kicker train --sweep`;
// thesis §8.2: "learn the modules in isolation"). A simulator can put the
// ball exactly into any state, so instead of waiting for play to visit a
// state, the sweep places the ball in each start state in turn
// (env/gym/ball_placement.h) — every DribbleStart state (ball still or
// locked at a robot rod's figure), every KickStart state (a DribbleKick
// decision), every KickImmediately (Rolling) state, and each Opponent
// state (the ball given to that opponent rod) — and at every decision it
// chooses the least-counted applicable action (ties: the lowest action id).
// Every transition the Player emits is counted into the agent's table as
// training counts it (AdpAgent::observe). An episode plays on from a
// placement while its decisions still have pairs below their module's
// well-learned count N_e (configs/adp.json); otherwise the next start
// state that still needs counts is placed (round robin over the states).
//
// It ends when every state-action pair (row of the MdpModel) is well
// learned or given up as unreachable: a start state whose placement does
// not reach it (SweepConfig's placement limits), or a pair that does not
// end in a transition when chosen (choice limits). The reasons are kept
// (SweepReport) and written to the table's [info].
//
// Determinism: the envs play in lockstep on a thread pool; choices,
// placements and counting happen between the parallel steps in env index
// order, so the table depends on the seed and the number of envs, never on
// the threads (as the Trainer, trainer.h).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/training/play_stats.h"
#include "kicker/agents/training/trainer.h"
#include "kicker/env/gym/ball_placement.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

// configs/sweep.json
struct SweepConfig {
  BallPlacementConfig placement;
  // a start state is given up once placed placement_attempts times and
  // reached in fewer than 1 of every placements_per_reach placements
  int placement_attempts = 8;
  int placements_per_reach = 10;
  // a pair is given up once chosen choice_attempts times and counted in
  // fewer than 1 of every choices_per_count choices
  int choice_attempts = 8;
  int choices_per_count = 5;
  // an episode from a placement plays on from a decision only while it has
  // played less than follow_seconds, and is cut off (truncated) after
  // episode_seconds (s): a ball the opponent keeps teaches little. A choice
  // cut off is not held against its pair, unless it is cut off
  // choice_attempts times
  double follow_seconds = 10;
  double episode_seconds = 20;
  double max_sim_hours = 20;  // the sweep stops here whatever is left (h)

  static SweepConfig load(const std::filesystem::path& file, const TableConfig& table);
};

struct SweepOptions {
  int envs = 8;      // played in lockstep
  int threads = 2;
  std::uint64_t seed = 1;
};

// a state-action pair the sweep could not bring to N_e, and why
struct UnreachablePair {
  MdpState state;
  MdpAction action;
  std::string reason;
};

struct SweepReport {
  struct ModuleRows {
    int rows = 0;          // the model's pairs of the module
    int well_learned = 0;  // at N_e
    int unreachable = 0;   // given up
  };
  std::array<ModuleRows, kNumModules> modules{};
  std::vector<UnreachablePair> unreachable;  // by row
  bool complete = false;  // every pair well learned or given up (not stopped early)
  std::int64_t placements = 0, decisions = 0;
  PlayStats stats;  // the sweep's play (transitions by module, sim time, goals)

  int reachable() const;      // pairs not given up
  int well_learned() const;
  // [info] keys "sweep.*"
  std::map<std::string, std::string> to_info(const MdpModel& model) const;
};

// the least-counted applicable action of `state` (ties: the lowest id),
// among the rows `open` allows if any of them applies, else among all
// applicable rows; `open` is indexed by row (empty: every row)
MdpAction least_counted(const TransitionTable& table, MdpState state, const ActionMask& mask,
                        const std::vector<std::uint8_t>& open = {});

class Sweep {
 public:
  Sweep(const MdpEnvConfig& env, const AdpConfig& adp, const SweepConfig& config, const SweepOptions& options);
  ~Sweep();

  // rounds until done(); `on_round` after each (progress), false stops
  void run(const std::function<bool(const Sweep&)>& on_round = {});
  // one lockstep round: every env places or decides once
  void play_round();
  bool done() const;

  // pairs not given up, and those at N_e
  int reachable_rows() const;
  int well_learned_rows() const;
  const AdpAgent& agent() const { return *agent_; }
  const MdpModel& model() const { return model_; }
  const PlayStats& stats() const { return report_.stats; }
  SweepReport report() const;
  // the table: the counts, and in [info] the sweep's report and the
  // Trainer's provenance keys (trainer.*, zero rounds, empty stats), so
  // that Trainer::resume continues from it (trainer_options: the Trainer
  // that goes on)
  TableData table(const TrainOptions& trainer_options) const;

 private:
  struct Slot;
  bool row_open(int row) const;       // below N_e and not given up
  bool unreachable(int row) const;    // given up and below N_e
  bool state_open(MdpState s) const;  // has an open row
  void give_up_state(MdpState s, const std::string& reason);
  void give_up_row(int row, const std::string& reason);
  std::optional<MdpState> next_target();
  void review_state(MdpState s);
  void review_row(int row);
  void count(const std::vector<Transition>& ts);

  MdpEnvConfig env_config_;
  SweepConfig config_;
  SweepOptions options_;
  MdpModel model_;
  std::unique_ptr<AdpAgent> agent_;
  std::vector<std::unique_ptr<MdpEnv>> envs_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<Slot> slots_;

  std::vector<std::uint8_t> given_up_;           // by row
  std::vector<std::string> reason_;              // by row
  std::vector<std::int64_t> chosen_;             // by row
  std::vector<std::int64_t> cut_off_;            // by row: choices truncated by episode_seconds
  std::array<std::int64_t, kNumMdpStates> placed_{}, reached_{};
  std::vector<int> missed_into_;                 // [target × kNumMdpStates + first decision]
  int cursor_ = 0;                               // round robin over the start states
  SweepReport report_;
};

}  // namespace kicker
