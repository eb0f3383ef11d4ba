// Transition: one passage through an MDP module (thesis §5.1.3, §6.3.4):
// from a start state, by an action, to an end state, with how long it took
// and how many kicks were made. `credited` marks the extra transitions of
// the learning accelerations: Combined-Dribble's from intermediate still
// states, Single-Dribble's for every target reached after a pass.
#pragma once

#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/mdp/mdp_module.h"
#include "kicker/env/mdp/mdp_state.h"

namespace kicker {

struct Transition {
  Module module = Module::Opponent;
  MdpState state{};
  MdpAction action{};
  MdpState next{};
  double duration = 0;  // s of play
  int kicks = 0;        // kick swings made
  bool credited = false;
};

}  // namespace kicker
