// The states of the StarKick MDP (thesis §5.1.1, SPEC §5): dense ids
// 0..148, stable names, the state sets of Fig. 5.2 / 5.11, and the
// structured facts (rod, y-region, band, speed) each state stands for.
// The catalogue is constant: built once, queried without allocation.
//
// The 18 kick-able regions (Fig. 5.3) are the goalkeeper's {Right0, Middle,
// Left0} and {Right1, Right0, Middle, Left0, Left1} for the defender,
// midfield and attacker. The sets, in id order:
//
//   set                          size  names
//   DribbleStartStates (0..89)     90  {Rod}{Region}NegativeLock, ...PositiveLock (ball locked),
//                                      ...NegativeLockStill, ...PositiveLockStill,
//                                      ...KickableStill (still, not locked)
//   KickStartStates (90..125)      36  Still{Rod}{Region}, LowSpeed{Rod}{Region}
//   KickImmediatelyStartStates     18  Rolling{Rod}{Region}
//     (126..143)
//   OpponentStartStates (144..146)  3  OpponentDefender (the opponent's defender or
//                                      goalkeeper), OpponentMidfield, OpponentAttacker
//   GoalStates (147..148)           2  OpponentGoal (reward +1), OwnGoal (−1); terminal
//
// with Rod ∈ {Goalkeeper, Defender, Midfield, Attacker}, e.g.
// `DefenderLeft1NegativeLock`, `LowSpeedDefenderLeft0`. Within a set the
// states are ordered by rod (from the robot's goal), then region (Right1 →
// Left1, the Region enum order), then kind, so one rod's states are
// contiguous. Names and ids are an interface (saved transition tables use
// them): append, never reorder.
//
// The count: the thesis says "146 states" (§5.1), but its own set sizes
// (90 + 36 + 18 + 3 + 2) sum to 149, and its Fig. 5.10 totals imply yet
// another count (111 KickEndStates, see mdp_module.h). 146 cannot be
// reproduced from the text, so this code follows SPEC §5: every set at the
// size the thesis gives it, 149 states in all.
//
// KickEndStates (Fig. 5.11) = KickImmediatelyStart ∪ DribbleStart ∪
// OpponentStart ∪ Goal (113 states) is not a partition set: it is the end
// set of the Opponent, KickImmediately and DribbleKick modules.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

// a state of the MDP: a dense id in [0, kNumMdpStates)
struct MdpState {
  int id = 0;
  friend constexpr auto operator<=>(MdpState, MdpState) = default;
};

// ---- the 18 kick-able regions (Fig. 5.3) --------------------------------------

inline constexpr int kNumRodRegions = 18;

struct RodRegion {
  RodRole rod = RodRole::Goalkeeper;
  Region region = Region::Middle;
};

// the goalkeeper has three regions (Right0, Middle, Left0), the others five
constexpr int region_count(RodRole rod) { return rod == RodRole::Goalkeeper ? 3 : 5; }
// index of the rod's first region in [0, 18): 0, 3, 8, 13
constexpr int first_rod_region(RodRole rod) {
  return rod == RodRole::Goalkeeper ? 0 : 3 + 5 * (static_cast<int>(rod) - 1);
}
// the goalkeeper's Left1/Right1 fold into Left0/Right0 (geometry's
// region_of already does this; this guards every other source)
constexpr Region fold_region(RodRole rod, Region r) {
  if (rod != RodRole::Goalkeeper) return r;
  if (r == Region::Left1) return Region::Left0;
  if (r == Region::Right1) return Region::Right0;
  return r;
}
// index in [0, 18) of a rod's region, after folding
constexpr int rod_region_index(RodRole rod, Region r) {
  int offset = rod == RodRole::Goalkeeper ? -1 : 0;  // the goalkeeper starts at Right0
  return first_rod_region(rod) + static_cast<int>(fold_region(rod, r)) + offset;
}
// the inverse of rod_region_index; index in [0, 18)
RodRegion rod_region(int index);

// ---- sets and kinds -----------------------------------------------------------

// the five sets that partition the states (Fig. 5.2 plus the
// KickImmediatelyStartStates of §5.1.3), and KickEnd, their union
// KickImmediatelyStart ∪ DribbleStart ∪ OpponentStart ∪ Goal (Fig. 5.11)
enum class StateSet : std::uint8_t { DribbleStart, KickStart, KickImmediatelyStart, OpponentStart, Goal, KickEnd };
inline constexpr int kNumPartitionSets = 5;  // the first five
inline constexpr int kNumStateSets = 6;
// "DribbleStartStates", ..., "KickEndStates" (the thesis's names)
const char* state_set_name(StateSet s);
std::optional<StateSet> state_set_from_name(std::string_view name);

