// MdpModel (thesis §5.1, Fig. 5.10, 5.12, 5.13; SPEC §5): the actions of
// each dribble form, masks, rows and end states, the modules' sets, and the
// potential and applicable transition counts.
#include "kicker/env/mdp/mdp_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "mdp_test_util.h"

namespace kicker {
namespace {

using test::kRods;

constexpr DribbleForm kForms[] = {DribbleForm::Combined, DribbleForm::Single, DribbleForm::TargetList};
constexpr Module kModules[] = {Module::Opponent, Module::KickImmediately, Module::DribbleKick, Module::Dribble};

const MdpModel& model(DribbleForm f) {
  static const MdpModel combined(DribbleForm::Combined), single(DribbleForm::Single),
      target_list(DribbleForm::TargetList);
  return f == DribbleForm::Combined ? combined : f == DribbleForm::Single ? single : target_list;
}

std::string form_str(DribbleForm f) { return std::string("form ") + dribble_form_name(f); }

int lists_of(RodRole rod) {
  int n = 0;
  for_each_target_list(rod, [&](std::span<const MdpState>) { ++n; });
  return n;
}

MdpAction named(const MdpModel& m, const char* name) {
  std::optional<MdpAction> a = m.action_from_name(name);
  EXPECT_TRUE(a) << name;
  return a.value_or(MdpAction{-1});
}

// ---- actions ------------------------------------------------------------------

TEST(MdpModel, TheBasicActionsKeepTheirIdsAndNamesInEveryForm) {
  for (DribbleForm f : kForms)
    for (int i = 0; i < kNumBasicActions; ++i) {
      auto b = static_cast<BasicAction>(i);
      EXPECT_EQ(model(f).action_name(to_action(b)), basic_action_name(b)) << form_str(f);
      EXPECT_EQ(model(f).action_info(to_action(b)).basic, b);
      EXPECT_TRUE(model(f).dribble_targets(to_action(b)).empty());
    }
}

TEST(MdpModel, CombinedHasOneDribbleActionPerKickStartState) {
  const MdpModel& m = model(DribbleForm::Combined);
  EXPECT_EQ(m.dribble_actions().size(), states_of(StateSet::KickStart).size());  // 36
  for (MdpAction a : m.dribble_actions()) {
    EXPECT_EQ(m.action_info(a).kind, ActionKind::Dribble);
    EXPECT_FALSE(m.action_info(a).basic);
    ASSERT_EQ(m.dribble_targets(a).size(), 1u);
  }
}

TEST(MdpModel, SingleHasEightPassActionsPerTarget) {
  const MdpModel& m = model(DribbleForm::Single);
  EXPECT_EQ(m.dribble_actions().size(), kNumPassActions * states_of(StateSet::KickStart).size());  // 288
  std::set<std::pair<int, int>> pairs;
  for (MdpAction a : m.dribble_actions()) {
    ASSERT_TRUE(m.action_info(a).basic);
    EXPECT_TRUE(is_pass(*m.action_info(a).basic));
    ASSERT_EQ(m.dribble_targets(a).size(), 1u);
    EXPECT_TRUE(pairs.emplace(static_cast<int>(*m.action_info(a).basic), m.dribble_targets(a)[0].id).second);
  }
}

TEST(MdpModel, TargetListHasEightPassActionsPerList) {
  const MdpModel& m = model(DribbleForm::TargetList);
  std::size_t lists = 0;
  for (RodRole rod : kRods) lists += static_cast<std::size_t>(lists_of(rod));
  EXPECT_EQ(lists, 3u * 30u + 12u);
  EXPECT_EQ(m.dribble_actions().size(), kNumPassActions * lists);  // 816
  for (MdpAction a : m.dribble_actions()) {
    EXPECT_FALSE(m.dribble_targets(a).empty());
    for (MdpState t : m.dribble_targets(a)) EXPECT_EQ(state_info(t).rod, m.action_info(a).rod);
  }
}

TEST(MdpModel, ActionIdsAreDenseAndNamesUniqueAndRoundTrip) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    EXPECT_EQ(m.num_actions(), kNumBasicActions + static_cast<int>(m.dribble_actions().size()));
    EXPECT_EQ(m.dribble_actions().front().id, kNumBasicActions);
    std::set<std::string> names;
    for (int i = 0; i < m.num_actions(); ++i) {
      MdpAction a{i};
      EXPECT_EQ(m.all_actions()[static_cast<std::size_t>(i)], a);
      std::string n(m.action_name(a));
      EXPECT_TRUE(names.insert(n).second) << "duplicate " << n;
      EXPECT_EQ(m.action_from_name(n), a) << n;
    }
    EXPECT_FALSE(m.action_from_name("Dribble()"));
  }
}

