// What the hand-made selectors share: the dribble whose best target costs
// least, and the first action the mask allows.
#pragma once

#include <functional>
#include <optional>

#include "kicker/env/mdp/mdp_model.h"

namespace kicker {

// the allowed dribble of `state` whose cheapest target (a TargetList: its
// cheapest member) has the lowest cost; ties: the first by action id.
// cost(target) = nullopt: the target does not count. nullopt: no dribble
// has a counted target.
std::optional<MdpAction> cheapest_dribble(const MdpModel& model, MdpState state, const ActionMask& mask,
                                          const std::function<std::optional<int>(const StateInfo&)>& cost);
// the first of the state's actions the mask allows (MdpAction{0} if none)
MdpAction first_allowed(const MdpModel& model, MdpState state, const ActionMask& mask);

}  // namespace kicker
