// The MDP actions (thesis §5.1.2, SPEC §4, §5): the basic actions' ids and
// names, which PassActions apply where, the dribble forms, the TargetList
// rule, dribble action names, and the action mask.
#include "kicker/env/mdp/mdp_action.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "mdp_test_util.h"

namespace kicker {
namespace {

using test::kRods;

TEST(MdpAction, BasicActionIdsArePinned) {
  EXPECT_EQ(to_action(BasicAction::KickFastForward).id, 0);
  EXPECT_EQ(to_action(BasicAction::KickSlowRight).id, 5);
  EXPECT_EQ(to_action(BasicAction::DoNothing).id, 6);
  EXPECT_EQ(to_action(BasicAction::PassLongBackLeft).id, 7);
  EXPECT_EQ(to_action(BasicAction::TouchRight).id, 14);
  EXPECT_EQ(to_action(BasicAction::SoftBlock).id, 15);
  EXPECT_EQ(kNumBasicActions, 16);
}

TEST(MdpAction, BasicActionNamesAreUniqueAndRoundTrip) {
  std::set<std::string> names;
  for (int i = 0; i < kNumBasicActions; ++i) {
    auto b = static_cast<BasicAction>(i);
    EXPECT_TRUE(names.insert(basic_action_name(b)).second) << basic_action_name(b);
    EXPECT_EQ(basic_action_from_name(basic_action_name(b)), b);
    EXPECT_EQ(to_basic(to_action(b)), b);
  }
  EXPECT_STREQ(basic_action_name(BasicAction::KickFastForward), "KickFastForward");
  EXPECT_STREQ(basic_action_name(BasicAction::PassShortBackRight), "PassShortBackRight");
  EXPECT_FALSE(basic_action_from_name("Kick"));
  EXPECT_FALSE(to_basic(MdpAction{kNumBasicActions}));
}

TEST(MdpAction, SixKickActionsEightPassActions) {
  ASSERT_EQ(kick_actions().size(), 6u);
  ASSERT_EQ(pass_actions().size(), 8u);
  for (BasicAction k : kick_actions()) {
    EXPECT_TRUE(is_kick(k));
    EXPECT_EQ(action_kind(k), ActionKind::Kick);
  }
  for (BasicAction p : pass_actions()) {
    EXPECT_TRUE(is_pass(p));
    EXPECT_EQ(action_kind(p), ActionKind::Pass);
  }
  EXPECT_EQ(action_kind(BasicAction::DoNothing), ActionKind::DoNothing);
  EXPECT_EQ(action_kind(BasicAction::SoftBlock), ActionKind::SoftBlock);
  EXPECT_FALSE(is_pass(BasicAction::SoftBlock));
  EXPECT_FALSE(is_kick(BasicAction::DoNothing));
}

// ---- which PassAction applies where -------------------------------------------

TEST(MdpAction, TouchAppliesOnlyToAStillUnlockedBallInTheKickableBand) {
  for (int k = 0; k < kNumStateKinds; ++k) {
    auto kind = static_cast<StateKind>(k);
    bool expected = kind == StateKind::KickableStill;
    EXPECT_EQ(pass_applies(BasicAction::TouchLeft, kind), expected) << state_kind_name(kind);
    EXPECT_EQ(pass_applies(BasicAction::TouchRight, kind), expected) << state_kind_name(kind);
  }
}

TEST(MdpAction, LockBandPassesApplyOnlyInTheFourLockBandKinds) {
  for (BasicAction p : pass_actions()) {
    if (p == BasicAction::TouchLeft || p == BasicAction::TouchRight) continue;
    for (int k = 0; k < kNumStateKinds; ++k) {
      auto kind = static_cast<StateKind>(k);
      bool expected = kind == StateKind::NegativeLock || kind == StateKind::PositiveLock ||
                      kind == StateKind::NegativeLockStill || kind == StateKind::PositiveLockStill;
      EXPECT_EQ(pass_applies(p, kind), expected) << basic_action_name(p) << " at " << state_kind_name(kind);
    }
  }
}

TEST(MdpAction, EveryDribbleStartKindHasAPassAndNonPassesNeverApply) {
  for (int k = 0; k < kNumDribbleKinds; ++k) {
    int n = 0;
    for (BasicAction p : pass_actions()) n += pass_applies(p, static_cast<StateKind>(k)) ? 1 : 0;
    EXPECT_GT(n, 0) << state_kind_name(static_cast<StateKind>(k));
  }
  for (BasicAction b : kick_actions()) EXPECT_FALSE(pass_applies(b, StateKind::NegativeLock));
}

// ---- forms and names ----------------------------------------------------------

TEST(MdpAction, DribbleFormNamesRoundTrip) {
  EXPECT_STREQ(dribble_form_name(DribbleForm::Combined), "combined");
  EXPECT_STREQ(dribble_form_name(DribbleForm::Single), "single");
  EXPECT_STREQ(dribble_form_name(DribbleForm::TargetList), "targetlist");
  for (int i = 0; i < kNumDribbleForms; ++i) {
    auto f = static_cast<DribbleForm>(i);
    EXPECT_EQ(dribble_form_from_name(dribble_form_name(f)), f);
  }
  EXPECT_FALSE(dribble_form_from_name("Combined"));
  EXPECT_FALSE(dribble_form_from_name("target_list"));
}

TEST(MdpAction, DribbleActionNamesNameTheirPassAndTargets) {
  MdpState t = *state_from_name("LowSpeedDefenderLeft0");
  MdpState u = *state_from_name("LowSpeedDefenderMiddle");
  MdpState one[] = {t};
  MdpState two[] = {u, t};
  EXPECT_EQ(dribble_action_name(DribbleForm::Combined, std::nullopt, one), "Dribble(LowSpeedDefenderLeft0)");
  EXPECT_EQ(dribble_action_name(DribbleForm::Single, BasicAction::PassLongBackRight, one),
            "Dribble(PassLongBackRight,LowSpeedDefenderLeft0)");
  EXPECT_EQ(dribble_action_name(DribbleForm::TargetList, BasicAction::PassLongBackRight, two),
            "Dribble(PassLongBackRight,[LowSpeedDefenderMiddle,LowSpeedDefenderLeft0])");
}

// ---- the TargetList rule ------------------------------------------------------

TEST(MdpAction, TargetListsAreAllContiguousRunsOfOneSpeedOnOneRod) {
  for (RodRole rod : kRods) {
    const int n = region_count(rod);
    std::set<std::vector<int>> seen;
    for_each_target_list(rod, [&](std::span<const MdpState> list) {
      ASSERT_FALSE(list.empty());
      std::vector<int> ids;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const StateInfo& si = state_info(list[i]);
        EXPECT_EQ(si.set, StateSet::KickStart);
        EXPECT_EQ(si.rod, rod);
        EXPECT_EQ(si.kind, state_info(list[0]).kind) << "one speed per list";
        if (i > 0) {  // adjacent, in region order Right → Left
          EXPECT_EQ(rod_region_index(rod, *si.region), rod_region_index(rod, *state_info(list[i - 1]).region) + 1);
        }
        ids.push_back(list[i].id);
      }
      EXPECT_TRUE(seen.insert(ids).second) << "a list is listed twice";
    });
    // every run [first, first + len) of every speed: 2 × n(n+1)/2
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(n * (n + 1)));
  }
}