TEST(MdpModel, PinnedDribbleNamesNameTheirTargets) {
  MdpState t = *state_from_name("LowSpeedDefenderLeft0");
  {
    const MdpModel& m = model(DribbleForm::Combined);
    MdpAction a = named(m, "Dribble(LowSpeedDefenderLeft0)");
    EXPECT_EQ(m.dribble_targets(a)[0], t);
    // Combined actions follow the KickStartStates' order
    EXPECT_EQ(a.id, kNumBasicActions + (t.id - states_of(StateSet::KickStart)[0].id));
  }
  {
    const MdpModel& m = model(DribbleForm::Single);
    MdpAction a = named(m, "Dribble(PassLongBackRight,LowSpeedDefenderLeft0)");
    EXPECT_EQ(m.action_info(a).basic, BasicAction::PassLongBackRight);
    EXPECT_EQ(m.dribble_targets(a)[0], t);
  }
  {
    // the thesis's example of Fig. 5.8, (PassLongBack, [MiddleMoving, Right1Moving]),
    // with our region names and a direction
    const MdpModel& m = model(DribbleForm::TargetList);
    MdpAction a = named(m, "Dribble(PassLongBackRight,[LowSpeedDefenderRight1,LowSpeedDefenderRight0,"
                           "LowSpeedDefenderMiddle])");
    EXPECT_EQ(m.dribble_targets(a).size(), 3u);
    EXPECT_TRUE(m.action_from_name("Dribble(PassLongBackRight,[LowSpeedDefenderMiddle])"));
    EXPECT_FALSE(m.action_from_name("Dribble(PassLongBackRight,[LowSpeedDefenderRight1,LowSpeedDefenderMiddle])"))
        << "lists are contiguous";
    EXPECT_FALSE(m.action_from_name("Dribble(PassLongBackRight,[StillDefenderMiddle,LowSpeedDefenderLeft0])"))
        << "lists have one speed";
  }
}

// ---- masks and rows -------------------------------------------------------------

TEST(MdpModel, TheMaskIsTheListOfApplicableActions) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    for (MdpState s : all_states()) {
      std::span<const MdpAction> acts = m.actions(s);
      ActionMask mask = m.mask(s);
      EXPECT_EQ(mask.size(), m.num_actions());
      EXPECT_EQ(mask.count(), static_cast<int>(acts.size())) << state_name(s);
      EXPECT_TRUE(std::is_sorted(acts.begin(), acts.end()));
      for (MdpAction a : m.all_actions())
        EXPECT_EQ(mask.test(a), std::binary_search(acts.begin(), acts.end(), a));
    }
  }
}

TEST(MdpModel, KickAndOpponentStatesOfferTheirModulesActionsOnly) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    for (Module mod : {Module::Opponent, Module::KickImmediately, Module::DribbleKick}) {
      std::span<const BasicAction> basic = module_basic_actions(mod);
      for (MdpState s : m.module_start_states(mod)) {
        std::span<const MdpAction> acts = m.actions(s);
        ASSERT_EQ(acts.size(), basic.size()) << state_name(s);
        for (BasicAction b : basic) EXPECT_TRUE(m.mask(s).test(to_action(b))) << state_name(s);
      }
    }
  }
}

TEST(MdpModel, GoalStatesHaveNoActions) {
  for (DribbleForm f : kForms)
    for (MdpState s : states_of(StateSet::Goal)) {
      EXPECT_TRUE(model(f).actions(s).empty());
      EXPECT_FALSE(model(f).mask(s).any());
    }
}

