// The MDP states (thesis §5.1.1, SPEC §5): set sizes, dense ids, stable
// names, the 18 regions, and the facts each state stands for.
#include "kicker/env/mdp/mdp_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "mdp_test_util.h"

namespace kicker {
namespace {

using test::kRods;

constexpr StateSet kPartition[] = {StateSet::DribbleStart, StateSet::KickStart, StateSet::KickImmediatelyStart,
                                   StateSet::OpponentStart, StateSet::Goal};

// ---- sizes ------------------------------------------------------------------

TEST(MdpState, SetSizesAreTheThesisSetSizes) {
  EXPECT_EQ(states_of(StateSet::DribbleStart).size(), 90u);
  EXPECT_EQ(states_of(StateSet::KickStart).size(), 36u);
  EXPECT_EQ(states_of(StateSet::KickImmediatelyStart).size(), 18u);
  EXPECT_EQ(states_of(StateSet::OpponentStart).size(), 3u);
  EXPECT_EQ(states_of(StateSet::Goal).size(), 2u);
  EXPECT_EQ(states_of(StateSet::KickEnd).size(), 113u);
}

TEST(MdpState, TheSetsSumTo149NotTheThesis146) {
  std::size_t sum = 0;
  for (StateSet set : kPartition) sum += states_of(set).size();
  EXPECT_EQ(sum, 149u);
  EXPECT_EQ(kNumMdpStates, 149);
  EXPECT_EQ(all_states().size(), 149u);
  EXPECT_NE(kNumMdpStates, kThesisNumMdpStates);
}

TEST(MdpState, EighteenRegionsGoalkeeperThreeOthersFive) {
  int total = 0;
  for (RodRole rod : kRods) total += region_count(rod);
  EXPECT_EQ(total, kNumRodRegions);
  EXPECT_EQ(region_count(RodRole::Goalkeeper), 3);
  EXPECT_EQ(region_count(RodRole::Attacker), 5);
}

// ---- ids --------------------------------------------------------------------

TEST(MdpState, IdsAreDenseAndSetsAreContiguousInThesisOrder) {
  for (int i = 0; i < kNumMdpStates; ++i) EXPECT_EQ(all_states()[static_cast<std::size_t>(i)].id, i);
  int next = 0;
  for (StateSet set : kPartition)
    for (MdpState s : states_of(set)) EXPECT_EQ(s.id, next++) << state_set_name(set);
  EXPECT_EQ(next, kNumMdpStates);
}

TEST(MdpState, EveryStateIsInExactlyOnePartitionSet) {
  for (MdpState s : all_states()) {
    int sets = 0;
    for (StateSet set : kPartition) sets += in_set(s, set) ? 1 : 0;
    EXPECT_EQ(sets, 1) << state_name(s);
    EXPECT_TRUE(in_set(s, state_set(s)));
    EXPECT_NE(state_set(s), StateSet::KickEnd);
  }
}

TEST(MdpState, KickEndIsKickImmediatelyDribbleOpponentAndGoal) {
  for (MdpState s : all_states()) {
    bool expected = in_set(s, StateSet::KickImmediatelyStart) || in_set(s, StateSet::DribbleStart) ||
                    in_set(s, StateSet::OpponentStart) || in_set(s, StateSet::Goal);
    EXPECT_EQ(in_set(s, StateSet::KickEnd), expected) << state_name(s);
  }
  std::span<const MdpState> end = states_of(StateSet::KickEnd);
  EXPECT_TRUE(std::is_sorted(end.begin(), end.end()));
  for (MdpState s : end) EXPECT_TRUE(in_set(s, StateSet::KickEnd));
}

TEST(MdpState, RodRegionIndexRoundTrips) {
  for (int i = 0; i < kNumRodRegions; ++i) {
    RodRegion rr = rod_region(i);
    EXPECT_EQ(rod_region_index(rr.rod, rr.region), i);
  }
  EXPECT_EQ(rod_region(0).rod, RodRole::Goalkeeper);
  EXPECT_EQ(rod_region(0).region, Region::Right0);
  EXPECT_EQ(rod_region(kNumRodRegions - 1).rod, RodRole::Attacker);
  EXPECT_EQ(rod_region(kNumRodRegions - 1).region, Region::Left1);
}

// ---- names ------------------------------------------------------------------

TEST(MdpState, NamesAreUniqueAndRoundTrip) {
  std::set<std::string> names;
  for (MdpState s : all_states()) {
    std::string n(state_name(s));
    EXPECT_FALSE(n.empty());
    EXPECT_TRUE(names.insert(n).second) << "duplicate " << n;
    EXPECT_EQ(state_from_name(n), s) << n;
  }
}

TEST(MdpState, PinnedNamesKeepTheirIds) {
  // saved transition tables depend on these: never renumber
  const std::pair<const char*, int> pinned[] = {
      {"GoalkeeperRight0NegativeLock", 0},   {"DefenderLeft1NegativeLock", 35},
      {"AttackerLeft1KickableStill", 89},    {"StillGoalkeeperRight0", 90},
      {"LowSpeedDefenderLeft0", 103},        {"RollingGoalkeeperMiddle", 127},
      {"RollingAttackerLeft1", 143},         {"OpponentDefender", 144},
      {"OpponentMidfield", 145},             {"OpponentAttacker", 146},
      {"OpponentGoal", 147},                 {"OwnGoal", 148}};
  for (auto [name, id] : pinned) {
    EXPECT_EQ(state_from_name(name), MdpState{id}) << name;
    EXPECT_EQ(state_name(MdpState{id}), name);
  }
}

TEST(MdpState, NamesFollowTheSchemeOfSpec5) {
  const char* rod_words[] = {"Goalkeeper", "Defender", "Midfield", "Attacker"};
  for (MdpState s : all_states()) {
    const StateInfo& si = state_info(s);
    if (!si.region) continue;
    std::string where = std::string(rod_words[static_cast<int>(*si.rod)]) + region_name(*si.region);
    std::string expected;
    switch (si.set) {
      case StateSet::DribbleStart: expected = where + state_kind_name(si.kind); break;
      case StateSet::KickStart: expected = state_kind_name(si.kind) + where; break;
      case StateSet::KickImmediatelyStart: expected = "Rolling" + where; break;
      default: FAIL() << "a region state outside the region sets: " << state_name(s);
    }
    EXPECT_EQ(state_name(s), expected);
  }
}

TEST(MdpState, UnknownNamesAreNullopt) {
  EXPECT_FALSE(state_from_name(""));
  EXPECT_FALSE(state_from_name("GoalkeeperLeft1NegativeLock"));  // the goalkeeper has no Left1
  EXPECT_FALSE(state_from_name("defenderleft1negativelock"));    // names are case-sensitive
  EXPECT_FALSE(state_from_name("Left1DefenderNegativeLock"));    // the thesis's figure order is not ours
}

TEST(MdpState, SetNamesAreTheThesisNamesAndRoundTrip) {
  EXPECT_STREQ(state_set_name(StateSet::DribbleStart), "DribbleStartStates");
  EXPECT_STREQ(state_set_name(StateSet::KickEnd), "KickEndStates");
  for (int i = 0; i < kNumStateSets; ++i) {
    auto set = static_cast<StateSet>(i);
    EXPECT_EQ(state_set_from_name(state_set_name(set)), set);
  }
  EXPECT_FALSE(state_set_from_name("DribbleStart"));
}

// ---- per rod ----------------------------------------------------------------

TEST(MdpState, EachRodHasFiveStatesPerRegionInDribbleStartTwoInKickStartOneRolling) {
  for (RodRole rod : kRods) {
    auto n = static_cast<std::size_t>(region_count(rod));
    EXPECT_EQ(rod_states(StateSet::DribbleStart, rod).size(), 5 * n);
    EXPECT_EQ(rod_states(StateSet::KickStart, rod).size(), 2 * n);
    EXPECT_EQ(rod_states(StateSet::KickImmediatelyStart, rod).size(), n);
    for (StateSet set : {StateSet::DribbleStart, StateSet::KickStart, StateSet::KickImmediatelyStart})
      for (MdpState s : rod_states(set, rod)) {
        EXPECT_EQ(state_info(s).rod, rod) << state_name(s);
        EXPECT_EQ(state_set(s), set) << state_name(s);
      }
  }
  EXPECT_TRUE(rod_states(StateSet::OpponentStart, RodRole::Defender).empty());
}

TEST(MdpState, GoalkeeperOuterRegionsFoldIntoLeft0AndRight0) {
  for (StateKind k : {StateKind::NegativeLock, StateKind::KickableStill, StateKind::LowSpeed, StateKind::Rolling}) {
    EXPECT_EQ(region_state(k, RodRole::Goalkeeper, Region::Left1),
              region_state(k, RodRole::Goalkeeper, Region::Left0));
    EXPECT_EQ(region_state(k, RodRole::Goalkeeper, Region::Right1),
              region_state(k, RodRole::Goalkeeper, Region::Right0));
    EXPECT_NE(region_state(k, RodRole::Defender, Region::Left1), region_state(k, RodRole::Defender, Region::Left0));
  }
}

TEST(MdpState, RegionStateIsTheStateWithThoseFacts) {
  for (MdpState s : all_states()) {
    const StateInfo& si = state_info(s);
    if (si.region) {
      EXPECT_EQ(region_state(si.kind, *si.rod, *si.region), s);
    } else {
      EXPECT_FALSE(region_state(si.kind, RodRole::Defender, Region::Middle)) << state_name(s);
    }
  }
}

// ---- facts ------------------------------------------------------------------

TEST(MdpState, DribbleStartStatesAreStillAndControlledLockedOnlyInTheLockKinds) {
  for (MdpState s : states_of(StateSet::DribbleStart)) {
    const StateInfo& si = state_info(s);
    EXPECT_EQ(si.team, Team::Robot);
    EXPECT_EQ(si.speed, SpeedClass::Still);
    bool lock_kind = si.kind == StateKind::NegativeLock || si.kind == StateKind::PositiveLock;
    EXPECT_EQ(si.locked, lock_kind) << state_name(s);
    Band band = si.kind == StateKind::NegativeLock || si.kind == StateKind::NegativeLockStill ? Band::NegativeLock
                : si.kind == StateKind::PositiveLock || si.kind == StateKind::PositiveLockStill
                    ? Band::PositiveLock
                    : Band::Kickable;
    EXPECT_EQ(si.band, band) << state_name(s);
  }
}

TEST(MdpState, KickStartStatesAreStillOrSlowInTheKickableBand) {
  for (MdpState s : states_of(StateSet::KickStart)) {
    const StateInfo& si = state_info(s);
    EXPECT_EQ(si.band, Band::Kickable);
    EXPECT_FALSE(si.locked);
    EXPECT_EQ(si.speed, si.kind == StateKind::Still ? SpeedClass::Still : SpeedClass::Slow) << state_name(s);
  }
}

TEST(MdpState, KickImmediatelyStartStatesAreSlowInAnyBand) {
  for (MdpState s : states_of(StateSet::KickImmediatelyStart)) {
    EXPECT_EQ(state_info(s).speed, SpeedClass::Slow);
    EXPECT_EQ(state_info(s).band, Band::None);
  }
}

TEST(MdpState, OpponentStatesHaveARodButNoRegion) {
  for (MdpState s : states_of(StateSet::OpponentStart)) {
    EXPECT_EQ(state_info(s).team, Team::Opponent);
    EXPECT_TRUE(state_info(s).rod);
    EXPECT_FALSE(state_info(s).region);
    EXPECT_EQ(opponent_state(*state_info(s).rod), s);
  }
  // the opponent's goalkeeper and defender are one state (§5.1.1)
  EXPECT_EQ(opponent_state(RodRole::Goalkeeper), opponent_state(RodRole::Defender));
  EXPECT_EQ(state_name(opponent_state(RodRole::Goalkeeper)), "OpponentDefender");
}

TEST(MdpState, OnlyTheGoalsAreTerminal) {
  for (MdpState s : all_states()) EXPECT_EQ(is_terminal(s), in_set(s, StateSet::Goal)) << state_name(s);
  EXPECT_EQ(state_info(kOpponentGoal).kind, StateKind::OpponentGoal);
  EXPECT_EQ(state_info(kOwnGoal).kind, StateKind::OwnGoal);
  EXPECT_FALSE(state_info(kOwnGoal).team);
}

TEST(MdpState, ValidityIsTheIdRange) {
  EXPECT_TRUE(valid(MdpState{0}));
  EXPECT_TRUE(valid(MdpState{kNumMdpStates - 1}));
  EXPECT_FALSE(valid(MdpState{-1}));
  EXPECT_FALSE(valid(MdpState{kNumMdpStates}));
}

}  // namespace
}  // namespace kicker
