// PolicyIteration: solves the normalized MDP (thesis Fig. 4.3, Eq. 4.2):
//   U(s) = R(s) + γ Σ_s' T(s, π(s), s') U(s')         evaluation
//   π(s) = argmax_a Σ_s' T(s, a, s') U(s')             improvement
// with R(s) the reward of entering s (+1 OpponentGoal, −1 OwnGoal, the step
// reward otherwise) and goal states terminal (U = R). Evaluation solves the
// policy's linear system exactly (the planner's default: 149 states make a
// small dense LU, refined on the last factorization when the system changed
// little), or runs in-place (Gauss–Seidel) sweeps until the largest
// change is below the tolerance; improvement keeps the current action unless another is better
// by more than 1e-12, so ties never make the policy oscillate, and breaks
// ties among new actions by the lowest action id: results are reproducible.
//
// Dyna-style (§4.3, §6.3.4): plan(budget) does bounded work and resumes
// where it stopped, so the 20 ms control cycle is never blocked; solve()
// runs to convergence ("Iterate Offline"). Rows can be excluded from the
// improvement (the Dynamic model's curiosity limit).
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/agents/adp/normalized_model.h"

namespace kicker {

// how much planning one call may do: sweeps (an improvement counts as one)
// and, optionally, a wall-clock deadline checked between sweeps
struct PlanBudget {
  std::int64_t sweeps = std::numeric_limits<std::int64_t>::max();
  std::optional<std::chrono::steady_clock::time_point> deadline;
  static PlanBudget unlimited() { return {}; }
  static PlanBudget of_sweeps(std::int64_t n) { return {n, std::nullopt}; }
  static PlanBudget for_time(std::chrono::microseconds t) {
    return {std::numeric_limits<std::int64_t>::max(), std::chrono::steady_clock::now() + t};
  }
};

struct SolveStats {
  int iterations = 0;           // improvement steps
  std::int64_t sweeps = 0;      // evaluation sweeps
  std::int64_t exact = 0;       // exact evaluations
  bool converged = false;
  double seconds = 0;           // wall time
};

struct Rewards {
  double opponent_goal = 1.0, own_goal = -1.0, step = -0.001;
  double of(MdpState s) const { return s == kOpponentGoal ? opponent_goal : s == kOwnGoal ? own_goal : step; }
};

class PolicyIteration {
 public:
  // the table gives the row layout (copied: the solver does not keep it)
  PolicyIteration(const TransitionTable& table, double gamma, Rewards rewards);

  // ---- the two steps
  // one evaluation sweep under the current policy; the largest |ΔU|
  double evaluate_sweep(const NormalizedModel& t);
  // the policy's utilities exactly: (I − γ T_π) U = R by LU (149 × 149),
  // or by refining U on the previous factorization while that converges
  // (residual ≤ kResidual within kMaxRefinements steps)
  void evaluate_exact(const NormalizedModel& t);
  static constexpr double kResidual = 1e-13;
  static constexpr int kMaxRefinements = 8;
  // one improvement step over every row; true when the policy changed.
  // allowed (num_rows, optional): rows the improvement may choose
  bool improve(const NormalizedModel& t, const std::vector<std::uint8_t>* allowed = nullptr);

  // ---- planning
  // the model changed: evaluation must run again before the next improvement
  void invalidate() { converged_ = false; evaluated_ = false; }
  // bounded, resumable: true once converged for the current model
  bool plan(const NormalizedModel& t, const PlanBudget& budget, const AdpConfig::Planner& p,
            const std::vector<std::uint8_t>* allowed = nullptr);
  // to convergence (or the planner's max_iterations)
  SolveStats solve(const NormalizedModel& t, const AdpConfig::Planner& p,
                   const std::vector<std::uint8_t>* allowed = nullptr);
  bool converged() const { return converged_; }

  // ---- results
  double utility(MdpState s) const { return u_[s.id]; }
  const std::vector<double>& utilities() const { return u_; }
  // Q(row) = Σ T U (the expectation the improvement maximizes)
  double q(const NormalizedModel& t, int row) const;
  int policy_row(MdpState s) const { return policy_[s.id]; }  // -1 for goals
  const std::vector<int>& policy_rows() const { return policy_; }
  // sets the policy (loading, tests); rows must belong to their states
  void set_policy_rows(const std::vector<int>& rows) {
    policy_ = rows;
    sweep_rows_of_ = nullptr;
    invalidate();
  }
  std::int64_t total_sweeps() const { return total_sweeps_; }
  // exact evaluations that refined the previous factorization instead of factoring
  std::int64_t total_refined() const { return total_refined_; }
  std::int64_t total_improvements() const { return total_improvements_; }

 private:
  std::vector<int> state_rows_;  // first row of each state (num_states + 1)
  double gamma_;
  std::vector<double> reward_;  // num_states
  std::vector<double> u_;       // num_states
  std::vector<int> policy_;     // row per state, -1 for terminal
  std::vector<double> q_;       // scratch: the Q of every row
  bool evaluated_ = false, converged_ = false, capped_ = false;
  int iterations_since_change_ = 0;
  std::int64_t total_sweeps_ = 0, total_improvements_ = 0, total_exact_ = 0, total_refined_ = 0;
  bool factored_ = false;
  // the policy's rows, copied together for the sweeps (of this model at
  // this version; nullptr: to be copied)
  void copy_policy_rows(const NormalizedModel& t);
  const NormalizedModel* sweep_rows_of_ = nullptr;
  std::uint64_t sweep_rows_version_ = 0;
  std::vector<int> sweep_first_, sweep_col_;  // num_states + 1; by entry
  std::vector<float> sweep_val_;  // lu_ holds a factorization (of this or an earlier system)
  Eigen::MatrixXd a_;  // num_states²: I − γ T_π
  Eigen::VectorXd b_, dense_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace kicker
