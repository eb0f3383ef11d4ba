// The four modules (thesis §5.1.3, Fig. 5.10, 5.12; SPEC §5): start sets,
// the fixed actions of the kick and opponent modules, the Loose mapping of
// a dribble, and the thesis's own totals.
#include "kicker/env/mdp/mdp_module.h"

#include <gtest/gtest.h>

#include <optional>
#include <set>

#include "kicker/env/world/geometry.h"
#include "mdp_test_util.h"

namespace kicker {
namespace {

using test::kRods;

constexpr Module kModules[] = {Module::Opponent, Module::KickImmediately, Module::DribbleKick, Module::Dribble};

TEST(MdpModule, NamesRoundTrip) {
  for (Module m : kModules) EXPECT_EQ(module_from_name(module_name(m)), m);
  EXPECT_STREQ(module_name(Module::DribbleKick), "DribbleKick");
  EXPECT_FALSE(module_from_name("Kick"));
}

TEST(MdpModule, StartSetsAreTheThesisSets) {
  EXPECT_EQ(module_start_set(Module::Opponent), StateSet::OpponentStart);
  EXPECT_EQ(module_start_set(Module::KickImmediately), StateSet::KickImmediatelyStart);
  EXPECT_EQ(module_start_set(Module::DribbleKick), StateSet::KickStart);
  EXPECT_EQ(module_start_set(Module::Dribble), StateSet::DribbleStart);
}

TEST(MdpModule, EveryStateButTheGoalsStartsExactlyOneModule) {
  for (MdpState s : all_states()) {
    std::optional<Module> m = module_of(s);
    EXPECT_EQ(m.has_value(), !is_terminal(s)) << state_name(s);
    if (m) {
      EXPECT_TRUE(in_set(s, module_start_set(*m))) << state_name(s);
    }
  }
}

TEST(MdpModule, OpponentOnlySoftBlocks) {
  std::span<const BasicAction> a = module_basic_actions(Module::Opponent);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], BasicAction::SoftBlock);
}

TEST(MdpModule, KickImmediatelyKicksFastForwardOrDoesNothing) {
  std::span<const BasicAction> a = module_basic_actions(Module::KickImmediately);
  EXPECT_EQ(std::set<BasicAction>(a.begin(), a.end()),
            (std::set<BasicAction>{BasicAction::KickFastForward, BasicAction::DoNothing}));
}

TEST(MdpModule, DribbleKickHasAllSixKickActions) {
  std::span<const BasicAction> a = module_basic_actions(Module::DribbleKick);
  EXPECT_EQ(std::set<BasicAction>(a.begin(), a.end()),
            std::set<BasicAction>(kick_actions().begin(), kick_actions().end()));
  EXPECT_TRUE(module_basic_actions(Module::Dribble).empty());  // depends on the form: MdpModel
}

// ---- the Loose mapping --------------------------------------------------------

// the rod nearest to robot rod `rod` strictly behind (dir −1) or ahead
// (dir +1) of it along x, of either team (or the opponent's only)
struct Neighbour {
  Team team;
  RodRole role;
};
std::optional<Neighbour> neighbour(RodRole rod, int dir, bool opponent_only) {
  const TableConfig& t = test::shipped_table();
  const double x0 = rod_x(t, Team::Robot, rod);
  std::optional<Neighbour> best;
  double best_d = 1e9;
  for (Team team : {Team::Robot, Team::Opponent}) {
    if (opponent_only && team == Team::Robot) continue;
    for (RodRole r : kRods) {
      double d = (rod_x(t, team, r) - x0) * dir;
      if (d > 0 && d < best_d) {
        best_d = d;
        best = Neighbour{team, r};
      }
    }
  }
  return best;
}

// the state "a rod of this team gains the ball" stands for in the Loose
// mapping: an opponent rod's OpponentStart state, a robot rod rolling in Middle
MdpState gains(Neighbour n) {
  if (n.team == Team::Opponent) return opponent_state(n.role);
  return *region_state(StateKind::Rolling, n.role, Region::Middle);
}

TEST(MdpModule, NegativeLooseGoesToTheNextRodTowardsTheRobotsGoal) {
  for (RodRole rod : kRods) {
    std::optional<Neighbour> n = neighbour(rod, -1, false);
    MdpState expected = n ? gains(*n) : kOwnGoal;  // nothing behind the goalkeeper but its goal
    EXPECT_EQ(loose_state(rod, DribbleOutcome::NegativeLoose), expected) << rod_role_name(rod);
  }
}

TEST(MdpModule, PositiveLooseGoesToTheOpponentRodAhead) {
  for (RodRole rod : kRods) {
    std::optional<Neighbour> n = neighbour(rod, +1, true);
    ASSERT_TRUE(n) << rod_role_name(rod);
    EXPECT_EQ(loose_state(rod, DribbleOutcome::PositiveLoose), gains(*n)) << rod_role_name(rod);
  }
}

TEST(MdpModule, TheThesisDefenderExampleOfFig512) {
  // "ending up with the PositiveLoose means that the end state is
  // OpponentAttacker; ending up with the NegativeLoose means that the end
  // state is Goalkeeper"
  EXPECT_EQ(state_name(loose_state(RodRole::Defender, DribbleOutcome::PositiveLoose)), "OpponentAttacker");
  MdpState neg = loose_state(RodRole::Defender, DribbleOutcome::NegativeLoose);
  EXPECT_EQ(state_info(neg).rod, RodRole::Goalkeeper);
  EXPECT_EQ(state_info(neg).team, Team::Robot);
  EXPECT_EQ(state_name(neg), "RollingGoalkeeperMiddle");
}

TEST(MdpModule, LooseStatesAreKickEndStatesNeverTheRodsOwn) {
  for (RodRole rod : kRods)
    for (DribbleOutcome o : {DribbleOutcome::NegativeLoose, DribbleOutcome::PositiveLoose}) {
      MdpState s = loose_state(rod, o);
      EXPECT_TRUE(in_set(s, StateSet::KickEnd)) << state_name(s);
      EXPECT_FALSE(in_set(s, StateSet::DribbleStart)) << state_name(s);
      if (state_info(s).team == Team::Robot) {
        EXPECT_NE(state_info(s).rod, rod) << state_name(s);
      }
    }
}

TEST(MdpModule, OutcomeNames) {
  EXPECT_STREQ(dribble_outcome_name(DribbleOutcome::Success), "Success");
  EXPECT_STREQ(dribble_outcome_name(DribbleOutcome::NegativeLoose), "NegativeLoose");
  EXPECT_STREQ(dribble_outcome_name(DribbleOutcome::PositiveLoose), "PositiveLoose");
  EXPECT_STREQ(dribble_outcome_name(DribbleOutcome::Stopped), "Stopped");
}

// ---- the thesis's totals ------------------------------------------------------

TEST(MdpModule, ThesisTotalsAreItsDribbleCountPlus255Times111) {
  // 255 start–action pairs of Opponent, KickImmediately and DribbleKick
  const std::int64_t pairs = 3 * 1 + 18 * 2 + 36 * 6;
  EXPECT_EQ(pairs, 255);
  EXPECT_EQ(thesis_total_transitions(DribbleForm::Combined), 90 * 10 * 3 + pairs * kThesisNumKickEndStates);
  EXPECT_EQ(thesis_total_transitions(DribbleForm::Single), 90 * 80 * 28 + pairs * kThesisNumKickEndStates);
  EXPECT_FALSE(thesis_total_transitions(DribbleForm::TargetList));
  EXPECT_NE(kThesisNumKickEndStates, kNumKickEndStates);
}

}  // namespace
}  // namespace kicker
