// LeafValue: the two leaf heuristics of the planning tree — the hand
// heuristic on the ball's position and control, and a table's utilities.
#include "kicker/agents/planning/leaf_value.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

PlannerConfig config() {
  PlannerConfig c;
  c.hand.ball_x = 0.3;
  c.hand.control = 0.2;
  return c;
}

TEST(LeafValue, HandValuesTheBallTowardsTheOpponentsGoalAndTheRobotsControl) {
  LeafValue v(config(), 1.2);
  EXPECT_DOUBLE_EQ(v.hand(0.6, Controller::Nobody), 0.3);
  EXPECT_DOUBLE_EQ(v.hand(-0.6, Controller::Nobody), -0.3);
  EXPECT_DOUBLE_EQ(v.hand(0.0, Controller::Robot), 0.2);
  EXPECT_DOUBLE_EQ(v.hand(0.0, Controller::Opponent), -0.2);
  EXPECT_DOUBLE_EQ(v.hand(5.0, Controller::Nobody), 0.3);  // clipped at the goal line
  EXPECT_GT(v.hand(0.3, Controller::Robot), v.hand(-0.3, Controller::Robot));
}

TEST(LeafValue, GoalsAreWorthOneUnderBothHeuristics) {
  std::vector<double> u(static_cast<std::size_t>(kNumMdpStates), 0.5);
  for (const LeafValue& v : {LeafValue(config(), 1.2), LeafValue(config(), 1.2, u)}) {
    PlayoutResult r;
    r.outcome = Outcome::GoalFor;
    EXPECT_DOUBLE_EQ(v(r), 1.0);
    r.outcome = Outcome::GoalAgainst;
    EXPECT_DOUBLE_EQ(v(r), -1.0);
  }
}

TEST(LeafValue, TableValuesTheStateALeafReachedAndHandWhereItReachedNone) {
  std::vector<double> u(static_cast<std::size_t>(kNumMdpStates), 0.0);
  const MdpState opp = *state_from_name("OpponentAttacker");
  u[static_cast<std::size_t>(opp.id)] = -0.7;
  LeafValue v(config(), 1.2, u);
  PlayoutResult r;
  r.outcome = Outcome::OpponentControl;
  r.end_state = opp;
  r.ball_x = 0.6;
  EXPECT_DOUBLE_EQ(v(r), -0.7);
  r.outcome = Outcome::Undecided;
  r.end_state.reset();
  r.controller = Controller::Robot;
  EXPECT_DOUBLE_EQ(v(r), 0.3 + 0.2);
  EXPECT_THROW(LeafValue(config(), 1.2, std::vector<double>(3, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
