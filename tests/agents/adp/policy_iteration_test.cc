// PolicyIteration against small MDPs solved by hand (thesis Fig. 4.3,
// Eq. 4.2), on the StarKick model with γ = 0.95 and step reward −0.001.
#include "kicker/agents/adp/policy_iteration.h"

#include <gtest/gtest.h>

#include "adp_test_util.h"

namespace kicker {
namespace {

using test::A;
using test::S;

constexpr double g = 0.95, r = -0.001;

struct Fixture {
  MdpModel model{DribbleForm::Combined};
  AdpConfig config;
  TransitionTable table{model, config};
  NormalizedModel nm{table};
  PolicyIteration pi{table, config.gamma, Rewards{}};
  void add(std::string_view s, std::string_view a, std::string_view next, int times) {
    for (int i = 0; i < times; ++i) ASSERT_TRUE(table.add(S(s), A(model, a), S(next)));
  }
  SolveStats solve() {
    nm.update_all(table, config);
    pi.invalidate();
    return pi.solve(nm, config.planner);
  }
  std::string policy(std::string_view s) {
    int row = pi.policy_row(S(s));
    MdpState st = S(s);
    return std::string(model.action_name(model.actions(st)[static_cast<std::size_t>(row - table.first_row(st))]));
  }
};

TEST(PolicyIteration, GoalStatesKeepTheirRewards) {
  Fixture f;
  f.solve();
  EXPECT_DOUBLE_EQ(f.pi.utility(kOpponentGoal), 1.0);
  EXPECT_DOUBLE_EQ(f.pi.utility(kOwnGoal), -1.0);
  EXPECT_EQ(f.pi.policy_row(kOwnGoal), -1);
}

TEST(PolicyIteration, UntrainedTableIsSolvedByHand) {
  Fixture f;
  SolveStats st = f.solve();
  EXPECT_TRUE(st.converged);
  // every kick optimistic: a kick start state is one step from the goal
  const double kick = r + g * 1.0;
  EXPECT_NEAR(f.pi.utility(S("StillAttackerMiddle")), kick, 1e-8);
  EXPECT_NEAR(f.pi.utility(S("RollingDefenderLeft0")), kick, 1e-8);
  // a dribble reaches its kick start state for sure: two steps
  EXPECT_NEAR(f.pi.utility(S("DefenderLeft1NegativeLock")), r + g * kick, 1e-8);
  // the opponent's rods pass on and its attacker scores
  const double att = r + g * -1.0, mid = r + g * att, def = r + g * mid;
  EXPECT_NEAR(f.pi.utility(S("OpponentAttacker")), att, 1e-8);
  EXPECT_NEAR(f.pi.utility(S("OpponentMidfield")), mid, 1e-8);
  EXPECT_NEAR(f.pi.utility(S("OpponentDefender")), def, 1e-8);
}

TEST(PolicyIteration, LearnedKickOddsChooseBetweenKickingAndDribbling) {
  Fixture f;
  // KickImmediately (N_e 10): kicking at once scores 6 of 10, else the
  // opponent attacker has the ball; DoNothing lets the ball be stopped in
  // a DribbleStart state, whose dribbles are still optimistic
  f.add("RollingAttackerMiddle", "KickFastForward", "OpponentGoal", 6);
  f.add("RollingAttackerMiddle", "KickFastForward", "OpponentAttacker", 4);
  f.add("RollingAttackerMiddle", "DoNothing", "AttackerMiddleKickableStill", 10);
  f.solve();
  const double att = r + g * -1.0;
  const double kick_now = 0.6 * 1.0 + 0.4 * att;
  const double dribble_start = r + g * (r + g * 1.0);
  EXPECT_NEAR(f.pi.q(f.nm, *f.model.row(S("RollingAttackerMiddle"), A(f.model, "KickFastForward"))), kick_now, 1e-8);
  EXPECT_EQ(f.policy("RollingAttackerMiddle"), "DoNothing");
  EXPECT_NEAR(f.pi.utility(S("RollingAttackerMiddle")), r + g * dribble_start, 1e-8);

  // once the dribbles there are known to lose the ball, kicking at once wins
  for (MdpAction a : f.model.actions(S("AttackerMiddleKickableStill")))
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(f.table.add(S("AttackerMiddleKickableStill"), a, S("OpponentDefender")));
  f.solve();
  EXPECT_EQ(f.policy("RollingAttackerMiddle"), "KickFastForward");
  EXPECT_NEAR(f.pi.utility(S("RollingAttackerMiddle")), r + g * kick_now, 1e-8);
}

TEST(PolicyIteration, ExcludedRowsAreNeverChosen) {
  Fixture f;
  f.nm.update_all(f.table, f.config);
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(f.model.num_rows()), 1);
  int kff = *f.model.row(S("StillAttackerMiddle"), A(f.model, "KickFastForward"));
  allowed[kff] = 0;
  f.pi.solve(f.nm, f.config.planner, &allowed);
  EXPECT_NE(f.pi.policy_row(S("StillAttackerMiddle")), kff);
}

TEST(PolicyIteration, BoundedPlanningResumesToTheSameSolution) {
  Fixture a, b;
  for (Fixture* f : {&a, &b}) {
    f->add("RollingAttackerMiddle", "KickFastForward", "OpponentGoal", 6);
    f->add("RollingAttackerMiddle", "KickFastForward", "OpponentAttacker", 4);
    f->nm.update_all(f->table, f->config);
  }
  a.pi.solve(a.nm, a.config.planner);
  int calls = 0;
  while (!b.pi.plan(b.nm, PlanBudget::of_sweeps(1), b.config.planner)) ++calls;
  EXPECT_GT(calls, 2) << "the budget really bounded the work";
  EXPECT_EQ(a.pi.policy_rows(), b.pi.policy_rows());
  for (MdpState s : all_states()) EXPECT_NEAR(a.pi.utility(s), b.pi.utility(s), 1e-8);
}

}  // namespace
}  // namespace kicker
