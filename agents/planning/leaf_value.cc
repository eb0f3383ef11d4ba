#include "kicker/agents/planning/leaf_value.h"

#include <algorithm>
#include <stdexcept>

namespace kicker {

LeafValue::LeafValue(const PlannerConfig& config, double field_length, std::vector<double> utilities)
    : hand_(config.hand), half_length_(0.5 * field_length), utilities_(std::move(utilities)) {
  if (!utilities_.empty() && static_cast<int>(utilities_.size()) != kNumMdpStates)
    throw std::invalid_argument("LeafValue: one utility per MDP state expected");
}

double LeafValue::hand(double ball_x, Controller c) const {
  const double control = c == Controller::Robot ? 1.0 : c == Controller::Opponent ? -1.0 : 0.0;
  return hand_.ball_x * std::clamp(ball_x / half_length_, -1.0, 1.0) + hand_.control * control;
}

double LeafValue::of_state(MdpState s, double ball_x, Controller c) const {
  if (s == kOpponentGoal) return 1.0;
  if (s == kOwnGoal) return -1.0;
  if (!utilities_.empty()) return utilities_[static_cast<std::size_t>(s.id)];
  return hand(ball_x, c);
}

double LeafValue::operator()(const PlayoutResult& r) const {
  if (r.outcome == Outcome::GoalFor) return 1.0;
  if (r.outcome == Outcome::GoalAgainst) return -1.0;
  if (r.end_state) return of_state(*r.end_state, r.ball_x, r.controller);
  return hand(r.ball_x, r.controller);
}

}  // namespace kicker