TEST(MdpModel, DribbleStatesOfferTheirRodsDribblesAllowedByThePassRule) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    for (MdpState s : states_of(StateSet::DribbleStart)) {
      const StateInfo& si = state_info(s);
      int passes = 0;
      for (BasicAction p : pass_actions()) passes += pass_applies(p, si.kind) ? 1 : 0;
      const auto targets = static_cast<int>(rod_states(StateSet::KickStart, *si.rod).size());
      const int expected = f == DribbleForm::Combined ? targets
                           : f == DribbleForm::Single ? passes * targets
                                                      : passes * lists_of(*si.rod);
      EXPECT_EQ(static_cast<int>(m.actions(s).size()), expected) << state_name(s) << ", " << form_str(f);
      for (MdpAction a : m.actions(s)) {
        const ActionInfo& ai = m.action_info(a);
        EXPECT_EQ(ai.kind, ActionKind::Dribble);
        EXPECT_EQ(ai.rod, si.rod) << m.action_name(a) << " at " << state_name(s);
        if (ai.basic) {
          EXPECT_TRUE(pass_applies(*ai.basic, si.kind)) << m.action_name(a) << " at " << state_name(s);
        }
      }
    }
  }
}

TEST(MdpModel, RowsAreStateMajorAndCoverEveryApplicablePair) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    int next = 0;
    for (MdpState s : all_states())
      for (MdpAction a : m.actions(s)) {
        EXPECT_EQ(m.row(s, a), next);
        EXPECT_TRUE(std::equal(m.end_states(s, a).begin(), m.end_states(s, a).end(),
                               m.row_end_states(next).begin(), m.row_end_states(next).end()));
        ++next;
      }
    EXPECT_EQ(m.num_rows(), next);
    EXPECT_FALSE(m.row(kOwnGoal, to_action(BasicAction::SoftBlock)));
    EXPECT_FALSE(m.row(*state_from_name("StillDefenderMiddle"), to_action(BasicAction::SoftBlock)));
  }
}

// ---- end states -----------------------------------------------------------------

TEST(MdpModel, KickAndOpponentModulesEndInKickEndStates) {
  std::span<const MdpState> kick_end = states_of(StateSet::KickEnd);
  for (DribbleForm f : kForms)
    for (Module mod : {Module::Opponent, Module::KickImmediately, Module::DribbleKick}) {
      const MdpModel& m = model(f);
      for (MdpState s : m.module_start_states(mod))
        for (MdpAction a : m.actions(s))
          EXPECT_TRUE(std::equal(m.end_states(s, a).begin(), m.end_states(s, a).end(), kick_end.begin(),
                                 kick_end.end()));
      EXPECT_EQ(m.module_end_set(mod), StateSet::KickEnd);
    }
}

// where the time-of-possession rule gives the ball when `rod` held it too
// long: the opponent's defender after the attacker, its midfield otherwise
MdpState given_away(RodRole rod) {
  return opponent_state(rod == RodRole::Attacker ? RodRole::Defender : RodRole::Midfield);
}

TEST(MdpModel, CombinedDribbleEndsInItsTargetALooseStateStalledAtItsRodOrGivenAway) {
  const MdpModel& m = model(DribbleForm::Combined);
  for (MdpState s : states_of(StateSet::DribbleStart)) {
    RodRole rod = *state_info(s).rod;
    std::span<const MdpState> stalls = rod_states(StateSet::DribbleStart, rod);
    for (MdpAction a : m.actions(s)) {
      std::set<MdpState> expected = {m.dribble_targets(a)[0], loose_state(rod, DribbleOutcome::NegativeLoose),
                                     loose_state(rod, DribbleOutcome::PositiveLoose), given_away(rod)};
      expected.insert(stalls.begin(), stalls.end());
      std::span<const MdpState> ends = m.end_states(s, a);
      EXPECT_EQ(std::set<MdpState>(ends.begin(), ends.end()), expected);
      // the attacker and the midfield give the ball away to their forward loose
      const bool own_state = rod == RodRole::Attacker || rod == RodRole::Midfield;
      EXPECT_EQ(ends.size(), 3 + stalls.size() + (own_state ? 0 : 1)) << rod_role_name(rod);
      EXPECT_TRUE(m.possible(s, a, s)) << "a dribble that stalls where it started";
    }
  }
}

TEST(MdpModel, TheCombinedExampleOfFig512) {
  // DefenderRight1NegativeLock, "pass to LowSpeedLeft0": Success →
  // LowSpeedDefenderLeft0, PositiveLoose → OpponentAttacker, NegativeLoose →
  // the goalkeeper; and, beyond the figure, a stall at the defender
  const MdpModel& m = model(DribbleForm::Combined);
  MdpState s = *state_from_name("DefenderRight1NegativeLock");
  MdpAction a = named(m, "Dribble(LowSpeedDefenderLeft0)");
  std::set<std::string> names;
  for (MdpState e : m.end_states(s, a))
    if (state_set(e) != StateSet::DribbleStart) names.insert(std::string(state_name(e)));
  EXPECT_EQ(names, (std::set<std::string>{"LowSpeedDefenderLeft0", "OpponentAttacker", "RollingGoalkeeperMiddle",
                                          "OpponentMidfield"}))
      << "and the ball given to the opponent's midfield after the defender held it too long";
}

