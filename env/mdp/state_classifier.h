// The state classifier: from the world model's discrete Situation of one
// cycle to the MDP state it is (thesis §5.1.1, §5.1.3; SPEC §3, §5).
//
// One physical situation belongs to different sets depending on the
// module that asks: a still ball in the defender's kick-able band, Middle
// region, is `StillDefenderMiddle` (KickStart: where a dribble ended) and
// `DefenderMiddleKickableStill` (DribbleStart: where a dribble may begin);
// a slow ball there is `LowSpeedDefenderMiddle` (KickStart) and
// `RollingDefenderMiddle` (KickImmediatelyStart). So the classifier answers
// for one set at a time, and for the end set of the kick and opponent
// modules with a fixed priority.
//
// The rules (a pure function of the Situation; the hysteresis that keeps
// 3 mm of noise from flipping a state is the world model's, SPEC §3):
//   Goal                  goal_for Robot → OpponentGoal, Opponent → OwnGoal; a
//                         goal counts even when the ball is not seen (it is
//                         in the goal) and overrides every other set
//   OpponentStart         controller Opponent → OpponentDefender (its
//                         goalkeeper or defender), OpponentMidfield,
//                         OpponentAttacker
//   DribbleStart          controller Robot and
//                         locked in a lock band → {Rod}{Region}Negative/PositiveLock;
//                         else speed Still → the band's still state:
//                         NegativeLockStill / PositiveLockStill / KickableStill
//   KickStart             controller Robot, band Kickable:
//                         speed Still → Still{Rod}{Region}, Slow → LowSpeed{Rod}{Region}
//   KickImmediatelyStart  controller Robot, speed Slow, not locked, any band
//                         → Rolling{Rod}{Region}
// `locked` counts only in a lock band (the world model's definition); a
// robot controller with band None is not a control the MDP knows.
// Everything else — ball unknown, nobody controlling it, a medium or fast
// ball — is a transient situation (§5.1.1): no MDP state, nullopt. The
// goalkeeper's Left1/Right1 fold into Left0/Right0 (fold_region).
#pragma once

#include <optional>

#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

// the state of `set` the situation is, or nullopt. For StateSet::KickEnd
// this is classify_end().
std::optional<MdpState> classify(const Situation& s, StateSet set);

// the KickEndStates state (the end of the Opponent, KickImmediately and
// DribbleKick modules), by priority: Goal > OpponentStart > DribbleStart
// (locked, or still) > KickImmediatelyStart (a robot rod controls a slow
// ball) > nullopt (transient: a medium or fast ball, nobody controls it)
std::optional<MdpState> classify_end(const Situation& s);

}  // namespace kicker
