// ReactionCounts: reaction probabilities learned by counting what the
// opponent was seen to do (thesis §2.2): the expected count of each
// reaction, given how the robot's action ended.
#include "kicker/agents/planning/reaction_counts.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(ReactionCounts, StartsUniformFromThePrior) {
  ReactionCounts c(3, 1.0);
  for (int h = 0; h < 3; ++h) EXPECT_DOUBLE_EQ(c.probability(0, h), 1.0 / 3);
}

using Predictions = std::vector<std::optional<Prediction>>;
Prediction ends(Outcome o, double seconds = 0.3) { return Prediction{o, seconds}; }

TEST(ReactionCounts, TheHypothesesThatPredictedWhatWasSeenShareOneCountByTheirProbabilities) {
  ReactionCounts c(3, 1.0);
  const int s = ReactionCounts::situation(*state_from_name("StillAttackerMiddle"));
  const Predictions blocked_shot{ends(Outcome::GoalFor), ends(Outcome::OpponentControl), ends(Outcome::OpponentControl)};
  c.count(s, blocked_shot, Outcome::OpponentControl, 0.3);
  EXPECT_DOUBLE_EQ(c.total(s), 4.0);
  EXPECT_DOUBLE_EQ(c.probability(s, 0), 1.0 / 4);
  EXPECT_DOUBLE_EQ(c.probability(s, 1), 1.5 / 4);
  EXPECT_DOUBLE_EQ(c.probability(s, 2), 1.5 / 4);
  // a goal now: hypothesis 0 alone predicted it and takes the whole count
  c.count(s, blocked_shot, Outcome::GoalFor, 0.3);
  EXPECT_DOUBLE_EQ(c.probability(s, 0), 2.0 / 5);
  // hypotheses 0 and 1 predicted the next goal: 0, now the more probable, takes more of it
  c.count(s, {ends(Outcome::GoalFor), ends(Outcome::GoalFor), ends(Outcome::OpponentControl)}, Outcome::GoalFor, 0.3);
  EXPECT_DOUBLE_EQ(c.probability(s, 0), (2.0 + 2.0 / 3.5) / 6);
  EXPECT_DOUBLE_EQ(c.probability(s, 1), (1.5 + 1.5 / 3.5) / 6);
}

TEST(ReactionCounts, TheOpponentItPlaysTakesTheProbabilityWhereOthersPredictedAsOftenAsNot) {
  // the true reaction (0) predicts every end; another (1) every other one.
  // Equal shares of each count would leave 1 with 6 of 22; ends both
  // predicted say nothing, so it keeps its prior alone
  ReactionCounts c(2, 1.0);
  for (int i = 0; i < 20; ++i) {
    const Outcome seen = i % 2 ? Outcome::GoalFor : Outcome::OpponentControl;
    c.count(0, {ends(seen), ends(i % 4 < 2 ? seen : Outcome::RobotControl)}, seen, 0.3);
  }
  EXPECT_GT(c.probability(0, 0), 0.85);
}

TEST(ReactionCounts, AnEndEveryHypothesisPredictedSaysNothingAboutWhichReacted) {
  ReactionCounts c(2, 1.0);
  c.count(3, {ends(Outcome::GoalFor), ends(Outcome::GoalFor)}, Outcome::GoalFor, 0.3);
  EXPECT_DOUBLE_EQ(c.total(3), 2.0);
}

TEST(ReactionCounts, AnEndNoHypothesisPredictedCountsNothing) {
  ReactionCounts c(2, 1.0);
  c.count(3, {ends(Outcome::GoalFor), ends(Outcome::Undecided, 0.5)}, Outcome::RobotControl, 0.2);
  EXPECT_DOUBLE_EQ(c.total(3), 2.0);
}

TEST(ReactionCounts, APlayoutStoppedAtItsHorizonPredictsAnActionThatRanLonger) {
  const Prediction horizon = ends(Outcome::Undecided, 0.5);
  EXPECT_TRUE(predicts(horizon, Outcome::RobotControl, 0.8));
  EXPECT_FALSE(predicts(horizon, Outcome::RobotControl, 0.3));
  ReactionCounts c(2, 1.0);
  c.count(3, {horizon, ends(Outcome::OpponentControl)}, Outcome::GoalFor, 1.2);
  EXPECT_DOUBLE_EQ(c.probability(3, 0), 2.0 / 3);
}

TEST(ReactionCounts, AHypothesisWithoutAPredictionIsLeftOut) {
  ReactionCounts c(3, 1.0);
  c.count(3, {std::nullopt, ends(Outcome::GoalFor), ends(Outcome::OpponentControl)}, Outcome::GoalFor, 0.3);
  EXPECT_DOUBLE_EQ(c.total(3), 4.0);
  EXPECT_DOUBLE_EQ(c.probability(3, 1), 2.0 / 4);
  // with only one prediction it could not be told from another: nothing
  c.count(3, {std::nullopt, std::nullopt, ends(Outcome::GoalFor)}, Outcome::GoalFor, 0.3);
  EXPECT_DOUBLE_EQ(c.total(3), 4.0);
}

TEST(ReactionCounts, SituationsAreCountedApart) {
  ReactionCounts c(2, 1.0);
  const int attacker = ReactionCounts::situation(*state_from_name("StillAttackerMiddle"));
  const int defender = ReactionCounts::situation(*state_from_name("StillDefenderMiddle"));
  ASSERT_NE(attacker, defender);
  c.count(attacker, {ends(Outcome::GoalFor), ends(Outcome::OpponentControl)}, Outcome::GoalFor, 0.3);
  EXPECT_DOUBLE_EQ(c.probability(defender, 0), 0.5);
  EXPECT_GT(c.probability(attacker, 0), 0.5);
}

TEST(ReactionCounts, TheEndOfAnActionIsItsOutcome) {
  EXPECT_EQ(outcome_of(kOpponentGoal), Outcome::GoalFor);
  EXPECT_EQ(outcome_of(kOwnGoal), Outcome::GoalAgainst);
  EXPECT_EQ(outcome_of(*state_from_name("OpponentDefender")), Outcome::OpponentControl);
  EXPECT_EQ(outcome_of(*state_from_name("StillAttackerMiddle")), Outcome::RobotControl);
}

TEST(ReactionCounts, RejectsAMalformedCount) {
  EXPECT_THROW(ReactionCounts(0, 1.0), std::invalid_argument);
  EXPECT_THROW(ReactionCounts(2, 0.0), std::invalid_argument);
  ReactionCounts c(2, 1.0);
  EXPECT_THROW(c.count(0, {ends(Outcome::GoalFor)}, Outcome::GoalFor, 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
