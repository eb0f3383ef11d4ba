// ReactionCounts: reaction probabilities learned by counting what the
// opponent was seen to do (thesis §2.2).
#include "kicker/agents/planning/reaction_counts.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(ReactionCounts, StartsUniformFromThePrior) {
  ReactionCounts c(3, 1.0);
  for (int h = 0; h < 3; ++h) EXPECT_DOUBLE_EQ(c.probability(0, h), 1.0 / 3);
}

TEST(ReactionCounts, TheHypothesesThatPredictedWhatWasSeenShareOneCount) {
  ReactionCounts c(3, 1.0);
  const int s = ReactionCounts::situation(*state_from_name("StillAttackerMiddle"));
  c.count(s, {Outcome::GoalFor, Outcome::OpponentControl, Outcome::OpponentControl}, Outcome::OpponentControl);
  EXPECT_DOUBLE_EQ(c.total(s), 4.0);
  EXPECT_DOUBLE_EQ(c.probability(s, 0), 1.0 / 4);
  EXPECT_DOUBLE_EQ(c.probability(s, 1), 1.5 / 4);
  EXPECT_DOUBLE_EQ(c.probability(s, 2), 1.5 / 4);
  // ten goals seen: the hypothesis that predicted them grows most probable
  for (int i = 0; i < 10; ++i)
    c.count(s, {Outcome::GoalFor, Outcome::OpponentControl, Outcome::OpponentControl}, Outcome::GoalFor);
  EXPECT_GT(c.probability(s, 0), 0.7);
}

TEST(ReactionCounts, AnEndNoHypothesisPredictedCountsNothing) {
  ReactionCounts c(2, 1.0);
  c.count(3, {Outcome::GoalFor, Outcome::Undecided}, Outcome::RobotControl);
  EXPECT_DOUBLE_EQ(c.total(3), 2.0);
}

TEST(ReactionCounts, SituationsAreCountedApart) {
  ReactionCounts c(2, 1.0);
  const int attacker = ReactionCounts::situation(*state_from_name("StillAttackerMiddle"));
  const int defender = ReactionCounts::situation(*state_from_name("StillDefenderMiddle"));
  ASSERT_NE(attacker, defender);
  c.count(attacker, {Outcome::GoalFor, Outcome::OpponentControl}, Outcome::GoalFor);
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
  EXPECT_THROW(c.count(0, {Outcome::GoalFor}, Outcome::GoalFor), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
