#include "kicker/agents/adp/normalized_model.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <tuple>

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
  pf_.assign(slots, 0.0f);

  // the pattern groups, in order of their first row
  std::map<std::vector<int>, int> index;
  group_of_.assign(rows, 0);
  lane_of_.assign(rows, 0);
  for (int row = 0; row < rows; ++row) {
    std::vector<int> cols;
    for (MdpState n : table.model().row_end_states(row)) cols.push_back(n.id);
    auto [it, added] = index.emplace(std::move(cols), static_cast<int>(groups_.size()));
    if (added) groups_.push_back(Group{it->first, {}, 0});
    Group& g = groups_[static_cast<std::size_t>(it->second)];
    group_of_[row] = it->second;
    lane_of_[row] = static_cast<int>(g.rows.size());
    g.rows.push_back(row);
  }
  // the pools: (module, rod, action); the Opponent module's by state
  std::map<std::tuple<int, int, int>, int> pools;
  pool_of_.assign(rows, 0);
  stamp_.assign(rows, 0);
  pending_.reserve(static_cast<std::size_t>(rows));
  for (int row = 0; row < rows; ++row) {
    const Module m = table.row_module(row);
    const MdpState st = table.row_state(row);
    const std::optional<RodRole> rod = state_info(st).rod;
    const int where = m == Module::Opponent || !rod ? 100 + st.id : static_cast<int>(*rod);
    auto [it, added] = pools.emplace(std::tuple{static_cast<int>(m), where, table.row_action(row).id},
                                     static_cast<int>(pools_.size()));
    if (added) pools_.emplace_back();
    pool_of_[row] = it->second;
    pools_[static_cast<std::size_t>(it->second)].push_back(row);
  }
  std::size_t values = 0;
  for (Group& g : groups_) {
    while (g.rows.size() % kBlock) g.rows.push_back(-1);
    g.values = values;
    values += g.rows.size() * g.cols.size();
  }
  group_val_.assign(values, 0.0f);
}

// every row's values into the groups, in storage order (fill_group() row
// by row writes one value per cache line)
void NormalizedModel::fill_all_groups() {
  float* v = group_val_.data();
  for (const Group& g : groups_) {
    for (std::size_t b = 0; b < g.rows.size(); b += kBlock) {
      int at[kBlock], end[kBlock];  // each lane's next sparse entry and its end
      for (int i = 0; i < kBlock; ++i) {
        const int row = g.rows[b + static_cast<std::size_t>(i)];
        at[i] = row >= 0 ? first_[row] : 0;
        end[i] = row >= 0 ? first_[row] + nnz_[row] : 0;
      }
      for (const int c : g.cols)
        for (int i = 0; i < kBlock; ++i, ++v) {
          const bool here = at[i] < end[i] && col_[at[i]] == c;
          *v = here ? pf_[at[i]++] : 0.0f;
        }
    }
  }
}

// the row's values into its group's column-major blocks (zeros elsewhere)
void NormalizedModel::fill_group(int row) {
  const Group& g = groups_[static_cast<std::size_t>(group_of_[row])];
  const std::size_t m = g.cols.size();
  const std::size_t lane = static_cast<std::size_t>(lane_of_[row]);
  float* v = group_val_.data() + g.values + (lane / kBlock) * m * kBlock + lane % kBlock;
  const int f = first_[row], n = nnz_[row];
  std::size_t j = 0;
  for (int k = 0; k < n; ++k) {
    while (g.cols[j] != col_[f + k]) v[kBlock * j++] = 0.0f;
    v[kBlock * j++] = pf_[f + k];
  }
  for (; j < m; ++j) v[kBlock * j] = 0.0f;
}

double NormalizedModel::expect(int row, const double* u) const {
  const int f = first_[row], n = nnz_[row];
  return sparse_dot(pf_.data() + f, col_.data() + f, n, u);
}

// GCC vector types: 4 floats widened to 4 doubles; multiply and add stay
// separate (no FMA), so every clone sums the same bits
using Float4 = float __attribute__((vector_size(16)));
using Double4 = double __attribute__((vector_size(32)));

// (clang 14 links a target_clones member defined in another translation
// unit than its callers to an undefined symbol: one version there)
#if defined(__clang__)
#define KICKER_EXPECT_ALL_CLONES
#else
#define KICKER_EXPECT_ALL_CLONES __attribute__((target_clones("avx2", "default")))
#endif
KICKER_EXPECT_ALL_CLONES void NormalizedModel::expect_all(const double* u, double* q) const {
  static_assert(kBlock % 4 == 0);
  constexpr int kVectors = kBlock / 4;
  double x[kNumMdpStates];
  for (const Group& g : groups_) {
    const std::size_t m = g.cols.size();
    for (std::size_t j = 0; j < m; ++j) x[j] = u[g.cols[j]];
    const float* v = group_val_.data() + g.values;
    for (std::size_t b = 0; b < g.rows.size(); b += kBlock) {
      // kBlock independent sums in registers, one column at a time
      Double4 acc[kVectors] = {};
      for (std::size_t j = 0; j < m; ++j, v += kBlock) {
        const Double4 xj = Double4{} + x[j];
        for (int k = 0; k < kVectors; ++k) {
          Float4 f;
          std::memcpy(&f, v + 4 * k, sizeof f);
          acc[k] += __builtin_convertvector(f, Double4) * xj;
        }
      }
      for (int i = 0; i < kBlock; ++i)
        if (const int row = g.rows[b + static_cast<std::size_t>(i)]; row >= 0) q[row] = acc[i / 4][i % 4];
    }
  }
}