TEST(MdpModel, SingleAndTargetListDribblesAlsoEndInTheRodsDribbleStartStates) {
  for (DribbleForm f : {DribbleForm::Single, DribbleForm::TargetList}) {
    const MdpModel& m = model(f);
    for (MdpState s : states_of(StateSet::DribbleStart)) {
      RodRole rod = *state_info(s).rod;
      for (MdpAction a : m.actions(s)) {
        std::set<MdpState> expected(m.dribble_targets(a).begin(), m.dribble_targets(a).end());
        expected.insert(loose_state(rod, DribbleOutcome::NegativeLoose));
        expected.insert(loose_state(rod, DribbleOutcome::PositiveLoose));
        for (MdpState d : rod_states(StateSet::DribbleStart, rod)) expected.insert(d);
        expected.insert(given_away(rod));
        std::span<const MdpState> ends = m.end_states(s, a);
        EXPECT_TRUE(std::is_sorted(ends.begin(), ends.end()));
        EXPECT_EQ(std::set<MdpState>(ends.begin(), ends.end()), expected) << m.action_name(a);
        EXPECT_EQ(ends.size(), expected.size());
      }
    }
  }
}

TEST(MdpModel, TheSingleExampleOfFig513Has28EndStates) {
  const MdpModel& m = model(DribbleForm::Single);
  MdpState s = *state_from_name("DefenderLeft1NegativeLock");
  MdpAction a = named(m, "Dribble(PassLongBackRight,LowSpeedDefenderRight0)");
  // the target, two looses, the rod's 25 DribbleStartStates, and the
  // opponent's midfield that the possession rule gives the ball to
  EXPECT_EQ(m.end_states(s, a).size(), 28u + 1u);
  MdpState keeper = *state_from_name("GoalkeeperMiddleNegativeLock");
  MdpAction b = named(m, "Dribble(PassShortBackLeft,StillGoalkeeperLeft0)");
  EXPECT_EQ(m.end_states(keeper, b).size(), 1u + 2u + 15u + 1u);  // the goalkeeper's 15 DribbleStartStates
}

TEST(MdpModel, PossibleIsMembershipInTheEndStates) {
  const MdpModel& m = model(DribbleForm::Single);
  MdpState s = *state_from_name("MidfieldMiddleKickableStill");
  MdpAction touch = named(m, "Dribble(TouchLeft,StillMidfieldLeft0)");
  EXPECT_TRUE(m.possible(s, touch, *state_from_name("StillMidfieldLeft0")));
  EXPECT_TRUE(m.possible(s, touch, *state_from_name("MidfieldLeft1PositiveLock")));
  EXPECT_TRUE(m.possible(s, touch, *state_from_name("OpponentMidfield")));
  EXPECT_FALSE(m.possible(s, touch, *state_from_name("StillMidfieldLeft1")));  // not the target
  EXPECT_FALSE(m.possible(s, touch, *state_from_name("DefenderLeft1PositiveLock")));  // another rod
  // a lock-band pass does not apply to a still ball in the kick-able band
  EXPECT_FALSE(m.possible(s, named(m, "Dribble(PassParallelLeft,StillMidfieldLeft0)"),
                          *state_from_name("StillMidfieldLeft0")));
}

