// The thesis's small game (§7.2, Figs. 7.7 and 7.8): the same MDP and
// learning, reduced to StarKick's attacker. KickImmediately is fixed to
// DoNothing, the DribbleKick module has only KickFastForward, and the
// Dribble module has no PassLongBack (Single and TargetList forms; the
// Combined form's dribbles name no pass). The opponent's states are
// reduced to one: an episode ends there.
//
// An episode starts with the ball at rest in the attacker's range (serves
// are drawn until the first decision is an attacker state). It is a
// success when the robot scores, and a failure when the ball reaches any
// state that is not the attacker's (an opponent rod, another robot rod,
// the own goal) or the time limit. The agent learns throughout.
#pragma once

#include <cstdint>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

// the small game's action rule (for AdpAgent::restrict_actions)
bool small_game_keeps(const MdpModel& model, MdpState s, MdpAction a);
// an attacker state: the robot's attacker controls the ball
bool is_attacker_state(MdpState s);
// the env config of the small game: every serve at rest at a robot rod
MdpEnvConfig small_game_env(MdpEnvConfig env, double episode_seconds);

struct SmallGameRun {
  std::vector<int> success;   // per episode: 1 scored, 0 lost
  std::int64_t dribbles = 0;  // Dribble transitions recorded
};

// plays `episodes` episodes on `env` (built from small_game_env) with
// `agent` (restricted with small_game_keeps); episode e's serves are seeded
// by (seed, e)
SmallGameRun play_small_game(MdpEnv& env, AdpAgent& agent, int episodes, std::uint64_t seed);

}  // namespace kicker
