// What the console shows of a learning table: the utilities and the policy
// per state with the well-learned fraction per module (PolicySnapshot, copied
// without allocating), and one state's actions with their Q values and
// learned transitions (thesis Fig. 7.5, 7.6).
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/console/console_snapshot.h"

namespace kicker {

// fills `p` from the agent (no allocation)
void fill_policy(PolicySnapshot& p, const AdpAgent& agent, std::uint64_t cycle);
// the well-learned fraction of each module's state-action pairs
std::array<float, kNumModules> well_learned_fractions(const AdpAgent& agent);
// copies state `s`'s actions, Q values and learned transitions into `out` (no allocation)
void fill_inspection(StateInspection& out, const AdpAgent* agent, MdpState s);

}  // namespace kicker