// what a state says about the ball, within its set
enum class StateKind : std::uint8_t {
  // DribbleStart (the PassActions' precondition: ball still and controlled)
  NegativeLock,       // locked under a figure in the negative lock band
  PositiveLock,       // locked in the positive lock band
  NegativeLockStill,  // still in the negative lock band, not locked
  PositiveLockStill,  // still in the positive lock band, not locked
  KickableStill,      // still in the kick-able band, not locked
  // KickStart (the KickActions' precondition, reached by a dribble)
  Still,              // still in the kick-able band
  LowSpeed,           // rolling slowly in the kick-able band
  // KickImmediatelyStart
  Rolling,            // rolling slowly in any band of the rod that just gained control
  // OpponentStart
  Opponent,           // an opponent rod controls the ball
  // Goal
  OpponentGoal,       // the robot scored
  OwnGoal,            // the opponent scored
};
inline constexpr int kNumStateKinds = 11;
const char* state_kind_name(StateKind k);  // "NegativeLock", ...

inline constexpr int kNumDribbleKinds = 5;  // NegativeLock .. KickableStill
inline constexpr int kNumKickKinds = 2;     // Still, LowSpeed

// ---- sizes and ids ------------------------------------------------------------

inline constexpr int kNumDribbleStartStates = kNumRodRegions * kNumDribbleKinds;  // 90
inline constexpr int kNumKickStartStates = kNumRodRegions * kNumKickKinds;        // 36
inline constexpr int kNumKickImmediatelyStartStates = kNumRodRegions;             // 18
inline constexpr int kNumOpponentStartStates = 3;
inline constexpr int kNumGoalStates = 2;
inline constexpr int kNumMdpStates = kNumDribbleStartStates + kNumKickStartStates +
                                     kNumKickImmediatelyStartStates + kNumOpponentStartStates +
                                     kNumGoalStates;  // 149
inline constexpr int kNumKickEndStates =
    kNumKickImmediatelyStartStates + kNumDribbleStartStates + kNumOpponentStartStates + kNumGoalStates;  // 113
// the thesis's own count (§5.1), kept to print beside ours
inline constexpr int kThesisNumMdpStates = 146;

inline constexpr MdpState kOpponentGoal{kNumMdpStates - 2};
inline constexpr MdpState kOwnGoal{kNumMdpStates - 1};

// the region state of `kind` (a DribbleStart, KickStart or Rolling kind)
// for a robot rod and region (goalkeeper regions folded); nullopt for a
// kind without regions
std::optional<MdpState> region_state(StateKind kind, RodRole rod, Region region);
// OpponentDefender for the opponent's goalkeeper or defender, ...
MdpState opponent_state(RodRole opponent_rod);

// ---- names, sets and facts ----------------------------------------------------

// the facts a state stands for (the classifier's rules, inverted)
struct StateInfo {
  StateSet set = StateSet::DribbleStart;   // its partition set
  StateKind kind = StateKind::NegativeLock;
  std::optional<Team> team;                // whose rod controls the ball (nullopt: goal)
  std::optional<RodRole> rod;              // that rod; Defender stands for the opponent's
                                           // defender or goalkeeper
  std::optional<Region> region;            // robot rods only
  Band band = Band::None;                  // the band required (None: any band / no rod)
  bool locked = false;                     // ball pressed under a figure
  std::optional<SpeedClass> speed;         // Still or Slow (nullopt: opponent, goal)
};

bool valid(MdpState s);
// "DefenderLeft1NegativeLock"; valid states only
std::string_view state_name(MdpState s);
std::optional<MdpState> state_from_name(std::string_view name);
const StateInfo& state_info(MdpState s);
// the partition set of a state (never KickEnd)
StateSet state_set(MdpState s);
// membership, KickEnd included
bool in_set(MdpState s, StateSet set);
// members of a set in id order
std::span<const MdpState> states_of(StateSet set);
// one robot rod's members of a region set (DribbleStart, KickStart,
// KickImmediatelyStart): 15 / 6 / 3 for the goalkeeper, 25 / 10 / 5 otherwise
std::span<const MdpState> rod_states(StateSet set, RodRole rod);
// all states, 0..148
std::span<const MdpState> all_states();
// goal states end an episode
inline bool is_terminal(MdpState s) { return s == kOpponentGoal || s == kOwnGoal; }

}  // namespace kicker
