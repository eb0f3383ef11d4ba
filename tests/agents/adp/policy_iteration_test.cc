// PolicyIteration against small MDPs solved by hand (thesis Fig. 4.3,
// Eq. 4.2), on the StarKick model with γ = 0.95 and step reward −0.001.
// The planner keeps T in single precision: values agree to 1e-6.
#include "kicker/agents/adp/policy_iteration.h"

#include <random>

#include <gtest/gtest.h>

#include "adp_test_util.h"

namespace kicker {
namespace {

using test::A;
using test::S;

constexpr double g = 0.95, step = -0.001;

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
    return std::string(model.action_name(table.row_action(pi.policy_row(S(s)))));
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
  const double kick = step + g * 1.0;
  EXPECT_NEAR(f.pi.utility(S("StillAttackerMiddle")), kick, 1e-8);
  EXPECT_NEAR(f.pi.utility(S("RollingDefenderLeft0")), kick, 1e-8);
  // a dribble reaches its kick start state for sure: two steps
  EXPECT_NEAR(f.pi.utility(S("DefenderLeft1NegativeLock")), step + g * kick, 1e-8);
  // the opponent's rods pass on and its attacker scores
  const double att = step + g * -1.0, mid = step + g * att, def = step + g * mid;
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
  const double att = step + g * -1.0;
  const double kick_now = 0.6 * 1.0 + 0.4 * att;
  const double dribble_start = step + g * (step + g * 1.0);
  EXPECT_NEAR(f.pi.q(f.nm, *f.model.row(S("RollingAttackerMiddle"), A(f.model, "KickFastForward"))), kick_now, 1e-6);
  EXPECT_EQ(f.policy("RollingAttackerMiddle"), "DoNothing");
  EXPECT_NEAR(f.pi.utility(S("RollingAttackerMiddle")), step + g * dribble_start, 1e-8);

