#include "kicker/agents/planning/reaction_counts.h"

#include <stdexcept>

namespace kicker {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::GoalFor: return "goal_for";
    case Outcome::GoalAgainst: return "goal_against";
    case Outcome::OpponentControl: return "opponent_control";
    case Outcome::RobotControl: return "robot_control";
    case Outcome::Undecided: return "undecided";
  }
  return "?";
}

Outcome outcome_of(MdpState next) {
  if (next == kOpponentGoal) return Outcome::GoalFor;
  if (next == kOwnGoal) return Outcome::GoalAgainst;
  if (in_set(next, StateSet::OpponentStart)) return Outcome::OpponentControl;
  return Outcome::RobotControl;
}

ReactionCounts::ReactionCounts(int hypotheses, double prior_count)
    : hypotheses_(hypotheses), counts_(static_cast<std::size_t>(kSituations * hypotheses), prior_count) {
  if (hypotheses < 1) throw std::invalid_argument("ReactionCounts: needs at least one hypothesis");
  if (!(prior_count > 0)) throw std::invalid_argument("ReactionCounts: the prior count must be positive");
}

int ReactionCounts::situation(MdpState state) {
  const std::optional<Module> m = module_of(state);
  const StateInfo& info = state_info(state);
  const int module = m ? static_cast<int>(*m) : 0;
  const int rod = info.rod ? static_cast<int>(*info.rod) : 0;
  return module * 4 + rod;
}

double ReactionCounts::total(int s) const {
  double t = 0;
  for (int h = 0; h < hypotheses_; ++h) t += counts_[static_cast<std::size_t>(s * hypotheses_ + h)];
  return t;
}

double ReactionCounts::probability(int s, int h) const {
  return counts_[static_cast<std::size_t>(s * hypotheses_ + h)] / total(s);
}

void ReactionCounts::count(int s, const std::vector<Outcome>& predicted, Outcome seen) {
  if (static_cast<int>(predicted.size()) != hypotheses_)
    throw std::invalid_argument("ReactionCounts::count: one prediction per hypothesis expected");
  int matching = 0;
  for (Outcome o : predicted) matching += o == seen;
  if (matching == 0) return;
  for (int h = 0; h < hypotheses_; ++h)
    if (predicted[static_cast<std::size_t>(h)] == seen)
      counts_[static_cast<std::size_t>(s * hypotheses_ + h)] += 1.0 / matching;
}

}  // namespace kicker
