#include "kicker/agents/planning/reaction_counts.h"

#include <optional>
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
    : hypotheses_(hypotheses), prior_(prior_count), counts_(static_cast<std::size_t>(kSituations * hypotheses), prior_count) {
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

double ReactionCounts::counted_share(int h) const {
  double mine = 0, all = 0;
  for (int s = 0; s < kSituations; ++s)
    for (int j = 0; j < hypotheses_; ++j) {
      const double c = counts_[static_cast<std::size_t>(s * hypotheses_ + j)] - prior_;
      all += c;
      if (j == h) mine += c;
    }
  return all > 0 ? mine / all : 0;
}

bool predicts(const Prediction& p, Outcome seen, double seconds) {
  if (p.outcome == Outcome::Undecided) return seconds >= p.seconds;
  return p.outcome == seen;
}

void ReactionCounts::count(int s, const std::vector<std::optional<Prediction>>& predicted, Outcome seen,
                           double seconds) {
  if (static_cast<int>(predicted.size()) != hypotheses_)
    throw std::invalid_argument("ReactionCounts::count: one prediction per hypothesis expected");
  double* c = &counts_[static_cast<std::size_t>(s * hypotheses_)];
  auto matches = [&](int h) {
    const std::optional<Prediction>& p = predicted[static_cast<std::size_t>(h)];
    return p && predicts(*p, seen, seconds);
  };
  const double all = total(s);
  int with_prediction = 0, matching = 0;
  double mass = 0;  // the matching hypotheses' probability
  for (int h = 0; h < hypotheses_; ++h) {
    with_prediction += predicted[static_cast<std::size_t>(h)].has_value();
    if (!matches(h)) continue;
    ++matching;
    mass += c[h] / all;
  }
  if (matching == 0 || matching == with_prediction) return;
  // each matching hypothesis's share: its probability among them (from the
  // counts before this one)
  for (int h = 0; h < hypotheses_; ++h)
    if (matches(h)) c[h] += c[h] / all / mass;
}

}  // namespace kicker