TEST(MdpModel, DribbleEndMapsOutcomesToStates) {
  MdpState s = *state_from_name("AttackerMiddlePositiveLock");
  MdpState target = *state_from_name("LowSpeedAttackerLeft0");
  MdpState stopped = *state_from_name("AttackerLeft1KickableStill");
  {
    const MdpModel& m = model(DribbleForm::Combined);
    MdpAction a = named(m, "Dribble(LowSpeedAttackerLeft0)");
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::Success), target);
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::NegativeLoose),
              loose_state(RodRole::Attacker, DribbleOutcome::NegativeLoose));
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::PositiveLoose), state_from_name("OpponentDefender"));
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::Stopped, stopped), stopped) << "a stall at its rod";
    EXPECT_FALSE(m.dribble_end(s, a, DribbleOutcome::Stopped, *state_from_name("MidfieldLeft1KickableStill")))
        << "stalled at another rod";
    EXPECT_FALSE(m.dribble_end(s, to_action(BasicAction::KickFastForward), DribbleOutcome::Success));
  }
  {
    const MdpModel& m = model(DribbleForm::Single);
    MdpAction a = named(m, "Dribble(PassParallelLeft,LowSpeedAttackerLeft0)");
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::Success), target);
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::Stopped, stopped), stopped);
    EXPECT_FALSE(m.dribble_end(s, a, DribbleOutcome::Stopped)) << "Stopped needs the state it stopped in";
    EXPECT_FALSE(m.dribble_end(s, a, DribbleOutcome::Stopped, state_from_name("MidfieldLeft1KickableStill")));
  }
  {
    const MdpModel& m = model(DribbleForm::TargetList);
    MdpAction a = named(m, "Dribble(PassParallelLeft,[LowSpeedAttackerMiddle,LowSpeedAttackerLeft0])");
    EXPECT_EQ(m.dribble_end(s, a, DribbleOutcome::Success, target), target);
    EXPECT_FALSE(m.dribble_end(s, a, DribbleOutcome::Success)) << "which of the targets?";
    EXPECT_FALSE(m.dribble_end(s, a, DribbleOutcome::Success, state_from_name("LowSpeedAttackerLeft1")));
  }
}

// ---- modules ------------------------------------------------------------------

TEST(MdpModel, ModuleStartAndActionSetSizes) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    EXPECT_EQ(m.module_start_states(Module::Opponent).size(), 3u);
    EXPECT_EQ(m.module_start_states(Module::KickImmediately).size(), 18u);
    EXPECT_EQ(m.module_start_states(Module::DribbleKick).size(), 36u);
    EXPECT_EQ(m.module_start_states(Module::Dribble).size(), 90u);
    EXPECT_EQ(m.module_actions(Module::Opponent).size(), 1u);
    EXPECT_EQ(m.module_actions(Module::KickImmediately).size(), 2u);
    EXPECT_EQ(m.module_actions(Module::DribbleKick).size(), 6u);
    EXPECT_TRUE(std::equal(m.module_actions(Module::Dribble).begin(), m.module_actions(Module::Dribble).end(),
                           m.dribble_actions().begin(), m.dribble_actions().end()))
        << "every dribble action applies somewhere, " << form_str(f);
  }
}

TEST(MdpModel, DribbleModuleEndStates) {
  std::set<MdpState> looses;
  for (RodRole rod : kRods)
    for (DribbleOutcome o : {DribbleOutcome::NegativeLoose, DribbleOutcome::PositiveLoose})
      looses.insert(loose_state(rod, o));
  std::set<MdpState> single(states_of(StateSet::KickStart).begin(), states_of(StateSet::KickStart).end());
  single.insert(looses.begin(), looses.end());
  single.insert(states_of(StateSet::DribbleStart).begin(), states_of(StateSet::DribbleStart).end());

  auto ends = [](DribbleForm f) {
    std::span<const MdpState> e = model(f).module_end_states(Module::Dribble);
    return std::set<MdpState>(e.begin(), e.end());
  };
  EXPECT_EQ(looses.size(), 5u);  // OwnGoal, RollingGoalkeeperMiddle and the three opponent states
  EXPECT_EQ(ends(DribbleForm::Combined), single);
  EXPECT_EQ(ends(DribbleForm::Single), single);
  EXPECT_EQ(ends(DribbleForm::TargetList), single);
  EXPECT_FALSE(model(DribbleForm::Combined).module_end_set(Module::Dribble));
}

// ---- transition counts ----------------------------------------------------------

