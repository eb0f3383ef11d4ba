#include "kicker/agents/adp/transition_table.h"

#include <algorithm>

namespace kicker {

TransitionTable::TransitionTable(const MdpModel& model, const AdpConfig& config) : model_(&model) {
  const int rows = model.num_rows();
  state_rows_.assign(static_cast<std::size_t>(model.num_states()) + 1, 0);
  row_module_.resize(rows);
  row_state_.resize(rows);
  row_first_.assign(static_cast<std::size_t>(rows) + 1, 0);
  recent_cap_.assign(rows, 0);
  recent_first_.assign(static_cast<std::size_t>(rows) + 1, 0);
  // rows are ordered by state, then action (mdp_model.h)
  int row = 0;
  for (MdpState s : all_states()) {
    state_rows_[s.id] = row;
    for (MdpAction a : model.actions(s)) {
      Module m = *module_of(s);
      row_module_[row] = m;
      row_state_[row] = s;
      row_first_[row + 1] = row_first_[row] + static_cast<int>(model.end_states(s, a).size());
      recent_cap_[row] = config.recent_capacity(m);
      recent_first_[row + 1] = recent_first_[row] + recent_cap_[row];
      ++row;
    }
  }
  state_rows_[model.num_states()] = row;
  counts_.assign(row_first_[rows], 0);
  row_total_.assign(rows, 0);
  recent_size_.assign(rows, 0);
  recent_head_.assign(rows, 0);
  recent_.assign(recent_first_[rows], MdpState{});
  is_dirty_.assign(rows, 0);
}

int TransitionTable::entry_index(int row, MdpState next) const {
  std::span<const MdpState> ends = model_->row_end_states(row);
  auto it = std::lower_bound(ends.begin(), ends.end(), next);
  if (it == ends.end() || *it != next) return -1;
  return row_first_[row] + static_cast<int>(it - ends.begin());
}

void TransitionTable::touch(int row) {
  if (is_dirty_[row]) return;
  is_dirty_[row] = 1;
  dirty_.push_back(row);
}

void TransitionTable::push(int row, MdpState next) {
  const int cap = recent_cap_[row];
  if (cap == 0) return;
  // the head is the slot the next push writes; the newest is just before it
  recent_[recent_first_[row] + recent_head_[row]] = next;
  recent_head_[row] = (recent_head_[row] + 1) % cap;
  recent_size_[row] = std::min(recent_size_[row] + 1, cap);
}

bool TransitionTable::add(MdpState s, MdpAction a, MdpState next) {
  if (!valid(s) || !valid(next) || !model_->valid(a)) return false;
  std::optional<int> row = model_->row(s, a);
  if (!row) return false;
  int e = entry_index(*row, next);
  if (e < 0) return false;
  ++counts_[e];
  ++row_total_[*row];
  ++module_total_[static_cast<int>(row_module_[*row])];
  push(*row, next);
  touch(*row);
  return true;
}

bool TransitionTable::set_count(MdpState s, MdpAction a, MdpState next, std::int64_t n) {
  if (n < 0 || !valid(s) || !valid(next) || !model_->valid(a)) return false;
  std::optional<int> row = model_->row(s, a);
  if (!row) return false;
  int e = entry_index(*row, next);
  if (e < 0) return false;
  const std::int64_t delta = n - counts_[e];
  counts_[e] = n;
  row_total_[*row] += delta;
  module_total_[static_cast<int>(row_module_[*row])] += delta;
  touch(*row);
  return true;
}

std::int64_t TransitionTable::count(MdpState s, MdpAction a, MdpState next) const {
  if (!valid(s) || !valid(next) || !model_->valid(a)) return 0;
  std::optional<int> row = model_->row(s, a);
  if (!row) return 0;
  int e = entry_index(*row, next);
  return e < 0 ? 0 : counts_[e];
}

std::span<const std::int64_t> TransitionTable::row_counts(int row) const {
  return {counts_.data() + row_first_[row], static_cast<std::size_t>(row_first_[row + 1] - row_first_[row])};
}

MdpState TransitionTable::recent(int row, int i) const {
  const int cap = recent_cap_[row];
  int slot = ((recent_head_[row] - 1 - i) % cap + cap) % cap;
  return recent_[recent_first_[row] + slot];
}

bool TransitionTable::push_recent(MdpState s, MdpAction a, MdpState next) {
  if (!valid(s) || !valid(next) || !model_->valid(a)) return false;
  std::optional<int> row = model_->row(s, a);
  if (!row || recent_cap_[*row] == 0 || entry_index(*row, next) < 0) return false;
  push(*row, next);
  touch(*row);
  return true;
}

void TransitionTable::clear_recent() {
  for (int row = 0; row < num_rows(); ++row)
    if (recent_size_[row] > 0) {
      recent_size_[row] = 0;
      recent_head_[row] = 0;
      touch(row);
    }
}

int TransitionTable::module_rows(Module m) const {
  return static_cast<int>(std::count(row_module_.begin(), row_module_.end(), m));
}

int TransitionTable::well_learned_rows(Module m, std::int64_t threshold) const {
  int n = 0;
  for (int row = 0; row < num_rows(); ++row) n += row_module_[row] == m && row_total_[row] >= threshold;
  return n;
}

void TransitionTable::clear_dirty() {
  for (int row : dirty_) is_dirty_[row] = 0;
  dirty_.clear();
}

void TransitionTable::mark_all_dirty() {
  for (int row = 0; row < num_rows(); ++row) touch(row);
}

bool TransitionTable::same_data(const TransitionTable& o) const {
  if (model_->form() != o.model_->form() || counts_ != o.counts_ || recent_size_ != o.recent_size_ ||
      recent_cap_ != o.recent_cap_)
    return false;
  for (int row = 0; row < num_rows(); ++row)
    for (int i = 0; i < recent_size_[row]; ++i)
      if (recent(row, i) != o.recent(row, i)) return false;
  return true;
}

}  // namespace kicker
