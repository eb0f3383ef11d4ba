// NormalizedModel: the transition probabilities T(s, a, s') that policy
// iteration works on, made from the counts before each iteration (thesis
// §5.3, Fig. 5.14; SPEC §6). Two rules, per row (state-action pair):
//
// Exploration (Eq. 4.2, 4.3). A row with fewer counts than its module's
// well-learned threshold N_e is replaced by the optimistic assumption, so
// that the learner is curious about it (the thesis's R+ made concrete as
// an outcome, as its normalization program does):
//   Dribble          → 100% Success: the dribble's Target (a TargetList:
//                      its targets, equally likely)
//   KickImmediately,
//   DribbleKick      → OpponentGoal (every action of the module, DoNothing
//                      included: it is as untried as a kick)
//   Opponent         → the ball goes on to the next opponent rod and the
//                      opponent attacker always scores: OpponentDefender →
//                      OpponentMidfield → OpponentAttacker → OwnGoal
//
// With AdpConfig::untried = Statistics, a row below its threshold is
// instead its own counts filled up to N_e with its pool's outcomes: the
// pooled counts of the same action from every state of the same rod and
// module (the Opponent module's rows pool alone),
//   T = (N(s,a,s') + (N_e − N(s,a)) P_pool(s')) / N_e,
// P_pool restricted to the row's possible next states; the optimistic
// assumption stands in only while the pool has fewer than N_e counts.
//
// Weighting. Blocked: plain counts, T = N(s,a,s') / N(s,a). Dynamic
// (§5.3.2): the row's recent next states take a fixed share of its mass,
// the rest is spread by the counts:
//   T = (1 − Σ w_i) N(s,a,s') / N(s,a) + Σ_i w_i [recent_i = s']
// with w = 15%, 10%, 5% for the newest three kick transitions and 3% for
// each of the last ten Opponent transitions (30% for ten; fewer recent
// transitions take proportionally less). Dribble rows are never weighted.
//
// Storage, twice. Sparse by row: every row owns the slots of its possible
// next states (as in TransitionTable) and fills the first of them with its
// nonzeros, so a row is renormalized in place without touching the others;
// expect() and scatter() (the sweeps, the exact evaluation) read these.
// The planner's T is single precision (half the memory traffic of the
// improvement step, which streams every value), summed in double;
// next_states()/probabilities() give the double-precision values they were
// rounded from.
//
// Dense by pattern group, for the improvement step, which needs Σ T U for
// every row at once: rows share few patterns of possible next states (37
// in the full Single model's 4,623 rows: a rod's dribble rows, a kick set).
// A group keeps its possible next states and its rows' values column-major
// in blocks of kBlock rows; expect_all() gathers the group's utilities once
// and streams the block's columns with the sums in vector registers. Its
// cost is that of the full model, whatever the counts.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/agents/adp/transition_table.h"

namespace kicker {

class NormalizedModel {
 public:
  static constexpr int kBlock = 16;  // rows per block of expect_all()

  explicit NormalizedModel(const TransitionTable& table);

  // recomputes the rows the table marked dirty, or every row
  void update_dirty(const TransitionTable& table, const AdpConfig& config);
  void update_all(const TransitionTable& table, const AdpConfig& config);
  void update_row(const TransitionTable& table, const AdpConfig& config, int row);

  int num_rows() const { return static_cast<int>(nnz_.size()); }
  // the row's nonzero next states and their probabilities (sum 1), in state order
  std::span<const int> next_states(int row) const { return {col_.data() + first_[row], static_cast<std::size_t>(nnz_[row])}; }
  std::span<const double> probabilities(int row) const { return {p_.data() + first_[row], static_cast<std::size_t>(nnz_[row])}; }
  // below its threshold: the optimistic assumption stands in for the counts
  bool optimistic(int row) const { return optimistic_[row] != 0; }
  std::int64_t nonzeros() const;
  std::int64_t nnz(int row) const { return nnz_[row]; }

  // Σ_s' T(row, s') u[s'] (u: num_states), with the single-precision T
  double expect(int row, const double* u) const;
  // expect() for every row into q (num_rows), from the pattern groups
  void expect_all(const double* u, double* q) const;
  // adds γ T(row, ·) into a dense row of num_states (the exact evaluation)
  void scatter(int row, double gamma, double* dense) const;
  // the row's single-precision nonzeros into cols/vals (nnz(row) each)
  void copy_row(int row, int* cols, float* vals) const;
  // changes with every update: copies of rows know when they are stale
  std::uint64_t version() const { return version_; }

 private:
  void set_optimistic(const TransitionTable& table, int row);
  // Untried::Statistics: false (nothing set) while the pool is below the threshold
  bool set_from_pool(const TransitionTable& table, const AdpConfig& config, int row);

  // update_row() without the pattern groups
  void row_values(const TransitionTable& table, const AdpConfig& config, int row);
  void set_counted(const TransitionTable& table, const AdpConfig& config, int row);
  void fill_group(int row);
  void fill_all_groups();

  std::vector<int> first_, nnz_;      // num_rows
  std::vector<int> col_;              // next-state ids, by row slots
  std::vector<double> p_;             // probabilities, by row slots
  std::vector<std::uint8_t> optimistic_;
  // pools (Untried::Statistics): rows of the same module, rod and action
  std::vector<int> pool_of_;                // num_rows
  std::vector<std::vector<int>> pools_;     // their rows
  std::vector<std::uint8_t> stamp_;         // num_rows: update_dirty's rows this call
  std::vector<int> pending_;                // update_dirty's rows (capacity num_rows: no allocation)
  std::vector<float> pf_;             // p_ in single precision: the planner's T
  // pattern groups: rows with the same possible next states
  struct Group {
    std::vector<int> cols;   // the possible next states (ids, ascending)
    std::vector<int> rows;   // its rows, padded to whole blocks with -1
    std::size_t values = 0;  // offset in group_val_: block b, column j, lane i at
                             // values + (b·cols + j)·kBlock + i
  };
  std::vector<Group> groups_;
  std::vector<int> group_of_, lane_of_;  // num_rows: a row's group and place in it
  std::vector<float> group_val_;
  std::uint64_t version_ = 0;
};

// Σ p[k] u[c[k]] over n sparse entries: single-precision p summed in double,
// in four independent partial sums (the additions do not wait on each other)
inline double sparse_dot(const float* p, const int* c, int n, const double* u) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += static_cast<double>(p[k]) * u[c[k]];
    s1 += static_cast<double>(p[k + 1]) * u[c[k + 1]];
    s2 += static_cast<double>(p[k + 2]) * u[c[k + 2]];
    s3 += static_cast<double>(p[k + 3]) * u[c[k + 3]];
  }
  for (; k < n; ++k) s0 += static_cast<double>(p[k]) * u[c[k]];
  return (s0 + s1) + (s2 + s3);
}

// the optimistic next state of an Opponent start state (see above)
MdpState opponent_optimistic_next(MdpState s);

}  // namespace kicker
