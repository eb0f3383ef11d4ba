#include "kicker/agents/adp/policy_iteration.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kicker {

PolicyIteration::PolicyIteration(const TransitionTable& table, double gamma, Rewards rewards)
    : gamma_(gamma) {
  const int n = table.model().num_states();
  state_rows_.resize(static_cast<std::size_t>(n) + 1);
  for (int s = 0; s < n; ++s) state_rows_[s] = table.first_row(MdpState{s});
  state_rows_[n] = table.num_rows();
  q_.resize(static_cast<std::size_t>(table.num_rows()));
  reward_.resize(n);
  u_.resize(n);
  a_.resize(n, n);
  b_.resize(n);
  dense_.resize(n);
  policy_.assign(n, -1);
  for (MdpState s : all_states()) {
    reward_[s.id] = rewards.of(s);
    // terminal states keep U = R; the others start at R with their first action
    u_[s.id] = reward_[s.id];
    if (table.row_count(s) > 0) policy_[s.id] = table.first_row(s);
  }
}

double PolicyIteration::q(const NormalizedModel& t, int row) const { return t.expect(row, u_.data()); }

void PolicyIteration::evaluate_exact(const NormalizedModel& t) {
  // (I − γ T_π) U = R, terminal rows U = R
  const int n = static_cast<int>(u_.size());
  a_.setIdentity(n, n);
  for (int s = 0; s < n; ++s) {
    b_[s] = reward_[s];
    if (policy_[s] < 0) continue;
    dense_.setZero(n);
    t.scatter(policy_[s], gamma_, dense_.data());
    a_.row(s) -= dense_.transpose();
  }
  Eigen::Map<Eigen::VectorXd> u(u_.data(), n);
  ++total_exact_;
  if (factored_) {
    // the last factorization, of a system a few rows away (the policy or
    // the model changed a little), refines the current utilities: U += LU⁻¹
    // (R − A U) until the residual is at rounding level; the system is
    // factored afresh only when that does not converge quickly
    double last = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kMaxRefinements; ++k) {
      dense_.noalias() = b_ - a_ * u;
      const double r = dense_.lpNorm<Eigen::Infinity>();
      if (r <= kResidual) {
        ++total_refined_;
        return;
      }
      if (r > 0.25 * last) break;  // converging too slowly (or not at all)
      last = r;
      u += lu_.solve(dense_);
    }
  }
  lu_.compute(a_);
  factored_ = true;
  u = lu_.solve(b_);
}

void PolicyIteration::copy_policy_rows(const NormalizedModel& t) {
  const int n = static_cast<int>(u_.size());
  sweep_first_.assign(static_cast<std::size_t>(n) + 1, 0);
  std::size_t total = 0;
  for (int s = 0; s < n; ++s) total += policy_[s] < 0 ? 0 : static_cast<std::size_t>(t.nnz(policy_[s]));
  sweep_col_.resize(total);
  sweep_val_.resize(total);
  int at = 0;
  for (int s = 0; s < n; ++s) {
    sweep_first_[s] = at;
    if (policy_[s] < 0) continue;
    t.copy_row(policy_[s], sweep_col_.data() + at, sweep_val_.data() + at);
    at += static_cast<int>(t.nnz(policy_[s]));
  }
  sweep_first_[n] = at;
  sweep_rows_of_ = &t;
  sweep_rows_version_ = t.version();
}

double PolicyIteration::evaluate_sweep(const NormalizedModel& t) {
  if (sweep_rows_of_ != &t || sweep_rows_version_ != t.version()) copy_policy_rows(t);
  double delta = 0;
  const int n = static_cast<int>(u_.size());
  const int* c = sweep_col_.data();
  const float* p = sweep_val_.data();
  for (int s = 0; s < n; ++s) {
    if (policy_[s] < 0) continue;  // terminal
    const int k = sweep_first_[s];
    const double v = reward_[s] + gamma_ * sparse_dot(p + k, c + k, sweep_first_[s + 1] - k, u_.data());
    delta = std::max(delta, std::abs(v - u_[s]));
    u_[s] = v;
  }
  ++total_sweeps_;
  return delta;
}

bool PolicyIteration::improve(const NormalizedModel& t, const std::vector<std::uint8_t>* allowed) {
  bool changed = false;
  const int n = static_cast<int>(u_.size());
  t.expect_all(u_.data(), q_.data());
  for (int s = 0; s < n; ++s) {
    const int current = policy_[s];
    if (current < 0) continue;
    const int first = state_rows_[s], last = state_rows_[s + 1];
    const double* q = q_.data() + first;
    // keep the current action unless another is better by more than 1e-12
    const bool current_ok = !allowed || (*allowed)[current];
    int best = current_ok ? current : -1;
    double best_q = current_ok ? q[current - first] : 0;
    for (int row = first; row < last; ++row) {
      if (row == current || (allowed && !(*allowed)[row])) continue;
      if (best < 0 || q[row - first] > best_q + 1e-12) {
        best = row;
        best_q = q[row - first];
      }
    }
    if (best >= 0 && best != current) {
      policy_[s] = best;
      sweep_rows_of_ = nullptr;
      changed = true;
    }
  }
  return changed;
}

bool PolicyIteration::plan(const NormalizedModel& t, const PlanBudget& budget, const AdpConfig::Planner& p,
                           const std::vector<std::uint8_t>* allowed) {
  std::int64_t work = 0;
  auto out_of_budget = [&] {
    if (work >= budget.sweeps) return true;
    return budget.deadline && std::chrono::steady_clock::now() >= *budget.deadline;
  };
  while (!converged_) {
    if (out_of_budget()) return false;
    if (!evaluated_ && p.exact_evaluation) {
      // evaluation: the linear system, solved exactly
      evaluate_exact(t);
      ++work;
      evaluated_ = true;
      continue;
    }
    if (!evaluated_) {
      // evaluation: sweeps until the utilities settle (or the cap)
      int sweeps = 0;
      for (;;) {
        double delta = evaluate_sweep(t);
        ++work;
        ++sweeps;
        if (delta < p.tolerance || sweeps >= p.max_sweeps) {
          evaluated_ = true;
          break;
        }
        if (out_of_budget()) return false;
      }
      continue;
    }
    // improvement
    ++work;
    ++total_improvements_;
    bool changed = improve(t, allowed);
    if (!changed) {
      converged_ = true;
      capped_ = false;
      iterations_since_change_ = 0;
    } else if (++iterations_since_change_ >= p.max_iterations) {
      // a cycle the tie rule did not break: stop with this policy
      converged_ = true;
      capped_ = true;
      iterations_since_change_ = 0;
    } else {
      evaluated_ = false;
    }
  }
  return true;
}

SolveStats PolicyIteration::solve(const NormalizedModel& t, const AdpConfig::Planner& p,
                                  const std::vector<std::uint8_t>* allowed) {
  auto start = std::chrono::steady_clock::now();
  const std::int64_t sweeps0 = total_sweeps_, improvements0 = total_improvements_, exact0 = total_exact_;
  plan(t, PlanBudget::unlimited(), p, allowed);
  SolveStats st;
  st.iterations = static_cast<int>(total_improvements_ - improvements0);
  st.sweeps = total_sweeps_ - sweeps0;
  st.exact = total_exact_ - exact0;
  st.converged = converged_ && !capped_;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return st;
}

}  // namespace kicker
