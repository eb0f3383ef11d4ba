#include "kicker/env/mdp/mdp_state.h"

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace kicker {
namespace {

constexpr int kDribbleFirst = 0;
constexpr int kKickFirst = kDribbleFirst + kNumDribbleStartStates;
constexpr int kRollingFirst = kKickFirst + kNumKickStartStates;
constexpr int kOpponentFirst = kRollingFirst + kNumKickImmediatelyStartStates;
constexpr int kGoalFirst = kOpponentFirst + kNumOpponentStartStates;
static_assert(kGoalFirst == kOpponentGoal.id && kGoalFirst + 1 == kOwnGoal.id);
static_assert(first_rod_region(RodRole::Attacker) + region_count(RodRole::Attacker) == kNumRodRegions);

constexpr std::array<RodRole, kRodsPerTeam> kRods = {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield,
                                                    RodRole::Attacker};

// rod names as they appear inside state names
const char* rod_word(RodRole r) {
  switch (r) {
    case RodRole::Goalkeeper: return "Goalkeeper";
    case RodRole::Defender: return "Defender";
    case RodRole::Midfield: return "Midfield";
    case RodRole::Attacker: return "Attacker";
  }
  return "?";
}

Band dribble_band(StateKind k) {
  switch (k) {
    case StateKind::NegativeLock:
    case StateKind::NegativeLockStill: return Band::NegativeLock;
    case StateKind::PositiveLock:
    case StateKind::PositiveLockStill: return Band::PositiveLock;
    default: return Band::Kickable;
  }
}

// the constant catalogue, built once
struct Catalogue {
  std::array<StateInfo, kNumMdpStates> info{};
  std::array<std::string, kNumMdpStates> name{};
  std::vector<std::pair<std::string_view, int>> by_name;  // sorted by name
  std::array<MdpState, kNumMdpStates> all{};
  std::array<std::vector<MdpState>, kNumStateSets> members;
  // [set][rod] → (offset, count) into members[set], for the three region sets
  std::array<std::array<std::pair<int, int>, kRodsPerTeam>, 3> rod_range{};

  Catalogue() {
    auto put = [&](int id, StateInfo si, std::string n) {
      info[id] = si;
      name[id] = std::move(n);
    };
    for (int i = 0; i < kNumRodRegions; ++i) {
      RodRegion rr = rod_region(i);
      std::string where = std::string(rod_word(rr.rod)) + region_name(rr.region);
      // DribbleStart: {Rod}{Region}{Kind}
      for (int k = 0; k < kNumDribbleKinds; ++k) {
        auto kind = static_cast<StateKind>(k);
        bool locked = kind == StateKind::NegativeLock || kind == StateKind::PositiveLock;
        put(kDribbleFirst + i * kNumDribbleKinds + k,
            {StateSet::DribbleStart, kind, Team::Robot, rr.rod, rr.region, dribble_band(kind), locked,
             SpeedClass::Still},
            where + state_kind_name(kind));
      }
      // KickStart: Still{Rod}{Region}, LowSpeed{Rod}{Region}
      put(kKickFirst + i * kNumKickKinds + 0,
          {StateSet::KickStart, StateKind::Still, Team::Robot, rr.rod, rr.region, Band::Kickable, false,
           SpeedClass::Still},
          "Still" + where);
      put(kKickFirst + i * kNumKickKinds + 1,
          {StateSet::KickStart, StateKind::LowSpeed, Team::Robot, rr.rod, rr.region, Band::Kickable, false,
           SpeedClass::Slow},
          "LowSpeed" + where);
      // KickImmediatelyStart: Rolling{Rod}{Region}
      put(kRollingFirst + i,
          {StateSet::KickImmediatelyStart, StateKind::Rolling, Team::Robot, rr.rod, rr.region, Band::None, false,
           SpeedClass::Slow},
          "Rolling" + where);
    }
    const std::array<RodRole, 3> opponent_rods = {RodRole::Defender, RodRole::Midfield, RodRole::Attacker};
    for (int j = 0; j < kNumOpponentStartStates; ++j)
      put(kOpponentFirst + j,
          {StateSet::OpponentStart, StateKind::Opponent, Team::Opponent, opponent_rods[static_cast<std::size_t>(j)],
           std::nullopt, Band::None, false, std::nullopt},
          std::string("Opponent") + rod_word(opponent_rods[static_cast<std::size_t>(j)]));
    put(kOpponentGoal.id,
        {StateSet::Goal, StateKind::OpponentGoal, std::nullopt, std::nullopt, std::nullopt, Band::None, false,
         std::nullopt},
        "OpponentGoal");
    put(kOwnGoal.id,
        {StateSet::Goal, StateKind::OwnGoal, std::nullopt, std::nullopt, std::nullopt, Band::None, false,
         std::nullopt},
        "OwnGoal");

    // lookup by name
    for (int id = 0; id < kNumMdpStates; ++id) by_name.emplace_back(name[id], id);
    std::sort(by_name.begin(), by_name.end());

    // set members in id order
    for (int id = 0; id < kNumMdpStates; ++id) {
      MdpState s{id};
      all[id] = s;
      StateSet set = info[id].set;
      members[static_cast<int>(set)].push_back(s);
      if (set == StateSet::KickImmediatelyStart || set == StateSet::DribbleStart ||
          set == StateSet::OpponentStart || set == StateSet::Goal)
        members[static_cast<int>(StateSet::KickEnd)].push_back(s);
    }

    // one rod's contiguous range of each region set
    for (int set = 0; set < 3; ++set)
      for (RodRole rod : kRods) {
        const std::vector<MdpState>& m = members[set];
        auto first = std::find_if(m.begin(), m.end(), [&](MdpState s) { return info[s.id].rod == rod; });
        auto last = std::find_if(first, m.end(), [&](MdpState s) { return info[s.id].rod != rod; });
        rod_range[set][static_cast<int>(rod)] = {static_cast<int>(first - m.begin()),
                                                 static_cast<int>(last - first)};
      }
  }
};

const Catalogue& catalogue() {
  static const Catalogue c;
  return c;
}

}  // namespace

RodRegion rod_region(int index) {
  for (int r = kRodsPerTeam - 1; r >= 0; --r) {
    auto rod = static_cast<RodRole>(r);
    int first = first_rod_region(rod);
    if (index >= first) {
      int offset = rod == RodRole::Goalkeeper ? 1 : 0;  // the goalkeeper starts at Right0
      return {rod, static_cast<Region>(index - first + offset)};
    }
  }
  return {};
}

const char* state_set_name(StateSet s) {
  switch (s) {
    case StateSet::DribbleStart: return "DribbleStartStates";
    case StateSet::KickStart: return "KickStartStates";
    case StateSet::KickImmediatelyStart: return "KickImmediatelyStartStates";
    case StateSet::OpponentStart: return "OpponentStartStates";
    case StateSet::Goal: return "GoalStates";
    case StateSet::KickEnd: return "KickEndStates";
  }
  return "?";
}

std::optional<StateSet> state_set_from_name(std::string_view name) {
  for (int i = 0; i < kNumStateSets; ++i)
    if (name == state_set_name(static_cast<StateSet>(i))) return static_cast<StateSet>(i);
  return std::nullopt;
}

const char* state_kind_name(StateKind k) {
  switch (k) {
    case StateKind::NegativeLock: return "NegativeLock";
    case StateKind::PositiveLock: return "PositiveLock";
    case StateKind::NegativeLockStill: return "NegativeLockStill";
    case StateKind::PositiveLockStill: return "PositiveLockStill";
    case StateKind::KickableStill: return "KickableStill";
    case StateKind::Still: return "Still";
    case StateKind::LowSpeed: return "LowSpeed";
    case StateKind::Rolling: return "Rolling";
    case StateKind::Opponent: return "Opponent";
    case StateKind::OpponentGoal: return "OpponentGoal";
    case StateKind::OwnGoal: return "OwnGoal";
  }
  return "?";
}

std::optional<MdpState> region_state(StateKind kind, RodRole rod, Region region) {
  int i = rod_region_index(rod, region);
  switch (kind) {
    case StateKind::NegativeLock:
    case StateKind::PositiveLock:
    case StateKind::NegativeLockStill:
    case StateKind::PositiveLockStill:
    case StateKind::KickableStill: return MdpState{kDribbleFirst + i * kNumDribbleKinds + static_cast<int>(kind)};
    case StateKind::Still: return MdpState{kKickFirst + i * kNumKickKinds};
    case StateKind::LowSpeed: return MdpState{kKickFirst + i * kNumKickKinds + 1};
    case StateKind::Rolling: return MdpState{kRollingFirst + i};
    default: return std::nullopt;
  }
}

MdpState opponent_state(RodRole opponent_rod) {
  switch (opponent_rod) {
    case RodRole::Goalkeeper:
    case RodRole::Defender: return MdpState{kOpponentFirst};
    case RodRole::Midfield: return MdpState{kOpponentFirst + 1};
    case RodRole::Attacker: return MdpState{kOpponentFirst + 2};
  }
  return MdpState{kOpponentFirst};
}

bool valid(MdpState s) { return s.id >= 0 && s.id < kNumMdpStates; }

std::string_view state_name(MdpState s) { return catalogue().name[s.id]; }

std::optional<MdpState> state_from_name(std::string_view name) {
  const auto& v = catalogue().by_name;
  auto it = std::lower_bound(v.begin(), v.end(), name,
                             [](const std::pair<std::string_view, int>& e, std::string_view n) { return e.first < n; });
  if (it == v.end() || it->first != name) return std::nullopt;
  return MdpState{it->second};
}

const StateInfo& state_info(MdpState s) { return catalogue().info[s.id]; }

StateSet state_set(MdpState s) { return catalogue().info[s.id].set; }

bool in_set(MdpState s, StateSet set) {
  StateSet own = state_set(s);
  if (set == StateSet::KickEnd) return own != StateSet::KickStart;
  return own == set;
}

std::span<const MdpState> states_of(StateSet set) { return catalogue().members[static_cast<int>(set)]; }

std::span<const MdpState> rod_states(StateSet set, RodRole rod) {
  int k = static_cast<int>(set);
  if (k >= 3) return {};
  auto [offset, count] = catalogue().rod_range[k][static_cast<int>(rod)];
  return std::span<const MdpState>(catalogue().members[k]).subspan(offset, count);
}

std::span<const MdpState> all_states() { return catalogue().all; }

}  // namespace kicker
