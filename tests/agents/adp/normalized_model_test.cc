// NormalizedModel: the exploration function and both weightings against
// worked examples (thesis Eq. 4.3, §5.3, Fig. 5.14).
#include "kicker/agents/adp/normalized_model.h"

#include <random>

#include <gtest/gtest.h>

#include "adp_test_util.h"

namespace kicker {
namespace {

using test::A;
using test::S;

struct Fixture {
  MdpModel model{DribbleForm::Combined};
  AdpConfig config;
  TransitionTable table{model, config};
  NormalizedModel nm{table};
  int row(std::string_view s, std::string_view a) { return *model.row(S(s), A(model, a)); }
  double p(int r, std::string_view next) {
    auto cols = nm.next_states(r);
    auto probs = nm.probabilities(r);
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == S(next).id) return probs[k];
    return 0;
  }
  void add(std::string_view s, std::string_view a, std::string_view next, int times = 1) {
    for (int i = 0; i < times; ++i) ASSERT_TRUE(table.add(S(s), A(model, a), S(next)));
  }
};

TEST(NormalizedModel, UntriedDribbleIsAssumedToSucceed) {
  Fixture f;
  f.nm.update_all(f.table, f.config);
  int r = f.row("AttackerMiddleNegativeLock", "Dribble(StillAttackerLeft0)");
  EXPECT_TRUE(f.nm.optimistic(r));
  EXPECT_DOUBLE_EQ(f.p(r, "StillAttackerLeft0"), 1.0);
}

TEST(NormalizedModel, UntriedKicksAndDoNothingAreAssumedToScore) {
  Fixture f;
  f.nm.update_all(f.table, f.config);
  EXPECT_DOUBLE_EQ(f.p(f.row("RollingAttackerMiddle", "KickFastForward"), "OpponentGoal"), 1.0);
  EXPECT_DOUBLE_EQ(f.p(f.row("RollingAttackerMiddle", "DoNothing"), "OpponentGoal"), 1.0);
  EXPECT_DOUBLE_EQ(f.p(f.row("StillMidfieldLeft1", "KickSlowRight"), "OpponentGoal"), 1.0);
}

TEST(NormalizedModel, UntriedOpponentRodsPassOnAndTheAttackerScores) {
  Fixture f;
  f.nm.update_all(f.table, f.config);
  EXPECT_DOUBLE_EQ(f.p(f.row("OpponentDefender", "SoftBlock"), "OpponentMidfield"), 1.0);
  EXPECT_DOUBLE_EQ(f.p(f.row("OpponentMidfield", "SoftBlock"), "OpponentAttacker"), 1.0);
  EXPECT_DOUBLE_EQ(f.p(f.row("OpponentAttacker", "SoftBlock"), "OwnGoal"), 1.0);
}

TEST(NormalizedModel, CountsReplaceTheAssumptionAtTheWellLearnedThreshold) {
  Fixture f;
  // DribbleKick: N_e = 5
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender", 4);
  f.nm.update_all(f.table, f.config);
  int r = f.row("StillAttackerMiddle", "KickFastForward");
  EXPECT_TRUE(f.nm.optimistic(r)) << "4 < 5 counts";
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentGoal");
  f.nm.update_dirty(f.table, f.config);
  EXPECT_FALSE(f.nm.optimistic(r));
  EXPECT_DOUBLE_EQ(f.p(r, "OpponentDefender"), 0.8);
  EXPECT_DOUBLE_EQ(f.p(r, "OpponentGoal"), 0.2);
  EXPECT_EQ(f.nm.next_states(r).size(), 2u);
}

TEST(NormalizedModel, StatisticsFillAnUntriedPairWithTheSameActionsOutcomesFromTheRodsOtherStates) {
  Fixture f;
  f.config.untried = Untried::Statistics;
  // DribbleKick (N_e = 5): KickFastForward from the attacker's middle,
  // well learned: 3 of 5 lost to the opponent's defender, 2 scored
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender", 3);
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentGoal", 2);
  // tried once from Left0, and scored
  f.add("StillAttackerLeft0", "KickFastForward", "OpponentGoal");
  f.nm.update_all(f.table, f.config);
  const int left = f.row("StillAttackerLeft0", "KickFastForward");
  EXPECT_FALSE(f.nm.optimistic(left));
  // its 1 count, filled up to 5 with the pool's 6 (3 lost, 3 scored): 4 × 3/6 each
  EXPECT_DOUBLE_EQ(f.p(left, "OpponentGoal"), (1 + 4 * 3.0 / 6) / 5);
  EXPECT_DOUBLE_EQ(f.p(left, "OpponentDefender"), (4 * 3.0 / 6) / 5);
  // never tried from Right1: the pool alone
  const int right = f.row("StillAttackerRight1", "KickFastForward");
  EXPECT_DOUBLE_EQ(f.p(right, "OpponentGoal"), 0.5);
  // another rod's kick is another pool, still below its threshold: optimistic
  const int mid = f.row("StillMidfieldMiddle", "KickFastForward");
  EXPECT_TRUE(f.nm.optimistic(mid));
  EXPECT_DOUBLE_EQ(f.p(mid, "OpponentGoal"), 1.0);
  // a new count anywhere in the pool reaches every untried row of it
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender", 2);
  f.nm.update_dirty(f.table, f.config);
  EXPECT_DOUBLE_EQ(f.p(right, "OpponentGoal"), 3.0 / 8);
}

TEST(NormalizedModel, StatisticsStayOptimisticWhileThePoolIsBelowTheThreshold) {
  Fixture f;
  f.config.untried = Untried::Statistics;
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender", 4);
  f.nm.update_all(f.table, f.config);
  EXPECT_TRUE(f.nm.optimistic(f.row("StillAttackerRight1", "KickFastForward")));
  EXPECT_TRUE(f.nm.optimistic(f.row("StillAttackerMiddle", "KickFastForward")));
}

TEST(NormalizedModel, BlockedWeightingIsPlainCounts) {
  Fixture f;
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentGoal", 8);
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender", 2);
  f.nm.update_all(f.table, f.config);
  int r = f.row("StillAttackerMiddle", "KickFastForward");
  EXPECT_DOUBLE_EQ(f.p(r, "OpponentGoal"), 0.8);
  EXPECT_DOUBLE_EQ(f.p(r, "OpponentDefender"), 0.2);
}

TEST(NormalizedModel, DynamicKickWeightingGivesTheNewestThree15And10And5Percent) {
  Fixture f;
  f.config.weighting = Weighting::Dynamic;
  // oldest first: 7 goals, then goal, goal, and the newest a save by the defender
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentGoal", 7);
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender");
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentGoal");
  f.add("StillAttackerMiddle", "KickFastForward", "OpponentDefender");
  f.nm.update_all(f.table, f.config);
  int r = f.row("StillAttackerMiddle", "KickFastForward");
  // 10 counts: 8 goals, 2 saves; newest save 15%, goal 10%, save 5%
  EXPECT_NEAR(f.p(r, "OpponentDefender"), 0.7 * 0.2 + 0.15 + 0.05, 1e-12);
  EXPECT_NEAR(f.p(r, "OpponentGoal"), 0.7 * 0.8 + 0.10, 1e-12);
}

TEST(NormalizedModel, DynamicOpponentWeightingGivesTheLastTen30Percent) {
  Fixture f;
  f.config.weighting = Weighting::Dynamic;
  f.add("OpponentAttacker", "SoftBlock", "OwnGoal", 30);
  f.add("OpponentAttacker", "SoftBlock", "OpponentMidfield", 10);  // the last ten
  f.nm.update_all(f.table, f.config);
  int r = f.row("OpponentAttacker", "SoftBlock");
  EXPECT_NEAR(f.p(r, "OpponentMidfield"), 0.7 * 0.25 + 0.3, 1e-12);
  EXPECT_NEAR(f.p(r, "OwnGoal"), 0.7 * 0.75, 1e-12);
}

TEST(NormalizedModel, DynamicWithFewerRecentTransitionsGivesThemLess) {
  Fixture f;
  f.config.weighting = Weighting::Dynamic;
  f.add("OpponentAttacker", "SoftBlock", "OwnGoal", 20);
  f.table.clear_recent();  // a new player
  f.add("OpponentAttacker", "SoftBlock", "OpponentMidfield", 2);
  f.nm.update_all(f.table, f.config);
  int r = f.row("OpponentAttacker", "SoftBlock");
  EXPECT_NEAR(f.p(r, "OpponentMidfield"), 0.94 * 2.0 / 22.0 + 0.06, 1e-12);
}

TEST(NormalizedModel, DribbleRowsAreNeverWeighted) {
  Fixture f;
  f.config.weighting = Weighting::Dynamic;
  f.add("AttackerMiddleNegativeLock", "Dribble(StillAttackerLeft0)", "StillAttackerLeft0", 2);
  f.add("AttackerMiddleNegativeLock", "Dribble(StillAttackerLeft0)", "OpponentDefender", 2);
  f.nm.update_all(f.table, f.config);
  int r = f.row("AttackerMiddleNegativeLock", "Dribble(StillAttackerLeft0)");
  EXPECT_DOUBLE_EQ(f.p(r, "OpponentDefender"), 0.5);
}

TEST(NormalizedModel, EveryRowSumsToOne) {
  Fixture f;
  f.config.weighting = Weighting::Dynamic;
  test::random_transitions(f.model, f.table, 20000, 3,
                           [&](MdpState s, MdpAction a, MdpState n) { ASSERT_TRUE(f.table.add(s, a, n)); });
  f.nm.update_all(f.table, f.config);
  for (int r = 0; r < f.nm.num_rows(); ++r) {
    double sum = 0;
    for (double p : f.nm.probabilities(r)) sum += p;
    ASSERT_NEAR(sum, 1.0, 1e-12) << "row " << r;
  }
}

}  // namespace
}  // namespace kicker
