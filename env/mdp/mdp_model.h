// MdpModel: the constant description of the StarKick MDP for one form of
// DribbleActions (thesis §5.1, Fig. 5.10; SPEC §5) — the actions and their
// names, which actions apply in each state (list and mask), the possible
// end states of every (state, action) pair, and the modules' start, action
// and end sets with their transition counts. Like mjModel it is built once
// (dense vectors, CSR rows) and never changes; every query is a lookup
// without allocation. Episode data (counts, values, the current state)
// lives elsewhere and indexes into it.
//
// Rows. A (state, action) pair with an applicable action is a row, rows
// are ordered by state and then action id, so a learner can lay out its
// table N(s, a, s') as one CSR matrix: row(s, a) and end_states(s, a) are
// its row index and column pattern (sorted by state id).
//
// Transition counts (transition_count()). Two numbers per module:
//   potential  — the thesis's convention (Fig. 5.10, Table 7.2): start
//                states × actions per start × end states per action, with
//                every rod counted as a 5-region rod and all 8 PassActions
//                in every DribbleStart state: Combined 90 × 10 × 28 = 25,200
//                (the thesis's 90 × 10 × 3 = 2,700 counts Success and the
//                two Looses; a stalled dribble ends Stopped, mdp_module.h),
//                Single 90 × 80 × 28 = 201,600, TargetList 90 × 8 × Σ over
//                a rod's 30 lists (|list| + 2 + 25) = 633,600;
//                KickImmediately 18 × 2 × 113, DribbleKick 36 × 6 × 113,
//                Opponent 3 × 1 × 113.
//   applicable — the exact number of (s, a, s') triples of this model: the
//                goalkeeper's 6 targets and 15 DribbleStartStates, and the
//                pass_applies() rule (mdp_action.h).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/mdp/mdp_module.h"
#include "kicker/env/mdp/mdp_state.h"

namespace kicker {

struct ActionInfo {
  ActionKind kind = ActionKind::Kick;
  std::optional<BasicAction> basic;  // the action itself; a dribble's PassAction (Single, TargetList)
  std::optional<RodRole> rod;        // a dribble's rod (its targets' and start states')
  int first_target = 0;              // a dribble's targets: MdpModel::dribble_targets()
  int num_targets = 0;
};

struct TransitionCount {
  Module module = Module::Opponent;
  int start_states = 0;         // size of the start set
  int actions_per_start = 0;    // nominal (see the header comment)
  int ends_per_action = 0;      // nominal; 0 when it varies with the action (TargetList)
  std::int64_t potential = 0;   // the thesis's convention
  std::int64_t applicable = 0;  // Σ over rows of this module of |end_states(s, a)|
  std::string formula;          // "90 × 10 × 3"
  std::string counted;          // what each factor is
};

class MdpModel {
 public:
  explicit MdpModel(DribbleForm form = DribbleForm::Combined);

  DribbleForm form() const { return form_; }
  int num_states() const { return kNumMdpStates; }
  int num_actions() const { return static_cast<int>(actions_.size()); }

  // ---- actions
  bool valid(MdpAction a) const { return a.id >= 0 && a.id < num_actions(); }
  std::string_view action_name(MdpAction a) const { return action_names_[a.id]; }
  std::optional<MdpAction> action_from_name(std::string_view name) const;
  const ActionInfo& action_info(MdpAction a) const { return actions_[a.id]; }
  // a dribble's Target (Combined, Single) or TargetList; empty otherwise
  std::span<const MdpState> dribble_targets(MdpAction a) const;
  // all actions in id order, and the DribbleActions of this form
  std::span<const MdpAction> all_actions() const { return all_actions_; }
  std::span<const MdpAction> dribble_actions() const;

  // ---- per state
  // the applicable actions (its module's), in id order; empty for goals
  std::span<const MdpAction> actions(MdpState s) const;
  ActionMask mask(MdpState s) const;
  // rows: the (state, action) pairs with an applicable action
  int num_rows() const { return static_cast<int>(row_action_.size()); }
  std::optional<int> row(MdpState s, MdpAction a) const;
  // the possible next states of (s, a), sorted; empty when a does not apply
  std::span<const MdpState> end_states(MdpState s, MdpAction a) const;
  std::span<const MdpState> row_end_states(int row) const;
  bool possible(MdpState s, MdpAction a, MdpState next) const;
  // the next state after a dribble `a` from `start` ended with `o`:
  // Success needs `reached`, the target the ball is in (any of a
  // TargetList; Combined/Single: may be omitted); Stopped needs `reached`,
  // the rod's DribbleStart state the ball stopped in (Single, TargetList:
  // after a pass; Combined: a stalled dribble). nullopt when the outcome is
  // not possible.
  std::optional<MdpState> dribble_end(MdpState start, MdpAction a, DribbleOutcome o,
                                      std::optional<MdpState> reached = std::nullopt) const;

  // ---- modules
  std::span<const MdpState> module_start_states(Module m) const { return states_of(module_start_set(m)); }
  // the union of the actions applicable in the module's start states
  std::span<const MdpAction> module_actions(Module m) const { return module_actions_[static_cast<int>(m)]; }
  // the union of the end states of the module's rows, sorted
  std::span<const MdpState> module_end_states(Module m) const { return module_ends_[static_cast<int>(m)]; }
  // the named set the end states are, if any (KickEnd for the three kick
  // and opponent modules)
  std::optional<StateSet> module_end_set(Module m) const { return module_end_set_[static_cast<int>(m)]; }
  const TransitionCount& transition_count(Module m) const { return counts_[static_cast<int>(m)]; }
  std::int64_t total_potential() const;
  std::int64_t total_applicable() const;

 private:
  void add_action(ActionInfo info, std::string name, std::span<const MdpState> targets = {});
  std::vector<MdpState> dribble_end_states(MdpState start, MdpAction a) const;
  void count_transitions();

  DribbleForm form_;
  std::vector<ActionInfo> actions_;                        // num_actions
  std::vector<std::string> action_names_;                  // num_actions
  std::vector<std::pair<std::string_view, int>> by_name_;  // num_actions, sorted by name
  std::vector<MdpAction> all_actions_;                     // num_actions
  std::vector<MdpState> targets_;                          // dribble targets, by ActionInfo offsets
  int first_dribble_ = 0;

  std::vector<int> state_rows_;           // first row of each state (num_states + 1)
  std::vector<MdpAction> row_action_;     // action of each row (num_rows)
  std::vector<int> row_ends_;             // first end state of each row (num_rows + 1)
  std::vector<MdpState> end_state_;       // end states of all rows
  int mask_words_ = 0;                    // words per state
  std::vector<std::uint64_t> masks_;      // num_states × mask_words_

  std::array<std::vector<MdpAction>, kNumModules> module_actions_;
  std::array<std::vector<MdpState>, kNumModules> module_ends_;
  std::array<std::optional<StateSet>, kNumModules> module_end_set_;
  std::array<TransitionCount, kNumModules> counts_;
};

}  // namespace kicker
