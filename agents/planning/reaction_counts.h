// ReactionCounts: how probable each reaction hypothesis is, learned by
// counting what the opponent was seen to do in each situation, as the
// thesis's planner learned its reaction probabilities (§2.2). The robot
// never sees the opponent's rods: what it sees is how its action ended.
// After an action, the hypotheses whose playout predicted that end (a goal
// for, a goal against, the opponent gaining control, or the robot's next
// planning state) share one count in the situation the action started in.
// A situation is the decision's module and rod.
#pragma once

#include <optional>
#include <vector>

#include "kicker/env/mdp/mdp_module.h"
#include "kicker/env/mdp/mdp_state.h"

namespace kicker {

// how a playout, or the real action, ended
enum class Outcome { GoalFor, GoalAgainst, OpponentControl, RobotControl, Undecided };
const char* outcome_name(Outcome o);
// the outcome of an action whose module ended in `next`
Outcome outcome_of(MdpState next);

class ReactionCounts {
 public:
  ReactionCounts(int hypotheses, double prior_count);

  // the situation of a decision at `state` (a robot decision state)
  static int situation(MdpState state);
  static constexpr int kSituations = 4 * 4;  // module × rod

  // P(hypothesis | situation), the counts normalized
  double probability(int situation, int hypothesis) const;
  // the action ended in `seen`; predicted[h]: what hypothesis h's playout
  // predicted. Matching hypotheses share one count; none matching: nothing.
  void count(int situation, const std::vector<Outcome>& predicted, Outcome seen);
  double total(int situation) const;
  int hypotheses() const { return hypotheses_; }

 private:
  int hypotheses_;
  std::vector<double> counts_;  // [situation * hypotheses_ + h]
};

}  // namespace kicker
