// Selector: who chooses the action at a decision point of the Player
// (DESIGN.md): the ADP agent, a baseline, or the caller of MdpEnv::step().
// observe() sees every transition the Player emits, including the Opponent
// module's (which has no choice) and the credited ones. perceive() gives a
// selector that plans what the robot knows at the decision point (its ball
// estimate and encoders); the caller calls it just before choose(), and
// selectors that only need the state ignore it.
#pragma once

#include <cstdint>
#include <random>

#include "kicker/env/mdp/decision_context.h"
#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/mdp/transition.h"

namespace kicker {

class Selector {
 public:
  virtual ~Selector() = default;
  virtual MdpAction choose(MdpState state, const ActionMask& mask) = 0;
  virtual void observe(const Transition&) {}
  virtual void perceive(const DecisionContext&) {}
};

// a selector lent to whoever owns a LentSelector: every call goes on to
// it, and it outlives the borrower (an evaluation's one learning selector,
// read after the games)
class LentSelector final : public Selector {
 public:
  explicit LentSelector(Selector& s) : s_(s) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override { return s_.choose(state, mask); }
  void observe(const Transition& t) override { s_.observe(t); }
  void perceive(const DecisionContext& c) override { s_.perceive(c); }

 private:
  Selector& s_;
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
