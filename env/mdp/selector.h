// Selector: who chooses the action at a decision point of the Player
// (DESIGN.md): the ADP agent, a baseline, or the caller of MdpEnv::step().
// observe() sees every transition the Player emits, including the Opponent
// module's (which has no choice) and the credited ones.
#pragma once

#include <cstdint>
#include <random>

#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/mdp/transition.h"

namespace kicker {

class Selector {
 public:
  virtual ~Selector() = default;
  virtual MdpAction choose(MdpState state, const ActionMask& mask) = 0;
  virtual void observe(const Transition&) {}
};

// uniformly random among the applicable actions (seeded)
class RandomSelector final : public Selector {
 public:
  explicit RandomSelector(std::uint64_t seed) : rng_(seed) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override;

 private:
  std::mt19937_64 rng_;
};

}  // namespace kicker
