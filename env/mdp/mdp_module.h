// The four modules of the StarKick MDP (thesis §5.1.3, Fig. 5.10; SPEC §5):
// a rod's "playing" process is Opponent → (KickImmediately | Dribble →
// DribbleKick), and each module has its own start states, actions and end
// states:
//
//   module           start states                 actions                   end states
//   Opponent         OpponentStartStates (3)      SoftBlock (no choice)     KickEndStates (113)
//   KickImmediately  KickImmediatelyStart (18)    KickFastForward, DoNothing KickEndStates
//   DribbleKick      KickStartStates (36)         the six KickActions       KickEndStates
//   Dribble          DribbleStartStates (90)      DribbleActions of a form  see below
//
// Dribble end states (§5.1.3, Fig. 5.12, 5.13):
//   Combined (Start, Target): Success → Target; NegativeLoose, PositiveLoose
//     → the states of loose_state() below; and a stall the thesis's three
//     outcomes do not name (the ball kept where no pass moves it on: a
//     figure at its travel limit) → the rod's DribbleStartState the ball
//     stopped in, as Single's Stopped.
//   Single (Action, Target): Success → Target, the two Looses, or — the ball
//     was not in Target and LockSlow stopped it — any of the rod's
//     DribbleStartStates (25; the goalkeeper's 15): 28 outcomes.
//   TargetList (Action, TargetList): Success → whichever listed target the
//     ball reached, the two Looses, or the rod's DribbleStartStates.
//
// Loose mapping. "The NegativeLoose is mapped to the next rod in negative
// side, and the PositiveLoose to the next rod in positive side" (§5.1.3);
// the example from the defender gives OpponentAttacker (positive) and "the
// Goalkeeper" (negative). Along the table the rods are, from the robot's
// goal, G D a M m A d g (lower case: the opponent's), so:
//
//   rod         NegativeLoose (next rod towards      PositiveLoose (the opponent
//               the robot's goal)                    rod ahead)
//   Goalkeeper  OwnGoal                              OpponentAttacker
//   Defender    RollingGoalkeeperMiddle              OpponentAttacker
//   Midfield    OpponentAttacker                     OpponentMidfield
//   Attacker    OpponentMidfield                     OpponentDefender
//
// Two cells need a choice. Behind the goalkeeper there is no rod, only the
// goal its three regions cover: the thesis's "next thing on the negative
// side" is the own goal, the pessimistic reading, which makes the learner
// pay for losing the ball backwards at the goalkeeper. The defender's
// negative neighbour is the robot's own goalkeeper, and an MDP state needs
// a region the outcome does not record: the goalkeeper gaining a slowly
// rolling ball is a KickImmediatelyStart state, and Middle, the region in
// front of the goal, stands for all three. For the goalkeeper's positive
// side SPEC §5 says "the opponent rod ahead" (the attacker), not the
// robot's own defender between them: a Loose is a lost ball.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/mdp/mdp_state.h"

namespace kicker {

enum class Module : std::uint8_t { Opponent, KickImmediately, DribbleKick, Dribble };
inline constexpr int kNumModules = 4;
const char* module_name(Module m);  // "Opponent", "KickImmediately", "DribbleKick", "Dribble"
std::optional<Module> module_from_name(std::string_view name);

// the start set of a module; the start sets are disjoint
StateSet module_start_set(Module m);
// the module a state starts; nullopt for the goal states (terminal)
std::optional<Module> module_of(MdpState s);
// the actions of the Opponent, KickImmediately and DribbleKick modules
// (every start state allows all of them); empty for Dribble, whose
// actions depend on the form (MdpModel)
std::span<const BasicAction> module_basic_actions(Module m);

// how a dribble ends (Fig. 5.7, 5.12): in (one of) its target(s), with the
// ball lost towards the robot's goal or towards the opponent's, or — the
// Single and TargetList forms only — stopped by LockSlow in one of the
// rod's DribbleStartStates
enum class DribbleOutcome : std::uint8_t { Success, NegativeLoose, PositiveLoose, Stopped };
const char* dribble_outcome_name(DribbleOutcome o);  // "Success", ...

// the state a Loose outcome of a dribble on a robot rod maps to (the table
// above); `o` is NegativeLoose or PositiveLoose
MdpState loose_state(RodRole rod, DribbleOutcome o);

// the thesis's own totals (Fig. 5.10), printed beside ours: (a) 31005 with
// Combined-Dribble, (b) 229905 with Single-Dribble; nullopt for TargetList.
// Both are 255 × 111 + the Dribble module's count (2700 or 201600), where
// 255 = 3 × 1 + 18 × 2 + 36 × 6 start–action pairs of the other three
// modules: the thesis counted 111 KickEndStates where its set sizes give
// 113 (mdp_state.h).
std::optional<std::int64_t> thesis_total_transitions(DribbleForm form);
inline constexpr int kThesisNumKickEndStates = 111;

}  // namespace kicker
