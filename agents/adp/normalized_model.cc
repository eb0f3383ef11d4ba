#include "kicker/agents/adp/normalized_model.h"

#include <algorithm>
#include <numeric>

namespace kicker {

MdpState opponent_optimistic_next(MdpState s) {
  std::span<const MdpState> opp = states_of(StateSet::OpponentStart);  // Defender, Midfield, Attacker
  for (std::size_t i = 0; i + 1 < opp.size(); ++i)
    if (opp[i] == s) return opp[i + 1];
  return kOwnGoal;
}

NormalizedModel::NormalizedModel(const TransitionTable& table) {
  const int rows = table.num_rows();
  first_.assign(rows, 0);
  nnz_.assign(rows, 0);
  optimistic_.assign(rows, 0);
  int slots = 0;
  for (int row = 0; row < rows; ++row) {
    first_[row] = slots;
    slots += static_cast<int>(table.model().row_end_states(row).size());
  }
  col_.assign(slots, 0);
  p_.assign(slots, 0.0);
}

void NormalizedModel::set_optimistic(const TransitionTable& table, int row) {
  const MdpModel& model = table.model();
  const int f = first_[row];
  optimistic_[row] = 1;
  switch (table.row_module(row)) {
    case Module::Dribble: {
      // the row's action: rows of a state are its actions in id order
      MdpState s = table.row_state(row);
      MdpAction a = model.actions(s)[static_cast<std::size_t>(row - table.first_row(s))];
      std::span<const MdpState> targets = model.dribble_targets(a);
      nnz_[row] = static_cast<int>(targets.size());
      for (std::size_t k = 0; k < targets.size(); ++k) {
        col_[f + static_cast<int>(k)] = targets[k].id;
        p_[f + static_cast<int>(k)] = 1.0 / static_cast<double>(targets.size());
      }
      return;
    }
    case Module::KickImmediately:
    case Module::DribbleKick:
      nnz_[row] = 1;
      col_[f] = kOpponentGoal.id;
      p_[f] = 1.0;
      return;
    case Module::Opponent:
      nnz_[row] = 1;
      col_[f] = opponent_optimistic_next(table.row_state(row)).id;
      p_[f] = 1.0;
      return;
  }
}

void NormalizedModel::update_row(const TransitionTable& table, const AdpConfig& config, int row) {
  const Module m = table.row_module(row);
  const std::int64_t total = table.row_total(row);
  if (total < config.threshold(m) || total == 0) {
    set_optimistic(table, row);
    return;
  }
  optimistic_[row] = 0;
  std::span<const MdpState> ends = table.model().row_end_states(row);
  std::span<const std::int64_t> counts = table.row_counts(row);
  const int f = first_[row];

  // the recent share (Dynamic), spread over the recent next states
  double recent_mass = 0;
  const int recent = table.recent_size(row);
  auto recent_weight = [&](int i) -> double {
    if (m == Module::Opponent)
      return config.dynamic.opponent_recent_mass / std::max(1, config.dynamic.opponent_recent);
    return config.dynamic.kick_recent_mass[static_cast<std::size_t>(i)];
  };
  const bool weighted = config.weighting == Weighting::Dynamic && m != Module::Dribble;
  if (weighted)
    for (int i = 0; i < recent; ++i) recent_mass += recent_weight(i);

  // every possible next state with counts or a recent mention gets a slot,
  // in state order
  int k = 0;
  const double scale = (1.0 - recent_mass) / static_cast<double>(total);
  for (std::size_t e = 0; e < ends.size(); ++e) {
    double p = static_cast<double>(counts[e]) * scale;
    if (weighted)
      for (int i = 0; i < recent; ++i)
        if (table.recent(row, i) == ends[e]) p += recent_weight(i);
    if (p <= 0) continue;
    col_[f + k] = ends[e].id;
    p_[f + k] = p;
    ++k;
  }
  nnz_[row] = k;
}

void NormalizedModel::update_dirty(const TransitionTable& table, const AdpConfig& config) {
  for (int row : table.dirty_rows()) update_row(table, config, row);
}

void NormalizedModel::update_all(const TransitionTable& table, const AdpConfig& config) {
  for (int row = 0; row < num_rows(); ++row) update_row(table, config, row);
}

std::int64_t NormalizedModel::nonzeros() const {
  return std::accumulate(nnz_.begin(), nnz_.end(), std::int64_t{0});
}

}  // namespace kicker
