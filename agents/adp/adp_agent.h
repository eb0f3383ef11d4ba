// AdpAgent: Adaptive Dynamic Programming for StarKick (thesis Fig. 4.4,
// §5.3, §6.3; SPEC §6), a Selector for the Player. It counts every
// transition the Player emits (credited ones included: the learning
// accelerations of §6.3.4), normalizes the counts with the exploration
// function and the opponent model's weighting, and keeps a policy by
// policy iteration. At a decision point it plays the policy's action among
// those the mask allows (or, with probability ε, a random one).
//
// Planning is Dyna-style: observe() only counts; plan(budget) renormalizes
// the changed rows and iterates within the budget, resuming next call. With
// plan_before_choose (the simulator's default) choose() first plans to
// convergence, so a training run does not depend on wall-clock time.
//
// Dynamic model, curiosity (§5.3.2): "trying a maximum of four kick
// actions on a stranger, ordered by their utilities learned in the Blocked
// model". new_player() ranks each kick start state's actions by their
// Blocked-model Q (plain counts, solved to convergence) and lets the
// Dynamic policy choose only among the best curiosity_kicks of them; the
// recent lists empty, so the stranger's own results start weighing in.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/agents/adp/normalized_model.h"
#include "kicker/agents/adp/policy_iteration.h"
#include "kicker/agents/adp/transition_table.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

class AdpAgent final : public Selector {
 public:
  // model: outlives the agent
  AdpAgent(const MdpModel& model, const AdpConfig& config, Rewards rewards, std::uint64_t seed);

  // ---- Selector
  MdpAction choose(MdpState state, const ActionMask& mask) override;
  void observe(const Transition& t) override;

  // ---- planning
  // bounded work; true once the policy is converged for the current counts
  bool plan(const PlanBudget& budget);
  // to convergence ("Iterate Offline")
  SolveStats iterate_offline();
  bool converged() const { return solver_.converged() && table_.dirty_rows().empty(); }
  void set_plan_before_choose(bool on) { plan_before_choose_ = on; }
  // off: observe() ignores transitions (evaluating a fixed table)
  void set_learning(bool on) { learning_ = on; }
  // starts planning afresh (utilities = rewards, first actions), so that a
  // run resumed from a saved table plans exactly as the uninterrupted one
  void reset_planner();
  // the ε-exploration's random numbers
  void reseed(std::uint64_t seed) { rng_.seed(seed); }

  // ---- restricting the actions (the thesis's small game, §7.2)
  // only rows whose (state, action) satisfy `keep` may be chosen, by the
  // policy, the fallback and ε-exploration; states left with no allowed
  // action keep all of theirs
  void restrict_actions(const std::function<bool(MdpState, MdpAction)>& keep);

  // ---- the opponent model
  // a new opponent: recent lists cleared; Dynamic: the curiosity ranking
  // from the Blocked model
  void new_player();
  void set_weighting(Weighting w);

  // ---- inspection
  const MdpModel& model() const { return *model_; }
  const AdpConfig& config() const { return config_; }
  const Rewards& rewards() const { return rewards_; }
  const TransitionTable& table() const { return table_; }
  // loading replaces the counts; the policy is recomputed by planning
  TransitionTable& mutable_table() { return table_; }
  const NormalizedModel& normalized() const { return normalized_; }
  double utility(MdpState s) const { return solver_.utility(s); }
  double q(MdpState s, MdpAction a) const;
  // the policy's action; nullopt for goal states
  std::optional<MdpAction> policy(MdpState s) const;
  // the row may be chosen (false: excluded by the curiosity limit)
  bool allowed(int row) const { return allowed_[row] != 0; }
  std::int64_t rejected_transitions() const { return rejected_; }

 private:
  MdpAction row_action(int row) const;
  void refresh();  // dirty rows → normalized model, solver invalidated
  const std::vector<std::uint8_t>* allowed_rows() const;

  const MdpModel* model_;
  AdpConfig config_;
  Rewards rewards_;
  TransitionTable table_;
  NormalizedModel normalized_;
  PolicyIteration solver_;
  void combine_allowed();

  std::vector<std::uint8_t> allowed_;  // num_rows: restricted_ and the curiosity limit
  std::vector<std::uint8_t> restricted_, curious_;  // num_rows
  bool curiosity_ = false;             // allowed_ restricts
  bool plan_before_choose_ = true;
  bool learning_ = true;
  std::mt19937_64 rng_;
  std::int64_t rejected_ = 0;
};

}  // namespace kicker