void NormalizedModel::copy_row(int row, int* cols, float* vals) const {
  const std::size_t f = static_cast<std::size_t>(first_[row]), n = static_cast<std::size_t>(nnz_[row]);
  std::copy_n(col_.data() + f, n, cols);
  std::copy_n(pf_.data() + f, n, vals);
}

void NormalizedModel::scatter(int row, double gamma, double* dense) const {
  // the same single-precision T as expect()
  const int f = first_[row], n = nnz_[row];
  for (int k = 0; k < n; ++k) dense[col_[f + k]] += gamma * static_cast<double>(pf_[f + k]);
}

void NormalizedModel::set_optimistic(const TransitionTable& table, int row) {
  const MdpModel& model = table.model();
  const int f = first_[row];
  optimistic_[row] = 1;
  switch (table.row_module(row)) {
    case Module::Dribble: {
      // the row's action: rows of a state are its actions in id order
      MdpAction a = table.row_action(row);
      std::span<const MdpState> targets = model.dribble_targets(a);
      nnz_[row] = static_cast<int>(targets.size());
      for (std::size_t k = 0; k < targets.size(); ++k) {
        col_[f + static_cast<int>(k)] = targets[k].id;
        p_[f + static_cast<int>(k)] = 1.0 / static_cast<double>(targets.size());
      }
      break;
    }
    case Module::KickImmediately:
    case Module::DribbleKick:
      nnz_[row] = 1;
      col_[f] = kOpponentGoal.id;
      p_[f] = 1.0;
      break;
    case Module::Opponent:
      nnz_[row] = 1;
      col_[f] = opponent_optimistic_next(table.row_state(row)).id;
      p_[f] = 1.0;
      break;
  }
}

void NormalizedModel::update_row(const TransitionTable& table, const AdpConfig& config, int row) {
  row_values(table, config, row);
  fill_group(row);
}

// the row's sparse values (double, and the planner's single precision); the
// pattern groups are filled by the caller
void NormalizedModel::row_values(const TransitionTable& table, const AdpConfig& config, int row) {
  ++version_;
  const std::int64_t total = table.row_total(row);
  if (total >= config.threshold(table.row_module(row)) && total > 0) set_counted(table, config, row);
  else if (config.untried != Untried::Statistics || !set_from_pool(table, config, row)) set_optimistic(table, row);
  const int f = first_[row];
  for (int k = 0; k < nnz_[row]; ++k) pf_[f + k] = static_cast<float>(p_[f + k]);
}

// T from the counts, weighted (Dynamic) by the recent next states
void NormalizedModel::set_counted(const TransitionTable& table, const AdpConfig& config, int row) {
  const Module m = table.row_module(row);
  const std::int64_t total = table.row_total(row);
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

bool NormalizedModel::set_from_pool(const TransitionTable& table, const AdpConfig& config, int row) {
  const std::int64_t threshold = config.threshold(table.row_module(row));
  if (threshold <= 0) return false;
  std::span<const MdpState> ends = table.model().row_end_states(row);
  // the pool's counts on this row's possible next states
  double pooled[kNumMdpStates] = {};
  double pool_total = 0;
  for (int r : pools_[static_cast<std::size_t>(pool_of_[row])]) {
    std::span<const MdpState> e = table.model().row_end_states(r);
    std::span<const std::int64_t> c = table.row_counts(r);
    for (std::size_t k = 0; k < e.size(); ++k) pooled[e[k].id] += static_cast<double>(c[k]);
  }
  for (MdpState e : ends) pool_total += pooled[e.id];
  if (pool_total < static_cast<double>(threshold)) return false;
  optimistic_[row] = 0;
  const std::int64_t own = table.row_total(row);
  std::span<const std::int64_t> counts = table.row_counts(row);
  const double fill = static_cast<double>(threshold - own) / pool_total;
  const int f = first_[row];
  int k = 0;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const double p = (static_cast<double>(counts[e]) + fill * pooled[ends[e].id]) / static_cast<double>(threshold);
    if (p <= 0) continue;
    col_[f + k] = ends[e].id;
    p_[f + k] = p;
    ++k;
  }
  nnz_[row] = k;
  return true;
}

void NormalizedModel::update_dirty(const TransitionTable& table, const AdpConfig& config) {
  if (config.untried != Untried::Statistics) {
    for (int row : table.dirty_rows()) update_row(table, config, row);
    return;
  }
  // a count changes the pool of its row: every row of it below its threshold
  pending_.clear();
  for (int row : table.dirty_rows())
    for (int r : pools_[static_cast<std::size_t>(pool_of_[row])])
      if (!stamp_[r] && (r == row || table.row_total(r) < config.threshold(table.row_module(r)))) {
        stamp_[r] = 1;
        pending_.push_back(r);
      }
  for (int r : pending_) {
    stamp_[r] = 0;
    update_row(table, config, r);
  }
}

void NormalizedModel::update_all(const TransitionTable& table, const AdpConfig& config) {
  for (int row = 0; row < num_rows(); ++row) row_values(table, config, row);
  fill_all_groups();
}

std::int64_t NormalizedModel::nonzeros() const {
  return std::accumulate(nnz_.begin(), nnz_.end(), std::int64_t{0});
}

}  // namespace kicker