TEST(MdpAction, TargetListsOfOneAreTheSingleFormsTargets) {
  for (RodRole rod : kRods) {
    std::set<int> singles;
    for_each_target_list(rod, [&](std::span<const MdpState> list) {
      if (list.size() == 1) singles.insert(list[0].id);
    });
    std::set<int> targets;
    for (MdpState s : rod_states(StateSet::KickStart, rod)) targets.insert(s.id);
    EXPECT_EQ(singles, targets);
  }
}

// ---- the mask -----------------------------------------------------------------

TEST(MdpAction, MaskTestsItsBitsAndCountsThem) {
  const std::uint64_t words[2] = {0b1011, std::uint64_t{1} << 3};  // actions 0, 1, 3, 67
  ActionMask m(words, 70);
  EXPECT_EQ(m.size(), 70);
  EXPECT_EQ(m.count(), 4);
  EXPECT_TRUE(m.any());
  EXPECT_TRUE(m.test(MdpAction{0}));
  EXPECT_FALSE(m.test(MdpAction{2}));
  EXPECT_TRUE(m.test(MdpAction{67}));
  EXPECT_FALSE(m.test(MdpAction{70}));  // out of range
  EXPECT_FALSE(m.test(MdpAction{-1}));
  EXPECT_FALSE(ActionMask().any());
}

}  // namespace
}  // namespace kicker
