// TransitionTable: what the robot has learned by counting (thesis §5.3,
// §6.3.4; SPEC §6): N(s, a, s') for every possible transition of an
// MdpModel, and for the rows of the Opponent and kick modules the list of
// their most recent next states, which the Dynamic model weighs more.
//
// Layout. Like the model it indexes, the table is one CSR matrix: a row per
// (state, action) pair of the model (MdpModel::row), its entries aligned
// with MdpModel::row_end_states(row). entry(row, k) is the count of the
// k-th possible next state. Rows changed since the planner last looked are
// kept in a dirty list, so normalization is incremental.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/transition.h"

namespace kicker {

class TransitionTable {
 public:
  // recent-list capacities per module come from the config (recent_capacity)
  TransitionTable(const MdpModel& model, const AdpConfig& config);

  const MdpModel& model() const { return *model_; }
  int num_rows() const { return model_->num_rows(); }
  Module row_module(int row) const { return row_module_[row]; }
  MdpState row_state(int row) const { return row_state_[row]; }
  // the first row of a state and how many it has (its applicable actions)
  int first_row(MdpState s) const { return state_rows_[s.id]; }
  int row_count(MdpState s) const { return state_rows_[s.id + 1] - state_rows_[s.id]; }
  // the row's action (a state's rows are its applicable actions in id order)
  MdpAction row_action(int row) const {
    return model_->actions(row_state_[row])[static_cast<std::size_t>(row - state_rows_[row_state_[row].id])];
  }

  // ---- counting
  // records s --a--> next once (counts and, where kept, the recent list);
  // false, and nothing changes, when the model does not allow it
  bool add(MdpState s, MdpAction a, MdpState next);
  bool add(const Transition& t) { return add(t.state, t.action, t.next); }
  // sets one count (loading); false when the transition is not possible
  bool set_count(MdpState s, MdpAction a, MdpState next, std::int64_t n);

  std::int64_t count(MdpState s, MdpAction a, MdpState next) const;
  std::int64_t row_total(int row) const { return row_total_[row]; }
  // counts aligned with model().row_end_states(row)
  std::span<const std::int64_t> row_counts(int row) const;
  // all counts of a module
  std::int64_t module_total(Module m) const { return module_total_[static_cast<int>(m)]; }
  // the module's rows, and those with at least `threshold` counts (well learned)
  int module_rows(Module m) const;
  int well_learned_rows(Module m, std::int64_t threshold) const;

  // ---- recent lists (Dynamic weighting)
  int recent_capacity(int row) const { return recent_cap_[row]; }
  int recent_size(int row) const { return recent_size_[row]; }
  // the i-th most recent next state of a row (0: newest); i < recent_size
  MdpState recent(int row, int i) const;
  // appends to the list (loading: oldest first); false when impossible
  bool push_recent(MdpState s, MdpAction a, MdpState next);
  // a new opponent (Dynamic): every recent list empties, counts stay
  void clear_recent();

  // ---- change tracking for the planner
  const std::vector<int>& dirty_rows() const { return dirty_; }
  void clear_dirty();
  void mark_all_dirty();

  // exact equality of counts and recent lists (round-trip tests)
  bool same_data(const TransitionTable& other) const;

 private:
  int entry_index(int row, MdpState next) const;  // -1 when impossible
  void touch(int row);
  void push(int row, MdpState next);

  const MdpModel* model_;
  std::vector<int> state_rows_;        // first row of each state (num_states + 1)
  std::vector<Module> row_module_;     // num_rows
  std::vector<MdpState> row_state_;    // num_rows
  std::vector<int> row_first_;         // first entry of each row (num_rows + 1)
  std::vector<std::int64_t> counts_;   // one per possible transition
  std::vector<std::int64_t> row_total_;
  std::array<std::int64_t, kNumModules> module_total_{};
  std::vector<int> recent_cap_, recent_size_, recent_head_, recent_first_;  // num_rows
  std::vector<MdpState> recent_;       // ring buffers, recent_first_[row] .. + cap
  std::vector<int> dirty_;
  std::vector<std::uint8_t> is_dirty_; // num_rows
};

}  // namespace kicker
