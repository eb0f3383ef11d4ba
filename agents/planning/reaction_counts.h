// ReactionCounts: how probable each reaction hypothesis is, learned by
// counting what the opponent was seen to do in each situation, as the
// thesis's planner learned its reaction probabilities (§2.2). The robot
// never sees the opponent's rods: what it sees is how its action ended (a
// goal for, a goal against, the opponent gaining control, the robot's next
// planning state) and how long it ran. After an action, the hypotheses whose
// playout predicted that end share one count in the situation the action
// started in, each in proportion to its probability there: the expected
// count of each reaction, given what was seen (the E step of counting an
// unseen cause). An end every hypothesis predicted, or none did, says
// nothing about which one reacted, and counts nothing. A hypothesis with
// no prediction (the tree did not branch on it, or its playout did not play
// the action) is left out of the count. A situation is the decision's
// module and rod.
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

// what a hypothesis's playout predicted for the action: its outcome, and
// the s of play after which it ended (Undecided: the horizon, the action
// still running then)
struct Prediction {
  Outcome outcome = Outcome::Undecided;
  double seconds = 0;
};
// the real action, having ended in `seen` after `seconds`, is what `p`
// predicted: the same end, or an action still running when p's playout stopped
bool predicts(const Prediction& p, Outcome seen, double seconds);

class ReactionCounts {
 public:
  ReactionCounts(int hypotheses, double prior_count);

  // the situation of a decision at `state` (a robot decision state)
  static int situation(MdpState state);
  static constexpr int kSituations = 4 * 4;  // module × rod

  // P(hypothesis | situation), the counts normalized
  double probability(int situation, int hypothesis) const;
  // the action ended in `seen` after `seconds` of play; predicted[h]: what
  // hypothesis h's playout predicted (none: left out). The matching
  // hypotheses share one count by their probabilities; all or none of
  // those with a prediction matching: nothing.
  void count(int situation, const std::vector<std::optional<Prediction>>& predicted, Outcome seen, double seconds);
  double total(int situation) const;
  // of everything counted in every situation (the prior left out), the
  // share of hypothesis h: 0 for each while nothing has been counted
  double counted_share(int hypothesis) const;
  int hypotheses() const { return hypotheses_; }

 private:
  int hypotheses_;
  double prior_;
  std::vector<double> counts_;  // [situation * hypotheses_ + h]
};

}  // namespace kicker