  // once the dribbles there are known to lose the ball, kicking at once wins
  for (MdpAction a : f.model.actions(S("AttackerMiddleKickableStill")))
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(f.table.add(S("AttackerMiddleKickableStill"), a, S("OpponentDefender")));
  f.solve();
  EXPECT_EQ(f.policy("RollingAttackerMiddle"), "KickFastForward");
  EXPECT_NEAR(f.pi.utility(S("RollingAttackerMiddle")), step + g * kick_now, 1e-6);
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

namespace kicker {
namespace {

TEST(PolicyIteration, ExactEvaluationAndSweepsAgree) {
  MdpModel model(DribbleForm::Single);
  AdpConfig config;
  TransitionTable table(model, config);
  test::random_transitions(model, table, 30000, 9, [&](MdpState s, MdpAction a, MdpState n) { ASSERT_TRUE(table.add(s, a, n)); });
  NormalizedModel nm(table);
  nm.update_all(table, config);
  PolicyIteration exact(table, config.gamma, Rewards{}), sweeps(table, config.gamma, Rewards{});
  SolveStats se = exact.solve(nm, config.planner);
  AdpConfig::Planner p = config.planner;
  p.exact_evaluation = false;
  SolveStats ss = sweeps.solve(nm, p);
  EXPECT_TRUE(se.converged && ss.converged);
  EXPECT_GT(se.exact, 0);
  EXPECT_EQ(se.sweeps, 0);
  EXPECT_GT(ss.sweeps, 0);
  EXPECT_EQ(exact.policy_rows(), sweeps.policy_rows());
  for (MdpState s : all_states()) EXPECT_NEAR(exact.utility(s), sweeps.utility(s), 1e-7);
}

TEST(PolicyIteration, ExpectationInSinglePrecisionEqualsTheSparseSum) {
  MdpModel model(DribbleForm::Single);
  AdpConfig config;
  TransitionTable table(model, config);
  test::random_transitions(model, table, 50000, 4, [&](MdpState s, MdpAction a, MdpState n) { ASSERT_TRUE(table.add(s, a, n)); });
  std::mt19937_64 rng(4);
  NormalizedModel nm(table);
  nm.update_all(table, config);
  std::vector<double> u(kNumMdpStates);
  for (double& x : u) x = std::uniform_real_distribution<double>(-1, 1)(rng);
  for (int r = 0; r < nm.num_rows(); ++r) {
    double sparse = 0;
    auto c = nm.next_states(r);
    auto p = nm.probabilities(r);
    for (std::size_t k = 0; k < c.size(); ++k) sparse += p[k] * u[static_cast<std::size_t>(c[k])];
    ASSERT_NEAR(nm.expect(r, u.data()), sparse, 1e-6) << "row " << r;  // T in single precision
  }
}

// the sweeps read a copy of the policy's rows: a model updated since, or a
// new policy, is seen by the next sweep (no stale copy)
TEST(PolicyIteration, ASweepSeesTheModelAsItIsNow) {
  MdpModel model(DribbleForm::Combined);
  AdpConfig config;
  TransitionTable table(model, config);
  test::random_transitions(model, table, 20000, 3, [&](MdpState s, MdpAction a, MdpState n) { ASSERT_TRUE(table.add(s, a, n)); });
  NormalizedModel nm(table);
  nm.update_all(table, config);
  PolicyIteration pi(table, config.gamma, Rewards{});
  pi.solve(nm, config.planner);
  // more counts: the model changes, the policy rows and utilities stay
  test::random_transitions(model, table, 20000, 4, [&](MdpState s, MdpAction a, MdpState n) { ASSERT_TRUE(table.add(s, a, n)); });
  nm.update_dirty(table, config);
  std::vector<double> u = pi.utilities();
  pi.evaluate_sweep(nm);
  // one Gauss–Seidel sweep by hand on the updated model
  const std::vector<int>& rows = pi.policy_rows();
  for (int s = 0; s < kNumMdpStates; ++s) {
    if (rows[static_cast<std::size_t>(s)] < 0) continue;
    u[static_cast<std::size_t>(s)] = Rewards{}.of(MdpState{s}) + config.gamma * nm.expect(rows[static_cast<std::size_t>(s)], u.data());
    ASSERT_NEAR(pi.utility(MdpState{s}), u[static_cast<std::size_t>(s)], 1e-12) << state_name(MdpState{s});
  }
}

// the improvement's all-rows expectation (pattern groups) is the per-row
// one, for every fill of a row: untried (optimistic), partly and fully counted
TEST(PolicyIteration, ExpectationOverPatternGroupsEqualsThePerRowOne) {
  for (DribbleForm form : {DribbleForm::Single, DribbleForm::Combined, DribbleForm::TargetList}) {
    MdpModel model(form);
    AdpConfig config;
    config.weighting = Weighting::Dynamic;
    TransitionTable table(model, config);
    test::random_transitions(model, table, 20000, 5, [&](MdpState s, MdpAction a, MdpState n) { ASSERT_TRUE(table.add(s, a, n)); });
    std::mt19937_64 rng(5);
    NormalizedModel nm(table);
    nm.update_all(table, config);
    std::vector<double> u(kNumMdpStates), q(static_cast<std::size_t>(nm.num_rows()), 99.0);
    for (double& x : u) x = std::uniform_real_distribution<double>(-1, 1)(rng);
    nm.expect_all(u.data(), q.data());
    int optimistic = 0;
    for (int r = 0; r < nm.num_rows(); ++r) {
      optimistic += nm.optimistic(r);
      ASSERT_NEAR(q[static_cast<std::size_t>(r)], nm.expect(r, u.data()), 1e-12) << dribble_form_name(form) << " row " << r;
    }
    EXPECT_GT(optimistic, 0);
    EXPECT_LT(optimistic, nm.num_rows());
  }
}

}  // namespace
}  // namespace kicker
