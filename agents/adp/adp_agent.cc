#include "kicker/agents/adp/adp_agent.h"

#include <algorithm>

namespace kicker {

AdpAgent::AdpAgent(const MdpModel& model, const AdpConfig& config, Rewards rewards, std::uint64_t seed)
    : model_(&model),
      config_(config),
      rewards_(rewards),
      table_(model, config),
      normalized_(table_),
      solver_(table_, config.gamma, rewards),
      allowed_(static_cast<std::size_t>(model.num_rows()), 1),
      restricted_(allowed_),
      curious_(allowed_),
      rng_(seed) {
  normalized_.update_all(table_, config_);
  table_.clear_dirty();
}

MdpAction AdpAgent::row_action(int row) const { return table_.row_action(row); }

const std::vector<std::uint8_t>* AdpAgent::allowed_rows() const { return curiosity_ ? &allowed_ : nullptr; }

void AdpAgent::refresh() {
  if (table_.dirty_rows().empty()) return;
  normalized_.update_dirty(table_, config_);
  table_.clear_dirty();
  solver_.invalidate();
}

bool AdpAgent::plan(const PlanBudget& budget) {
  refresh();
  return solver_.plan(normalized_, budget, config_.planner, allowed_rows());
}

SolveStats AdpAgent::iterate_offline() {
  refresh();
  return solver_.solve(normalized_, config_.planner, allowed_rows());
}

void AdpAgent::reset_planner() {
  solver_ = PolicyIteration(table_, config_.gamma, rewards_);
  normalized_.update_all(table_, config_);
  table_.clear_dirty();
}

void AdpAgent::observe(const Transition& t) {
  if (!learning_) return;
  if (!table_.add(t)) ++rejected_;
}

MdpAction AdpAgent::choose(MdpState state, const ActionMask& mask) {
  if (plan_before_choose_) plan(PlanBudget::unlimited());
  const int first = table_.first_row(state), n = table_.row_count(state);
  // ε-exploration: a uniformly random action the mask allows
  if (config_.epsilon > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < config_.epsilon) {
    std::vector<MdpAction> legal;
    for (int r = first; r < first + n; ++r)
      if (allowed_[r] && mask.test(row_action(r))) legal.push_back(row_action(r));
    if (!legal.empty())
      return legal[std::uniform_int_distribution<std::size_t>(0, legal.size() - 1)(rng_)];
  }
  // the policy's action when the mask allows it, else the best allowed one
  const int row = solver_.policy_row(state);
  if (row >= 0 && allowed_[row] && mask.test(row_action(row))) return row_action(row);
  int best = -1;
  double best_q = 0;
  for (int r = first; r < first + n; ++r) {
    if (!allowed_[r] || !mask.test(row_action(r))) continue;
    double v = solver_.q(normalized_, r);
    if (best < 0 || v > best_q + 1e-12) {
      best = r;
      best_q = v;
    }
  }
  if (best >= 0) return row_action(best);
  // nothing of this state's module applies: the mask's first action
  for (int a = 0; a < mask.size(); ++a)
    if (mask.test(MdpAction{a})) return MdpAction{a};
  return MdpAction{0};
}

double AdpAgent::q(MdpState s, MdpAction a) const {
  std::optional<int> row = model_->row(s, a);
  return row ? solver_.q(normalized_, *row) : 0.0;
}

std::optional<MdpAction> AdpAgent::policy(MdpState s) const {
  int row = solver_.policy_row(s);
  if (row < 0) return std::nullopt;
  return row_action(row);
}

void AdpAgent::combine_allowed() {
  bool restricts = false;
  for (MdpState s : all_states()) {
    const int first = table_.first_row(s), n = table_.row_count(s);
    bool any = false;
    for (int r = first; r < first + n; ++r) any |= restricted_[r] && curious_[r];
    for (int r = first; r < first + n; ++r) {
      // a state with nothing left keeps its restricted rows, then all
      allowed_[r] = any ? (restricted_[r] && curious_[r]) : restricted_[r];
      restricts |= !allowed_[r];
    }
  }
  curiosity_ = restricts;
  solver_.invalidate();
}

void AdpAgent::restrict_actions(const std::function<bool(MdpState, MdpAction)>& keep) {
  for (MdpState s : all_states()) {
    const int first = table_.first_row(s), n = table_.row_count(s);
    bool any = false;
    for (int r = first; r < first + n; ++r) any |= (restricted_[r] = keep(s, row_action(r)) ? 1 : 0);
    if (!any)
      for (int r = first; r < first + n; ++r) restricted_[r] = 1;
  }
  combine_allowed();
}

void AdpAgent::set_weighting(Weighting w) {
  config_.weighting = w;
  table_.mark_all_dirty();
  if (w == Weighting::Blocked) {
    std::fill(curious_.begin(), curious_.end(), 1);
    combine_allowed();
  }
}

void AdpAgent::new_player() {
  table_.clear_recent();
  if (config_.weighting != Weighting::Dynamic) return;

  // the Blocked model's utilities: plain counts, solved to convergence
  AdpConfig blocked = config_;
  blocked.weighting = Weighting::Blocked;
  NormalizedModel plain(table_);
  plain.update_all(table_, blocked);
  PolicyIteration ranker(table_, config_.gamma, rewards_);
  ranker.solve(plain, config_.planner, &restricted_);

  // each kick start state: its best curiosity_kicks actions stay allowed
  std::fill(curious_.begin(), curious_.end(), 1);
  for (Module m : {Module::KickImmediately, Module::DribbleKick})
    for (MdpState s : model_->module_start_states(m)) {
      const int first = table_.first_row(s), n = table_.row_count(s);
      // by Q, highest first; ties by action id
      std::vector<std::pair<double, int>> rows;
      for (int r = first; r < first + n; ++r)
        if (restricted_[r]) rows.push_back({-ranker.q(plain, r), r});
      std::sort(rows.begin(), rows.end());
      for (std::size_t k = 0; k < rows.size(); ++k)
        curious_[rows[k].second] = k < static_cast<std::size_t>(config_.dynamic.curiosity_kicks);
    }
  combine_allowed();
  table_.mark_all_dirty();
}

}  // namespace kicker