TEST(MdpModel, PotentialCountsFollowTheThesisConvention) {
  const MdpModel& c = model(DribbleForm::Combined);
  EXPECT_EQ(c.transition_count(Module::Opponent).potential, 3 * 1 * 113);
  EXPECT_EQ(c.transition_count(Module::KickImmediately).potential, 18 * 2 * 113);
  EXPECT_EQ(c.transition_count(Module::DribbleKick).potential, 36 * 6 * 113);
  // 90 × 10 × 28 = 25,200: the thesis's 2,700 (Success and two Looses)
  // and a stall Stopped in one of the rod's 25 DribbleStartStates
  EXPECT_EQ(c.transition_count(Module::Dribble).potential, 90 * 10 * (3 + 25));
  EXPECT_EQ(model(DribbleForm::Single).transition_count(Module::Dribble).potential, 90 * 80 * 28);  // 201,600
  // TargetList: Σ over a 5-region rod's 30 lists of (|list| + 2 + 25); the
  // runs of lengths 1..5 number 5, 4, 3, 2, 1 per speed
  const int sum_lengths = 2 * (1 * 5 + 2 * 4 + 3 * 3 + 4 * 2 + 5 * 1);
  EXPECT_EQ(model(DribbleForm::TargetList).transition_count(Module::Dribble).potential,
            90 * 8 * (sum_lengths + 30 * 27));  // 633,600
}

TEST(MdpModel, NominalFactorsMultiplyToThePotential) {
  for (DribbleForm f : kForms)
    for (Module mod : kModules) {
      const TransitionCount& t = model(f).transition_count(mod);
      EXPECT_EQ(t.module, mod);
      EXPECT_EQ(t.start_states, static_cast<int>(states_of(module_start_set(mod)).size()));
      EXPECT_FALSE(t.formula.empty());
      EXPECT_FALSE(t.counted.empty());
      if (t.ends_per_action > 0) {
        EXPECT_EQ(t.potential, std::int64_t{t.start_states} * t.actions_per_start * t.ends_per_action);
      }
    }
  EXPECT_EQ(model(DribbleForm::Single).transition_count(Module::Dribble).formula, "90 × 80 × 28");
  EXPECT_EQ(model(DribbleForm::TargetList).transition_count(Module::Dribble).actions_per_start, 8 * 30);
}

TEST(MdpModel, ApplicableCountsAreTheExactTriplesAndNeverExceedThePotential) {
  for (DribbleForm f : kForms) {
    const MdpModel& m = model(f);
    std::int64_t total = 0;
    for (Module mod : kModules) {
      std::int64_t n = 0;
      for (MdpState s : m.module_start_states(mod))
        for (MdpAction a : m.actions(s)) n += static_cast<std::int64_t>(m.end_states(s, a).size());
      EXPECT_EQ(m.transition_count(mod).applicable, n) << module_name(mod) << ", " << form_str(f);
      EXPECT_LE(m.transition_count(mod).applicable, m.transition_count(mod).potential);
      total += n;
    }
    EXPECT_EQ(m.total_applicable(), total);
    // the kick and opponent modules have no masks: exact = potential
    for (Module mod : {Module::Opponent, Module::KickImmediately, Module::DribbleKick})
      EXPECT_EQ(m.transition_count(mod).applicable, m.transition_count(mod).potential);
  }
}

TEST(MdpModel, CombinedApplicableCountIsSmallerByTheGoalkeepersSixTargetsAndFifteenStalls) {
  // 15 goalkeeper starts × 6 targets with 3 + 15 outcomes, 75 others × 10
  // with 3 + 25; the goalkeeper's and the defender's rows one more (the
  // ball given to the opponent's midfield)
  EXPECT_EQ(model(DribbleForm::Combined).transition_count(Module::Dribble).applicable,
            15 * 6 * (3 + 15 + 1) + 25 * 10 * (3 + 25 + 1) + 50 * 10 * (3 + 25));
}

TEST(MdpModel, TotalsDifferFromTheThesisByTwoKickEndStatesPerKickPair) {
  // the thesis's totals count 111 KickEndStates, ours 113 (mdp_module.h)
  for (DribbleForm f : {DribbleForm::Combined, DribbleForm::Single}) {
    const MdpModel& m = model(f);
    std::int64_t pairs = 0;
    for (Module mod : {Module::Opponent, Module::KickImmediately, Module::DribbleKick})
      pairs += m.transition_count(mod).start_states * m.transition_count(mod).actions_per_start;
    // Combined: and the stalls the thesis's Dribble count leaves out
    const std::int64_t stalls = f == DribbleForm::Combined ? 90 * 10 * 25 : 0;
    EXPECT_EQ(m.total_potential() - *thesis_total_transitions(f),
              pairs * (kNumKickEndStates - kThesisNumKickEndStates) + stalls)
        << form_str(f);
  }
  EXPECT_EQ(model(DribbleForm::Combined).total_potential(), 31515 + 90 * 10 * 25);
}

}  // namespace
}  // namespace kicker
